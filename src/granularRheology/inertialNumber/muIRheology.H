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
    Foam::muIRheology

Description
    The local mu(I) rheology, written once and shared by every siloFoam
    viscosity model (muI, nonlocalFluidity) and by the dilatancy models.

    With the shear rate |gammaDot| = sqrt(2 D:D), D = symm(grad(U)), and the
    confining pressure p:

        p+       = max(p, 0)
        I        = |gammaDot| d / sqrt(p+/rho)                      (paper 2)
        mu(I)    = mu_s + dmu/(I0/I + 1)  =  mu_s + dmu I/(I0 + I)  (paper 5)
        eta      = mu(I) p+/|gammaDot|                              (paper 6)
        eta*     = min(eta, etaMax)            (etaMaxCap min, default)
        1/eta*   = 1/eta + 1/etaMax            (etaMaxCap harmonic)
        eta*     = mu p+/sqrt(|gammaDot|^2 + (mu p+/etaMax)^2)
                                               (etaMaxCap smooth)

    The harmonic and smooth caps are smooth in |gammaDot| (smooth: the
    Bercovier-Engelman regularisation, with the regularising rate
    mu p+/etaMax at which min switches; it lies between min and harmonic:
    eta* = etaMax/sqrt(2) at that rate, against etaMax and etaMax/2).
    On the conical hopper the kink of min makes the flow rate jump with the outer iterations'
    count (by 58 % between 4 and 8 at 16 orifice cells); with harmonic 8
    and 16 iterations agree within 0.01 % there and 4 % at 40 cells
    (docs/numerics.md "2026-12-20").  It lowers the stress below the
    yield rate mu p+/etaMax by up to half, and above it by the factor
    1/(1 + mu p+/(etaMax |gammaDot|)); both caps tend to the same limit
    as etaMax grows.

    Limits (no NaN, no division by zero):
    - p <= 0: no confinement, no frictional strength: eta* = 0 and
      I = +inf (mu = mu_s + dmu) when |gammaDot| > 0.
    - |gammaDot| -> 0 with p > 0: eta* -> etaMax (the rigid limit).
    - p <= 0 and |gammaDot| = 0: I = 0, mu = mu_s, eta* = 0.

    eta* is evaluated as  mu p+ / max(|gammaDot|, mu p+/etaMax + VSMALL),
    which equals min(mu p+/|gammaDot|, etaMax) to round-off and is finite
    everywhere (harmonic: mu p+ / (|gammaDot| + mu p+/etaMax + VSMALL);
    smooth: mu p+ / (hypot(|gammaDot|, mu p+/etaMax) + VSMALL)).

    Units: every coefficient is in the case's own consistent units.  In
    siloFoam's non-dimensional tutorials d = g = rho = 1, so etaMax is in
    units of rho sqrt(g d^3) (see docs/units.md for the two readings of the
    paper's etaMax).

Usage
    In the coefficient dictionary of the model that owns it:
    \verbatim
        mu_s    0.62;     // static friction           [0, 1e+15]
        dmu     0.48;     // friction increase         [0, 1e+15]
        I0      0.6;      // inertial number scale     (0, 1e+15]
        d       1;        // grain diameter            (0, 1e+15]
        etaMax  1800;     // viscosity cap             (0, 1e+15]
        etaMaxCap min;    // optional: min (default), harmonic or smooth
    \endverbatim
    The grain density rho is the phase's own 'rho' entry.

SourceFiles
    muIRheology.C

\*---------------------------------------------------------------------------*/

#ifndef muIRheology_H
#define muIRheology_H

#include "volFields.H"
#include "granularEntryChecks.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class muIRheology Declaration
\*---------------------------------------------------------------------------*/

class muIRheology
{
public:

    //- Forms of the etaMax cap
    enum class capForm { min, harmonic, smooth };

    //- Names of the forms (etaMaxCap)
    static const Enum<capForm> capFormNames;


private:

    // Private Data

        //- Static friction coefficient
        scalar muS_;

        //- Friction increase mu(inf) - mu_s
        scalar dMu_;

        //- Inertial number scale
        scalar I0_;

        //- Grain diameter
        scalar d_;

        //- Grain (material) density
        scalar rho_;

        //- Viscosity cap (dynamic viscosity)
        scalar etaMax_;

        //- The form of the cap
        capForm cap_;


public:

    //- Keywords read from the coefficient dictionary
    static const wordList keywords;


    // Constructors

        //- Construct from the coefficient dictionary and the grain density
        muIRheology(const dictionary& coeffs, scalar rho);


    // Member Functions

        //- Re-read the coefficients
        void read(const dictionary& coeffs, scalar rho);

        // Access

            scalar muS() const { return muS_; }
            scalar dMu() const { return dMu_; }
            scalar I0() const { return I0_; }
            scalar d() const { return d_; }
            scalar rho() const { return rho_; }
            scalar etaMax() const { return etaMax_; }
            capForm cap() const { return cap_; }


        // Point kernels (inline; used for every cell and face)

            //- Inertial number; +inf-safe (returns a huge finite value)
            inline scalar I(scalar gammaDot, scalar p) const;

            //- Friction coefficient mu(I)
            inline scalar mu(scalar I) const;

            //- Capped effective dynamic viscosity eta*
            inline scalar eta(scalar gammaDot, scalar p) const;

            //- True if eta is at the cap etaMax
            inline bool capped(scalar gammaDot, scalar p) const;


        // Field functions

            //- |gammaDot| = sqrt(2 D:D)
            static tmp<volScalarField> shearRate(const volVectorField& U);

            //- The registered total pressure 'p' of U's registry; a
            //  FatalError naming the model and phase if there is none
            static const volScalarField& confiningPressure
            (
                const volVectorField& U,
                const word& modelType,
                const word& phaseName
            );

            //- Shear rate of the deviatoric strain rate, sqrt(2 D':D'),
            //  D' = D - (tr(D)/n) P, P the identity on the n solved
            //  directions of the mesh (the volumetric rate of a dilating
            //  medium is not shear); equals shearRate for div(U) = 0
            static tmp<volScalarField> deviatoricShearRate
            (
                const volVectorField& U
            );

            //- Inertial number field
            tmp<volScalarField> I
            (
                const volScalarField& gammaDot,
                const volScalarField& p
            ) const;

            //- mu(I) field from the shear rate and pressure
            tmp<volScalarField> mu
            (
                const volScalarField& gammaDot,
                const volScalarField& p
            ) const;

            //- Capped dynamic viscosity eta* [kg/m/s]
            tmp<volScalarField> eta
            (
                const volScalarField& gammaDot,
                const volScalarField& p
            ) const;

            //- 1 where eta is at its cap, else 0 (cell values)
            tmp<volScalarField> cappedIndicator
            (
                const volScalarField& gammaDot,
                const volScalarField& p
            ) const;
};


// * * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * //

inline scalar muIRheology::I(scalar gammaDot, scalar p) const
{
    // sqrt(p+/rho) floored at VSMALL: I stays finite (<= ~1e300)
    const scalar pPlus = max(p, scalar(0));
    return gammaDot*d_/max(::sqrt(pPlus/rho_), VSMALL);
}


inline scalar muIRheology::mu(scalar I) const
{
    // mu_s + dmu/(I0/I + 1) written without the 1/I singularity
    return muS_ + dMu_*I/(I0_ + I);
}


inline scalar muIRheology::eta(scalar gammaDot, scalar p) const
{
    const scalar muPplus = mu(I(gammaDot, p))*max(p, scalar(0));
    switch (cap_)
    {
        case capForm::harmonic:
            return muPplus/(gammaDot + muPplus/etaMax_ + VSMALL);
        case capForm::smooth:
            return muPplus/(::hypot(gammaDot, muPplus/etaMax_) + VSMALL);
        default:
            return muPplus/max(gammaDot, muPplus/etaMax_ + VSMALL);
    }
}


inline bool muIRheology::capped(scalar gammaDot, scalar p) const
{
    const scalar muPplus = mu(I(gammaDot, p))*max(p, scalar(0));
    return muPplus > 0 && muPplus >= etaMax_*gammaDot;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
