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
    Foam::viscosityModels::nonlocalFluidity

Description
    Nonlocal granular fluidity (paper Section "Non-local effects"): the local
    fluidity g_loc = |gammaDot|/mu(I) of the mu(I) rheology is spread by

        g - xi^2 laplacian(g) = g_loc,

        xi = A d sqrt((mu_s + dmu - mu)/(dmu (mu - mu_s))),   xi <= xiMax,

    and the viscosity is eta = p+/g, capped at etaMax like mu(I):
    eta* = p+/max(g, p+/etaMax + VSMALL), or with etaMaxCap harmonic
    eta* = p+/(g + p+/etaMax + VSMALL).

    - The paper's Eq. (non_local) has no length; xi must be one, so A is
      multiplied by the grain diameter d (A is dimensionless).
    - xi diverges as mu -> mu_s (I -> 0, static zones): it is capped at
      xiMax (a length), and Q is sensitive to the cap (docs/choosing-models).
    - The equation is solved in the paper's non-conservative form: each
      row of g - laplacian(g) is scaled by xi^2, so a cell with xi = 0 gives
      g = g_loc exactly.  The matrix is asymmetric: fvSolution needs an
      asymmetric solver (e.g. PBiCGStab) for the field fluidity.<phase>.
    - Boundary conditions on wall patches, 'wallFluidity' (optional):
        zero          g = 0 (default; the paper: no slip, infinite viscosity)
        zeroGradient  zero normal gradient of g
        local         g = g_loc of the cell next to the wall, each solve
      Every other patch (openings, top) has zero normal gradient, and
      constraint patches (empty, cyclic, processor) keep their type.  A
      field file <time>/fluidity.<phase> (restart) must have the wall type
      that wallFluidity implies (fixedValue, or zeroGradient).
    - In the air and at the free surface p -> 0, so I -> inf, mu -> mu_s +
      dmu and xi -> 0: there g = g_loc (local) and eta* -> 0; the air's own
      viscosity takes over through the mixture's alpha weighting.
    - g >= 0 is guarded: negative values after the solve are set to zero
      and counted in the log, next to the solver's residuals.
    - A = 0 skips the solve: the viscosity is that of muI, bit for bit.
    - fvSolution's relaxationFactors/fields entry nu1 relaxes the viscosity
      (not g) between outer iterations, as for muI (viscosityRelaxation.H).

Usage
    In constant/transportProperties:
    \verbatim
        grains
        {
            transportModel  nonlocalFluidity;
            rho             1;
            nonlocalFluidityCoeffs
            {
                mu_s        0.62;
                dmu         0.48;     // > 0 when A > 0
                I0          0.6;
                d           1;
                etaMax      1800;
                A           0.5;      // nonlocal amplitude  [0, 1e+15]
                xiMax       20;       // cap on xi (a length) (0, 1e+15]
                wallFluidity zero;    // optional: zero | zeroGradient |
                                      // local (g on wall patches)
                writeFields false;    // optional: fluidity, fluidityLocal,
                                      // xi, fluidityRatio (g/g_loc), I
            }
        }
    \endverbatim
    and in system/fvSolution:
    \verbatim
        "fluidity.*"
        {
            solver          PBiCGStab;
            preconditioner  DILU;
            tolerance       1e-8;
            relTol          0;
        }
    \endverbatim

SourceFiles
    nonlocalFluidity.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_nonlocalFluidity_H
#define viscosityModels_nonlocalFluidity_H

#include "grainViscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                       Class nonlocalFluidity Declaration
\*---------------------------------------------------------------------------*/

class nonlocalFluidity
:
    public grainViscosityModel
{
    // Private Data

        //- Nonlocal amplitude A (xi = A d sqrt(...))
        scalar A_;

        //- Cap on the cooperativity length xi
        scalar xiMax_;

        //- The condition on g at walls: zero, zeroGradient or local
        word wallFluidity_;

        //- Fluidity g (the paper's g) [1/s]
        volScalarField g_;

        //- Local fluidity g_loc = |gammaDot|/mu(I) [1/s]
        volScalarField gLoc_;

        //- Cooperativity length xi (capped) [m]
        volScalarField xi_;


    // Private Member Functions

        //- Read A, xiMax and writeFields and check them
        void readNonlocal(const dictionary& coeffs);

        //- The wallFluidity entry of the coefficient dictionary
        static word readWallFluidity(const dictionary& coeffs);

        //- Boundary types of g when no field file is given
        static wordList fluidityPatchTypes
        (
            const fvMesh& mesh,
            const word& wallFluidity
        );

        //- FatalIOError if a wall patch of g read from its field file does
        //  not have the type that wallFluidity implies
        void checkWallTypes(const dictionary& coeffs) const;

        //- wallFluidity local: g on the walls = g_loc of the wall cells
        void setLocalWallFluidity();

        //- Update gLoc_, xi_, g_ and nu_
        virtual void calcNu();

        //- nu_ = p+/g/rho, capped at etaMax, from the current g
        void nuFromFluidity(const volScalarField& p);


public:

    //- Runtime type information
    TypeName("nonlocalFluidity");


    // Constructors

        //- Construct from components
        nonlocalFluidity
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    //- Destructor
    virtual ~nonlocalFluidity() = default;


    // Member Functions

        //- The fluidity g
        const volScalarField& fluidity() const { return g_; }

        //- Read transportProperties dictionary
        virtual bool read(const dictionary& viscosityProperties);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
