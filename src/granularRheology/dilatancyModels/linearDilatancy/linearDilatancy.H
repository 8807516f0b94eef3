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
    Foam::dilatancyModels::linearDilatancy

Description
    Linear dilatancy law (paper Eq. linear_dilatancy), reached over a few
    inertial times.  With alpha the grain volume relative to phiMax (see
    dilatancyModel.H), the packing of a cell filled by the medium is
    alpha phiMax, and the law sets its target

        phi_eq = max(phiMax - phiG I, phiMin),

    with I the inertial number of the grain phase's mu(I) rheology (muI or
    nonlocalFluidity) built on the deviatoric shear rate.  The medium
    expands or compacts towards it:

        S = div(U) = -(1/phi) Dphi/Dt = (alpha phiMax - phi_eq)/(tau alpha phiMax)

        tau = relaxation d/sqrt(p+/rho)   (a number of inertial times)

    (1/tau taken implicitly as 1/(tau + dt), so that one step never moves
    the packing past phi_eq).

    - The actual packing is alpha itself, so alpha and phi cannot drift
      apart, and no extra field is transported or needed for a restart.
    - Why the relaxation: with phi = phi_eq(I) imposed instantly, the
      volume source makes shear, which raises I, lowers phi_eq and raises
      S; the lagged loop gains phiG d/(phi sqrt(p/rho) dt) per step and
      diverged within 8 steps on the Bagnold chute (measured).  With tau in
      inertial times the gain is phiG/(relaxation phi), independent of p and
      dt.  Measured on the chute (phiG = 0.2): relaxation 1 still let the
      pressure oscillate, 5 is stable (the tutorials' value).  A uniform
      steady flow reaches phi = phi_eq exactly; relaxation -> 0 is the
      paper's instantaneous law.
    - I and tau use the confining pressure p+ relaxed over tau
      (confiningPressure.<phase>, written and read back on restart): with
      p itself the source, which sets p, fed back within a step.
    - The source acts in bulk cells only: the cell and its face neighbours
      all hold alpha >= 0.5 phiMin/phiMax.  Cells at the free surface
      (partly filled, p -> 0) stay incompressible, so the VOF interface is
      not mistaken for dilation.
    - The mixture viscosity weights the grain viscosity by the medium
      fraction (1 in bulk cells, alpha phiMax/phi_eq clipped to 1 in
      surface cells) instead of alpha: a dilated medium keeps its full
      mu(I) stress.  (Weighting by alpha made a dilated bed layer weaker,
      which sheared it more and dilated it further: the measured chute
      slid as a plug on a phi = phiMin layer.)
    - phi_eq is written as packingFraction.<phase>.  With phiG = 0 the
      model is inactive: the incompressible model, with no term added.
    - divergenceSign paper flips the source to the paper's
      div(U) = +(1/rho) Drho/Dt.  Continuity of the law's density then
      fails by d(rho phi)/dt + div(rho phi U) = 2 rho phi S: the form
      creates (or destroys) grain mass, and the rate is logged each step.
      alpha is still transported conservatively, so it no longer relaxes
      to phi_eq but away from it (docs/numerics.md "Dilatancy").

Usage
    constant/granularProperties:
    \verbatim
        dilatancy
        {
            type    linear;
            phiMax  0.6;        // (0, 1]
            phiMin  0.2;        // (0, phiMax)
            phiG    0.2;        // [0, 1e+15]
            relaxation 1;       // tau in inertial times d/sqrt(p/rho), > 0
            divergenceSign massConserving; // optional: massConserving
                                // (default) or paper
        }
    \endverbatim
    The grain phase's rho is the bulk density at phiMax.

SourceFiles
    linearDilatancy.C

\*---------------------------------------------------------------------------*/

#ifndef dilatancyModels_linearDilatancy_H
#define dilatancyModels_linearDilatancy_H

#include "dilatancyModel.H"
#include "muIRheology.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dilatancyModels
{

/*---------------------------------------------------------------------------*\
                       Class linearDilatancy Declaration
\*---------------------------------------------------------------------------*/

class linearDilatancy
:
    public dilatancyModel
{
    // Private Data

        //- Packing fraction at rest
        scalar phiMax_;

        //- Lower bound of the packing fraction
        scalar phiMin_;

        //- Slope dphi/dI
        scalar phiG_;

        //- Relaxation time in inertial times d/sqrt(p+/rho)
        scalar relaxation_;

        //- +1: div(U) = -(1/phi) Dphi/Dt (mass conservation); -1: the
        //  paper's +(1/phi) Dphi/Dt (divergenceSign paper)
        scalar sign_;

        //- The grain rheology (for I)
        const muIRheology& rheology_;

        //- Target packing phi_eq(I) of the last correct()
        volScalarField phiEq_;

        //- Relaxation rate 1/tau of the last correct() [1/s]
        volScalarField::Internal rTau_;

        //- Confining pressure seen by the law: p+ relaxed over tau
        volScalarField pConf_;

        //- 1 in bulk cells, 0 in free-surface and empty cells
        scalarField bulk_;


    // Private Member Functions

        //- The mu(I) rheology of the grain viscosity model
        static const muIRheology& rheologyOf(const viscosityModel& model);

        //- Mark the bulk cells (bulk_)
        void markBulk();

        //- phi_eq, 1/tau and the bulk cells; relax p_conf first if relax
        void update(const bool relax);


public:

    //- Runtime type information
    TypeName("linear");



    // Constructors

        //- Construct from components
        linearDilatancy
        (
            const dictionary& dict,
            const viscosityModel& grainViscosity,
            const volScalarField& alpha,
            const volVectorField& U,
            const volScalarField& p
        );


    //- Destructor
    virtual ~linearDilatancy() = default;


    // Member Functions

        //- Active unless phiG = 0 (then phi = phiMax: the incompressible
        //  model, with no term added)
        virtual bool active() const { return phiG_ > 0; }

        //- The target packing phi_eq(I)
        const volScalarField& phiEq() const { return phiEq_; }

        //- phi_eq, 1/tau and the bulk cells from the current flow
        virtual void correct();

        //- S = (alpha phiMax - phi_eq)/(tau alpha phiMax) in bulk cells
        virtual tmp<volScalarField::Internal> divU() const;

        //- 1 in bulk cells, alpha phiMax/phi_eq clipped to 1 elsewhere
        virtual tmp<volScalarField> mediumFraction() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dilatancyModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
