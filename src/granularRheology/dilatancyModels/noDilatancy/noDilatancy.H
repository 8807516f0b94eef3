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
    Foam::dilatancyModels::noDilatancy

Description
    Incompressible grains (phi = phiMax everywhere): inactive, so the solver
    adds no term and does no work for it.

Usage
    constant/granularProperties:
    \verbatim
        dilatancy { type none; }
    \endverbatim

SourceFiles
    noDilatancy.C

\*---------------------------------------------------------------------------*/

#ifndef dilatancyModels_noDilatancy_H
#define dilatancyModels_noDilatancy_H

#include "dilatancyModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dilatancyModels
{

/*---------------------------------------------------------------------------*\
                         Class noDilatancy Declaration
\*---------------------------------------------------------------------------*/

class noDilatancy
:
    public dilatancyModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from components
        noDilatancy
        (
            const dictionary& dict,
            const viscosityModel& grainViscosity,
            const volScalarField& alpha,
            const volVectorField& U,
            const volScalarField& p
        );


    //- Destructor
    virtual ~noDilatancy() = default;


    // Member Functions

        //- Inactive
        virtual bool active() const { return false; }

        //- Nothing to do
        virtual void correct() {}

        //- Not to be called: the solver checks active() first
        virtual tmp<volScalarField::Internal> divU() const;

        //- Not to be called: the solver checks active() first
        virtual tmp<volScalarField> mediumFraction() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dilatancyModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
