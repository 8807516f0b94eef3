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
    Foam::progressReport

Description
    A progress line for long runs, printed each simulated time unit
    sqrt(d/g) (t = 1, 2, ... in the non-dimensional tutorials) and at the
    last step:

        Progress: t = 4 / 16 (25.0 %)  deltaT 0.00123  steps 815
        outer/step 1.00  Q_hat 47.31 (t = 3 ... 4)  wall 21 s  ETA 63 s

    (one line in the log).  Q_hat is the grain volume lost over the last
    interval, divided by the interval, the slab depth and sqrt(g d^3)
    (docs/units.md): in 2-D the depth is the extent of the empty
    direction, in 3-D the result is Q/sqrt(g d^5).  Without dilatancy this
    is the outflow; with it, alpha is the packing over phiMax and the
    number is the outflow at the packing phiMax.  Without gravity (g = 0)
    the line comes each tenth of the run with the grain volume rate
    instead of Q_hat.  Outer iterations are the
    mean per step over the interval.  ETA is the wall time per simulated
    time so far, times the time left.

    grep '^Progress:' log.granularInterFoam shows the run at a glance.

SourceFiles
    progressReport.C

\*---------------------------------------------------------------------------*/

#ifndef progressReport_H
#define progressReport_H

#include "volFields.H"
#include "clockTime.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class progressReport Declaration
\*---------------------------------------------------------------------------*/

class progressReport
{
    // Private Data

        //- The grain phase fraction
        const volScalarField& alpha_;

        //- Reporting interval, sqrt(d/|g|) (without gravity: a tenth of
        //  the run)
        scalar interval_;

        //- Divisor from a volume rate to Q_hat: depth sqrt(|g| d^3) (0
        //  without gravity: the volume rate is printed instead)
        scalar rateScale_;

        //- Wall clock since the start of the time loop
        clockTime clock_;

        //- Time of the first step of the run (start or restart)
        scalar startTime_;

        //- Time and grain volume at the last report
        scalar lastTime_;
        scalar lastVolume_;

        //- Next reporting time
        scalar nextReport_;

        //- Steps and outer iterations since the last report
        label nSteps_;
        label nOuter_;


    // Private Member Functions

        //- Total grain volume, sum alpha V
        scalar grainVolume() const;


public:

    // Constructors

        //- Construct from the grain fraction, grain diameter d and gravity
        progressReport
        (
            const volScalarField& alpha,
            const scalar d,
            const vector& g
        );


    // Member Functions

        //- After each step, with the outer iterations it took: print the
        //  line when a reporting time is passed or the run ends
        void update(const label nOuter);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
