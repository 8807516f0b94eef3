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
    Foam::wallFrictionModels::noWallFriction

Description
    No front/back wall friction (a true 2-D silo): inactive, so the solver
    adds no term and does no work for it.

Usage
    constant/granularProperties:
    \verbatim
        wallFriction { type none; }
    \endverbatim

SourceFiles
    noWallFriction.C

\*---------------------------------------------------------------------------*/

#ifndef wallFrictionModels_noWallFriction_H
#define wallFrictionModels_noWallFriction_H

#include "wallFrictionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace wallFrictionModels
{

/*---------------------------------------------------------------------------*\
                       Class noWallFriction Declaration
\*---------------------------------------------------------------------------*/

class noWallFriction
:
    public wallFrictionModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from the model dictionary, alpha and p
        noWallFriction
        (
            const dictionary& dict,
            const volScalarField& alpha,
            const volScalarField& p
        );


    //- Destructor
    virtual ~noWallFriction() = default;


    // Member Functions

        //- Inactive
        virtual bool active() const { return false; }

        //- Not to be called: the solver checks active() first
        virtual tmp<volScalarField> Sp(const volVectorField& U) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace wallFrictionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
