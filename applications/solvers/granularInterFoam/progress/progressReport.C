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
\*---------------------------------------------------------------------------*/

#include "progressReport.H"
#include "wedgePolyPatch.H"
#include "mathematicalConstants.H"
#include "fvMesh.H"
#include "Time.H"
#include <cstdio>

// * * * * * * * * * * * * * * * Private Functions * * * * * * * * * * * * * //

Foam::scalar Foam::progressReport::grainVolume() const
{
    return gSum(alpha_.primitiveField()*alpha_.mesh().V().field());
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::progressReport::progressReport
(
    const volScalarField& alpha,
    const scalar d,
    const vector& g
)
:
    alpha_(alpha),
    interval_(1),
    rateScale_(0),
    clock_(),
    startTime_(alpha.time().value()),
    lastTime_(startTime_),
    lastVolume_(grainVolume()),
    nextReport_(0),
    nSteps_(0),
    nOuter_(0)
{
    const scalar magG = mag(g);
    if (magG > VSMALL && d > VSMALL)
    {
        interval_ = ::sqrt(d/magG);
        rateScale_ = d*::sqrt(magG*pow3(d));
    }
    else
    {
        // No gravity (a sliding block): tenths of the run, no Q_hat
        const scalar span = alpha.time().endTime().value() - startTime_;
        interval_ = span > VSMALL ? span/10 : scalar(1);
    }
    nextReport_ = interval_*(::floor(startTime_/interval_ + 1e-6) + 1);

    // An axisymmetric wedge: Q_hat of the whole circle, whose rate is the
    // wedge's times pi/sin(half angle) (docs/units.md)
    const fvMesh& mesh = alpha.mesh();
    scalar halfAngle = -1;
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (isA<wedgePolyPatch>(pp) && pp.size())
        {
            halfAngle = ::acos(refCast<const wedgePolyPatch>(pp).cosAngle());
        }
    }
    reduce(halfAngle, maxOp<scalar>());
    if (halfAngle > 0 && rateScale_ > 0)
    {
        rateScale_ *= ::sin(halfAngle)/constant::mathematical::pi;
        return;
    }

    // A 2-D slab: the depth is the extent of the empty direction
    const Vector<label>& geomD = mesh.geometricD();
    for (direction dir = 0; dir < vector::nComponents; ++dir)
    {
        if (geomD[dir] < 0 && rateScale_ > 0)
        {
            const boundBox& bb = mesh.bounds();
            rateScale_ =
                (bb.max()[dir] - bb.min()[dir])*::sqrt(magG*pow3(d));
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::progressReport::update(const label nOuter)
{
    ++nSteps_;
    nOuter_ += nOuter;

    const Time& runTime = alpha_.time();
    const scalar t = runTime.value();
    const scalar tEnd = runTime.endTime().value();
    const scalar dt = runTime.deltaTValue();
    const bool last = t >= tEnd - 0.5*dt;

    if (t < nextReport_ - 1e-6*interval_ && !last)
    {
        return;
    }

    const scalar volume = grainVolume();
    const scalar rate = (lastVolume_ - volume)/max(t - lastTime_, VSMALL);

    const scalar wall = clock_.elapsedTime();
    const scalar done = t - startTime_;
    const scalar eta =
        done > 0 ? wall/done*max(tEnd - t, scalar(0)) : scalar(0);

    // Q_hat, or the grain volume rate where there is no gravity scale
    char flow[64];
    if (rateScale_ > 0)
    {
        std::snprintf(flow, sizeof(flow), "Q_hat %.4g", rate/rateScale_);
    }
    else
    {
        std::snprintf(flow, sizeof(flow), "grain volume rate %.4g", rate);
    }

    char line[384];
    std::snprintf
    (
        line, sizeof(line),
        "Progress: t = %.4g / %.4g (%.1f %%)  deltaT %.3g  steps %d"
        "  outer/step %.2f  %s (t = %.4g ... %.4g)"
        "  wall %.0f s  ETA %.0f s",
        t, tEnd, 100*t/max(tEnd, VSMALL), dt, int(nSteps_),
        scalar(nOuter_)/max(nSteps_, label(1)), flow, lastTime_, t,
        wall, eta
    );
    Info<< line << endl;

    lastTime_ = t;
    lastVolume_ = volume;
    nSteps_ = 0;
    nOuter_ = 0;
    while (nextReport_ <= t + 1e-6*interval_)
    {
        nextReport_ += interval_;
    }
}


// ************************************************************************* //
