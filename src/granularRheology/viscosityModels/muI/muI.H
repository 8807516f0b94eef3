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
    Foam::viscosityModels::muI

Description
    The mu(I) rheology of dense granular flow as an incompressible
    viscosity model, for the grain phase of a two-phase (grains + air)
    VOF mixture:

        nu = eta_c/rho,   eta_c = min(mu(I) p+/|gammaDot|, etaMax)

    or, with etaMaxCap harmonic, 1/eta_c = |gammaDot|/(mu(I) p+) + 1/etaMax

    with eta_c the capped viscosity (see muIRheology for I, mu(I) and the p <= 0, |gammaDot| -> 0 limits).

    The pressure is the registered field 'p' (the solver's total pressure,
    p = p_rgh + rho gh).  granularInterFoam creates p before the mixture, so
    the viscosity of the first time step already sees the real pressure.
    A solver without a field 'p' gets a FatalError, not a fallback.

    Each correct() reports the fraction of grain cells (alpha > 0.5) whose
    viscosity sits at the cap: a large fraction near the orifice means the
    solution is on the creeping (eta = etaMax) branch, not the flowing one.

    fvSolution's relaxationFactors/fields entry nu1 relaxes the viscosity
    between outer iterations (viscosityRelaxation.H; a conical hopper
    needs it: docs/numerics.md "2026-12-21").

Usage
    In constant/transportProperties:
    \verbatim
        phases (grains air);

        grains
        {
            transportModel  muI;
            rho             1;
            muICoeffs
            {
                mu_s        0.62;
                dmu         0.48;
                I0          0.6;
                d           1;
                etaMax      1800;
                etaMaxCap   min;     // optional: min (default) or harmonic
                writeFields false;   // optional: write I, muI, etaCapped
            }
        }
    \endverbatim
    and libs ("libgranularRheology.so"); in system/controlDict.

SourceFiles
    muI.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_muI_H
#define viscosityModels_muI_H

#include "grainViscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                             Class muI Declaration
\*---------------------------------------------------------------------------*/

class muI
:
    public grainViscosityModel
{
    // Private Data

        //- Fraction of grain cells at the viscosity cap (last correct)
        scalar cappedFraction_;


    // Private Member Functions

        //- Update nu_ from the registered pressure and U
        virtual void calcNu();

        //- Write the diagnostic fields (I, muI, etaCapped)
        void writeDiagnostics
        (
            const volScalarField& gammaDot,
            const volScalarField& p
        ) const;


public:

    //- Runtime type information
    TypeName("muI");


    // Constructors

        //- Construct from components
        muI
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    //- Destructor
    virtual ~muI() = default;


    // Member Functions

        //- Fraction of grain cells at the cap at the last correct()
        scalar cappedFraction() const { return cappedFraction_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
