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
    Foam::outerIterationMonitor

Description
    Convergence of the outer (PIMPLE) iterations of a time step in the
    converged time-stepping mode (docs/numerics.md, "Converged steps").

    Each outer iteration re-evaluates eta(p, gammaDot), the transpose term
    and the extensions.  The monitor measures the change of the grain
    viscosity between outer iterations over the grain cells (alpha > 0.5)
    in the norm that residualControl/nu1 'norm' names:

        max (default)  max |nu_k - nu_(k-1)| / max(nu_k)
        cellMean       mean of |nu_k - nu_(k-1)| / max(nu_k, nu_(k-1))
        cellMax        max of |nu_k - nu_(k-1)| / max(nu_k, nu_(k-1))

    and registers it as the "initial residual" of the grain viscosity field
    (nu1), so that PIMPLE's own residualControl stops the iterations when
    the momentum, pressure and viscosity criteria all hold:

    \verbatim
        PIMPLE
        {
            consistent          yes;    // SIMPLEC: rAtU = 1/(A - H1)
            nOuterCorrectors    10;     // the limit per step
            residualControl
            {
                U       { tolerance 1e-3; relTol 0; }
                p_rgh   { tolerance 1e-3; relTol 0; }
                nu1     { tolerance 1e-4; relTol 0; norm cellMean; }
            }
        }
    \endverbatim

    Every step ends with one line: the outer iterations used, the last
    initial residuals of U and p_rgh and the max-normalised eta change,
    and the change per grain cell as its mean and max, whatever the norm
    (the max norm weighs a change by nu/max(nu), which in a silo is
    nu/etaMax: it understates the flowing zone; the per-cell change does
    not).  A step that used the whole
    limit without meeting the criteria is reported, and the next step's
    deltaT is halved (granularInterFoam.C).  After maxFailures (10) such
    steps in a row the run stops with the residuals named: it never creeps
    on at a vanishing deltaT.  With nOuterCorrectors 1 the monitor is
    inactive and costs nothing.

SourceFiles
    outerIterationMonitor.C

\*---------------------------------------------------------------------------*/

#ifndef outerIterationMonitor_H
#define outerIterationMonitor_H

#include "volFields.H"
#include "pimpleControl.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class outerIterationMonitor Declaration
\*---------------------------------------------------------------------------*/

class outerIterationMonitor
{
public:

    //- Norms of the viscosity change
    enum class changeNorm { max, cellMean, cellMax };

    //- Names of the norms (residualControl/nu1 norm)
    static const Enum<changeNorm> changeNormNames;


private:

    // Private Data

        const fvMesh& mesh_;

        //- The grain phase fraction and viscosity
        const volScalarField& alpha_;
        const volScalarField& nu_;

        //- More than one outer iteration per step
        bool active_;

        //- The limit of outer iterations per step
        label maxIter_;

        //- The norm registered as nu1's residual
        changeNorm norm_;

        //- Viscosity of the previous outer iteration
        scalarField nuPrev_;

        //- Outer iterations of this step, and the last viscosity change
        label nIter_;
        scalar etaChange_;

        //- The last change per grain cell, relative to the larger of
        //  nu_k and nu_(k-1): mean and max over the grain cells
        scalar cellChangeMean_;
        scalar cellChangeMax_;

        //- Outer iterations of the last completed step
        label lastNIter_;

        //- The last step used the whole limit without converging
        bool failed_;

        //- Non-converged steps in a row
        label nFailedInARow_;

        //- The most non-converged steps in a row before the run stops
        static constexpr label maxFailures_ = 10;


    // Private Member Functions

        //- The last initial residual of a field in this step (-1: none)
        scalar lastResidual(const word& fieldName) const;

        //- The viscosity change in the chosen norm
        scalar change() const;


public:

    // Constructors

        outerIterationMonitor
        (
            const pimpleControl& pimple,
            const volScalarField& alpha,
            const volScalarField& nu
        );


    // Member Functions

        //- True with more than one outer iteration per step
        bool active() const { return active_; }

        //- Before the viscosity is corrected in an outer iteration
        void storeViscosity();

        //- After it: measure and register the change of eta
        void recordViscosityChange();

        //- End of the step: log the iterations and residuals; true if the
        //  step used the whole limit without meeting the criteria
        bool endStep(const pimpleControl& pimple);

        //- The last step did not converge
        bool failed() const { return failed_; }

        //- Outer iterations of the last step (1 when not active)
        label nIter() const { return active_ ? lastNIter_ : 1; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
