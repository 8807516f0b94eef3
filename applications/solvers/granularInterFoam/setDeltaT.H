/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2011-2019 OpenFOAM Foundation
    Copyright (C) 2019 OpenCFD Ltd.
    Copyright (C) 2026 siloFoam developers
-------------------------------------------------------------------------------
License
    This file is part of siloFoam, derived from OpenFOAM v1912's
    VoF/setDeltaT.H.  It is free software: you can
    redistribute it and/or modify it under the terms of the GNU General
    Public License as published by the Free Software Foundation, either
    version 3 of the License, or (at your option) any later version.
    siloFoam is distributed WITHOUT ANY WARRANTY; see the file LICENSE.
\*---------------------------------------------------------------------------*/
// granularInterFoam: interFoam's Courant-number time-step control with an
// optional viscous-number limit
//   viscousNo = max over cells of nu dt/dx^2,  dx^2 = 2 nD V/sum_f(|Sf|/|d|)
// (in 2-D on a uniform mesh dx is the cell size).  Set maxViscousNo in
// system/controlDict to use it; without the entry there is no such limit.

if (adjustTimeStep)
{
    scalar maxDeltaTFact =
        min(maxCo/(CoNum + SMALL), maxAlphaCo/(alphaCoNum + SMALL));

    if (maxViscousNo > 0)
    {
        maxDeltaTFact =
            min(maxDeltaTFact, maxViscousNo/(viscousNo + SMALL));
    }

    const scalar deltaTFact =
        min(min(maxDeltaTFact, 1.0 + 0.1*maxDeltaTFact), 1.2);

    runTime.setDeltaT
    (
        min
        (
            deltaTFact*runTime.deltaTValue(),
            maxDeltaT
        )
    );

    // Land on endTime.  OpenFOAM adjusts the step to the write times only,
    // counted from the start time: after a restart at an arbitrary time, or
    // with endTime off the write schedule, the run would stop up to half a
    // step short of endTime.  The step only ever shrinks here.
    const scalar timeToEnd = runTime.endTime().value() - runTime.value();
    if (timeToEnd > 0 && timeToEnd < 2*runTime.deltaTValue())
    {
        const scalar nSteps =
            std::ceil(timeToEnd/runTime.deltaTValue()*(1 - 1e-9));
        runTime.setDeltaT(timeToEnd/max(nSteps, scalar(1)), false);
    }

    Info<< "deltaT = " <<  runTime.deltaTValue() << endl;
}
