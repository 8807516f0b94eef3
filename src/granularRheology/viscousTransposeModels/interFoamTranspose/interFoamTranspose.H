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
    Foam::viscousTransposeModels::interFoamTranspose

Description
    div(eta dev2((grad U)^T)) exactly as interFoam's laminar model.  Kept
    for comparison: in a grain column at rest it drives a circulation
    whose wall shear carries 6 % of the weight
    (tests/verification/test_column_at_rest.py).  fvSchemes needs
    div(etaGradUT).

Usage
    system/fvSchemes:
    \verbatim
        viscousTranspose
        {
            type    interFoam;
        }
    \endverbatim

SourceFiles
    interFoamTranspose.C

\*---------------------------------------------------------------------------*/

#ifndef interFoamTranspose_H
#define interFoamTranspose_H

#include "viscousTransposeModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscousTransposeModels
{

/*---------------------------------------------------------------------------*\
                         Class interFoamTranspose Declaration
\*---------------------------------------------------------------------------*/

class interFoamTranspose
:
    public viscousTransposeModel
{
public:

    //- Runtime type information
    TypeName("interFoam");


    // Constructors

        //- Construct from the model dictionary, U and alpha
        interFoamTranspose
        (
            const dictionary& dict,
            const volVectorField& U,
            const volScalarField& alpha
        );


    //- Destructor
    virtual ~interFoamTranspose() = default;


    // Member Functions

        //- div(eta dev2((grad U)^T))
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
