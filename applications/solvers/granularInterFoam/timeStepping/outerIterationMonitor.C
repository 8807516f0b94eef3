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

#include "outerIterationMonitor.H"
#include "SolverPerformance.H"
#include "granularCompat.H"
#include "granularEntryChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::outerIterationMonitor::changeNorm>
Foam::outerIterationMonitor::changeNormNames
({
    { changeNorm::max, "max" },
    { changeNorm::cellMean, "cellMean" },
    { changeNorm::cellMax, "cellMax" },
});

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::scalar Foam::outerIterationMonitor::lastResidual
(
    const word& fieldName
) const
{
    const dictionary& perf = granularCompat::solverPerformanceDict(mesh_);
    const entry* e = perf.findEntry(fieldName, keyType::LITERAL);
    if (!e)
    {
        return -1;
    }
    if (mesh_.foundObject<volVectorField>(fieldName))
    {
        // The geometric directions only: the solved-for z component of a
        // wedge (the swirl, zero here) has a residual of round-off scale
        const List<SolverPerformance<vector>> sp(e->stream());
        const vector res(sp.last().initialResidual());
        const Vector<label>& geomD = mesh_.geometricD();
        scalar resMax = 0;
        for (direction dir = 0; dir < vector::nComponents; ++dir)
        {
            if (geomD[dir] > 0)
            {
                resMax = max(resMax, res[dir]);
            }
        }
        return resMax;
    }
    const List<SolverPerformance<scalar>> sp(e->stream());
    return sp.last().initialResidual();
}


Foam::scalar Foam::outerIterationMonitor::change() const
{
    switch (norm_)
    {
        case changeNorm::cellMean: return cellChangeMean_;
        case changeNorm::cellMax: return cellChangeMax_;
        default: return etaChange_;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::outerIterationMonitor::outerIterationMonitor
(
    const pimpleControl& pimple,
    const volScalarField& alpha,
    const volScalarField& nu
)
:
    mesh_(alpha.mesh()),
    alpha_(alpha),
    nu_(nu),
    active_(pimple.nCorrPIMPLE() > 1),
    maxIter_(pimple.nCorrPIMPLE()),
    norm_(changeNorm::max),
    nuPrev_(),
    nIter_(0),
    etaChange_(0),
    cellChangeMean_(0),
    cellChangeMax_(0),
    lastNIter_(0),
    failed_(false),
    nFailedInARow_(0)
{
    const dictionary& control =
        pimple.dict().subOrEmptyDict("residualControl");
    if (control.isDict(nu_.name()))
    {
        granularEntryChecks::checkKeywords
        (
            control.subDict(nu_.name()), {"tolerance", "relTol", "norm"}
        );
        norm_ = changeNormNames
        [
            granularEntryChecks::readOptionalWord
            (
                control.subDict(nu_.name()), "norm",
                changeNormNames.names(), "max"
            )
        ];
    }
    if (active_)
    {
        Info<< "outerIterationMonitor: up to " << maxIter_
            << " outer iterations per step; the change of " << nu_.name()
            << " between them, in the norm " << changeNormNames[norm_]
            << ", is its residual" << nl << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::outerIterationMonitor::storeViscosity()
{
    if (active_)
    {
        nuPrev_ = nu_.primitiveField();
    }
}


void Foam::outerIterationMonitor::recordViscosityChange()
{
    if (!active_)
    {
        return;
    }
    ++nIter_;

    const scalarField& nu = nu_.primitiveField();
    const scalarField& a = alpha_.primitiveField();
    scalar dMax = 0, scale = SMALL;
    scalar cellSum = 0, cellMax = 0, nGrain = 0;
    forAll(nu, celli)
    {
        if (a[celli] > 0.5)
        {
            const scalar d = mag(nu[celli] - nuPrev_[celli]);
            dMax = max(dMax, d);
            scale = max(scale, nu[celli]);
            // relative to the larger of the two: in [0, 1], also where
            // one of them is 0 (grains at p <= 0)
            const scalar cell =
                d/max(max(nu[celli], nuPrev_[celli]), VSMALL);
            cellSum += cell;
            cellMax = max(cellMax, cell);
            nGrain += 1;
        }
    }
    reduce(dMax, maxOp<scalar>());
    reduce(scale, maxOp<scalar>());
    reduce(cellMax, maxOp<scalar>());
    reduce(cellSum, sumOp<scalar>());
    reduce(nGrain, sumOp<scalar>());
    etaChange_ = dMax/scale;
    cellChangeMean_ = cellSum/max(nGrain, scalar(1));
    cellChangeMax_ = cellMax;

    // The first outer iteration compares with the previous step's eta
    SolverPerformance<scalar> sp("outerIterationMonitor", nu_.name());
    sp.initialResidual() = change();
    sp.finalResidual() = change();
    granularCompat::setSolverPerformance(mesh_, nu_.name(), sp);
}


bool Foam::outerIterationMonitor::endStep(const pimpleControl& pimple)
{
    failed_ = false;
    if (!active_)
    {
        return false;
    }

    const scalar resU = lastResidual("U");
    const scalar resP = lastResidual("p_rgh");

    // Criteria from PIMPLE residualControl (tolerance only)
    const dictionary& control = pimple.dict().subOrEmptyDict("residualControl");
    bool met = true;
    for (const entry& e : control)
    {
        if (!e.isDict()) continue;
        const scalar tol = e.dict().getOrDefault<scalar>("tolerance", 0);
        const word& field = e.keyword();
        const scalar res =
            (field == nu_.name()) ? change() : lastResidual(field);
        if (res > tol)
        {
            met = false;
        }
    }
    failed_ = (nIter_ >= maxIter_) && !met;
    nFailedInARow_ = failed_ ? nFailedInARow_ + 1 : 0;

    Info<< "Outer iterations: " << nIter_ << " of " << maxIter_
        << ", residuals U " << resU << ", p_rgh " << resP
        << ", eta change " << etaChange_
        << " (per grain cell: mean " << cellChangeMean_
        << ", max " << cellChangeMax_ << ')'
        << (failed_ ? "  NOT CONVERGED: the next deltaT is halved" : "")
        << endl;

    if (nFailedInARow_ >= maxFailures_)
    {
        FatalErrorInFunction
            << "Outer iterations did not converge in " << nFailedInARow_
            << " time steps in a row (deltaT halved each time, now "
            << mesh_.time().deltaTValue() << ") at time "
            << mesh_.time().timeName() << ":" << nl
            << "    last residuals U " << resU << ", p_rgh " << resP
            << ", eta change " << etaChange_ << "; criteria in "
            << pimple.dict().name() << "/residualControl" << nl
            << "    The run is stopped; the last written time is intact."
            << " Raise nOuterCorrectors or loosen residualControl." << nl
            << exit(FatalError);
    }

    lastNIter_ = nIter_;
    nIter_ = 0;
    return failed_;
}


// ************************************************************************* //
