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
    Foam::dilatancyModel

Description
    Base class of the dilatancy of the grains (paper Section "Dilatancy"):
    a packing fraction phi(I) and the volume source div(U) it implies,
    selected in constant/granularProperties.

    Formulation (docs/numerics.md): the VOF field alpha.grains is the grain
    volume relative to the packing phiMax, alpha = alpha_medium phi/phiMax.
    It is transported without a source, so the grain mass rho_1 sum(alpha V)
    is conserved to round-off, and the mixture density alpha rho_1 + (1 -
    alpha) rho_air is exactly the bulk density phi rho_grain + (1 - phi)
    rho_air of the medium (rho_1 = the grain phase's rho, the bulk density
    at phiMax).  Grain conservation then requires

        div(U) = -(1/phi) Dphi/Dt        in the medium,

    the volume source added to the pressure equation.  (The paper writes
    div(U) = (1/rho)(drho/dt + U.grad(rho)); mass conservation gives the
    opposite sign, which is the one used.)

Usage
    constant/granularProperties:
    \verbatim
        dilatancy
        {
            type    none;       // or linear (see linearDilatancy.H)
        }
    \endverbatim
    No dilatancy entry is the same as type none.

SourceFiles
    dilatancyModel.C

\*---------------------------------------------------------------------------*/

#ifndef dilatancyModel_H
#define dilatancyModel_H

#include "volFields.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class viscosityModel;

/*---------------------------------------------------------------------------*\
                       Class dilatancyModel Declaration
\*---------------------------------------------------------------------------*/

class dilatancyModel
{
protected:

    // Protected Data

        //- The model's dictionary (granularProperties/dilatancy)
        const dictionary dict_;

        //- The grain phase's viscosity model (holds the mu(I) rheology)
        const viscosityModel& grainViscosity_;

        //- Grain volume fraction (relative to phiMax)
        const volScalarField& alpha_;

        //- Velocity
        const volVectorField& U_;

        //- Total pressure
        const volScalarField& p_;


public:

    //- Runtime type information
    TypeName("dilatancyModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            dilatancyModel,
            dictionary,
            (
                const dictionary& dict,
                const viscosityModel& grainViscosity,
                const volScalarField& alpha,
                const volVectorField& U,
                const volScalarField& p
            ),
            (dict, grainViscosity, alpha, U, p)
        );


    // Constructors

        //- Construct from components
        dilatancyModel
        (
            const dictionary& dict,
            const viscosityModel& grainViscosity,
            const volScalarField& alpha,
            const volVectorField& U,
            const volScalarField& p
        );

        //- No copy construct
        dilatancyModel(const dilatancyModel&) = delete;


    // Selectors

        //- Select from the optional dilatancy sub-dictionary of
        //  granularDict (absent: none)
        static autoPtr<dilatancyModel> New
        (
            const dictionary& granularDict,
            const viscosityModel& grainViscosity,
            const volScalarField& alpha,
            const volVectorField& U,
            const volScalarField& p
        );


    //- Destructor
    virtual ~dilatancyModel() = default;


    // Member Functions

        //- False for 'none': the solver then adds no term
        virtual bool active() const = 0;

        //- Update the packing fraction from the current flow
        virtual void correct() = 0;

        //- Volume source div(U) [1/s] of the pressure equation
        virtual tmp<volScalarField::Internal> divU() const = 0;

        //- Fraction of the cell filled by the medium, alpha phiMax/phi
        //  clipped to [0, 1]: the weight of the grain viscosity in the
        //  mixture (a dilated medium keeps its mu(I) stress)
        virtual tmp<volScalarField> mediumFraction() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
