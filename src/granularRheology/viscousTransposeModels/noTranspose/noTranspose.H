/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2026 siloFoam developers
-------------------------------------------------------------------------------
License
    This file is part of siloFoam, which is free software: you can
    redistribute it and/or modify it under the terms of the GNU General
    Public License as published by the Free Software Foundation, either
    version 3 of the License, or (at your option) any later version.
    siloFoam is distributed WITHOUT ANY WARRANTY; see the file LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::viscousTransposeModels::noTranspose

Description
    Drops the explicit transpose term: the viscous stress is
    div(eta grad U) alone, exact for a uniform eta.

Usage
    system/fvSchemes:
    \verbatim
        viscousTranspose
        {
            type    none;
        }
    \endverbatim

SourceFiles
    noTranspose.C

\*---------------------------------------------------------------------------*/

#ifndef noTranspose_H
#define noTranspose_H

#include "viscousTransposeModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscousTransposeModels
{

/*---------------------------------------------------------------------------*\
                         Class noTranspose Declaration
\*---------------------------------------------------------------------------*/

class noTranspose
:
    public viscousTransposeModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from the model dictionary, U and alpha
        noTranspose
        (
            const dictionary& dict,
            const volVectorField& U,
            const volScalarField& alpha
        );


    //- Destructor
    virtual ~noTranspose() = default;


    // Member Functions

        //- Zero
        virtual tmp<volVectorField> divEtaGradUT
        (
            const volScalarField& muEff,
            const surfaceScalarField& muEffFace
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscousTransposeModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
