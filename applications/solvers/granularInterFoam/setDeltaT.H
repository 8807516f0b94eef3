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

    Info<< "deltaT = " <<  runTime.deltaTValue() << endl;
}
