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
    Foam::startupChecks

Description
    Checks granularInterFoam runs before its first time step, so that a bad
    time control, solution control or initial field is refused with a
    FatalIOError that names the file, the entry or field, the value and
    the range actually enforced.  Nothing has been written at that point:
    existing results stay as they were.

    system/controlDict (OpenFOAM reads these with defaults and no range):
    - deltaT in (0, 1e+15], and the step actually in force (a restart takes
      it from <time>/uniform/time) too
    - with stopAt endTime: endTime after the start time, and by at least
      half the initial time step, else the run has nothing to do
    - writeInterval in (0, 1e+15]; purgeWrite in [0, 1e+15]
    - maxCo, maxAlphaCo, maxDeltaT in (0, 1e+15] where present (maxCo and
      maxAlphaCo are mandatory with adjustTimeStep yes), maxViscousNo in
      (0, 1e+15] where present

    system/fvSolution:
    - PIMPLE: OpenFOAM's keywords and ddtFluxCorrection only (a misspelled
      one is an error); nOuterCorrectors and nCorrectors in [1, 1000],
      nNonOrthogonalCorrectors in [0, 1000]
    - the alpha solver dictionary: nAlphaCorr, nAlphaSubCycles and
      nLimiterIter in [1, 1000], cAlpha in [0, 1e+15]
    - every solver dictionary: tolerance in [0, 1e+15], relTol in [0, 1),
      maxIter, if set, in [1, 1e+15]

    system/fvSchemes: OpenFOAM's keywords and viscousTranspose only

    constant/transportProperties (OpenFOAM's mixture reads these with no
    range; the grain viscosity models check their own coefficients):
    - phases: two phase names
    - every phase's rho in (0, 1e+15], a Newtonian phase's nu in
      (0, 1e+15] (a negative air density crashed the first step)
    - sigma in [0, 1e+15], as a number or a constant surfaceTensionModel

    constant/g: each component's magnitude in [0, 1e+15]

    Initial fields (the start time's files):
    - the phase fraction within [-tol, 1 + tol], tol = the solution
      guard's 0.01, so that every field a run writes can be restarted from;
      the message gives the number of cells outside and the first of them
    - U, p_rgh and, where registered, the fluidity g finite everywhere

Usage
    \verbatim
        startupChecks::checkControlDict(args.rootPath()/args.globalCaseName()
            /"system"/"controlDict");           // before createTime.H
        startupChecks::checkTimeControls(runTime);
        startupChecks::checkSolutionControls(mesh, alpha1.name());
        startupChecks::checkFirstStep(runTime);  // after setInitialDeltaT.H
        fieldChecks::checkFinite(U);            // createFields.H, as read
        startupChecks::checkPhaseFraction(mesh);
        startupChecks::checkTransportProperties(mesh);  // before the mixture
        startupChecks::checkGravity(g);     // readGravitationalAcceleration.H
    \endverbatim

SourceFiles
    startupChecks.C

\*---------------------------------------------------------------------------*/

#ifndef startupChecks_H
#define startupChecks_H

#include "fvMesh.H"
#include "volFields.H"
#include "uniformDimensionedFields.H"
#include "solutionGuard.H"
#include "fieldChecks.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class startupChecks Declaration
\*---------------------------------------------------------------------------*/

class startupChecks
{
public:

    //- Tolerance of the initial phase fraction outside [0, 1]: the
    //  solution guard's, so that a run can restart from what it wrote
    static constexpr scalar alphaTol = solutionGuard::alphaTol_;

    //- Entries of system/controlDict, read from the file before Time is
    //  built (Time divides by writeInterval)
    static void checkControlDict(const fileName& controlDict);

    //- The time step in force (a restart takes it from uniform/time)
    static void checkTimeControls(const Time& runTime);

    //- endTime lies after the start time, by at least half the initial
    //  step (else Time::run() returns at once): call it once the initial
    //  step is set
    static void checkFirstStep(const Time& runTime);

    //- PIMPLE, alpha and linear-solver controls in system/fvSolution;
    //  the keywords of system/fvSchemes
    static void checkSolutionControls(const fvMesh& mesh, const word& alphaName);

    //- The initial phase fraction alpha.<phase 1> is finite and in
    //  [-alphaTol, 1 + alphaTol]; read here, before the mixture computes
    //  with it (its curvature of an inf alpha traps FOAM_SIGFPE first)
    static void checkPhaseFraction(const fvMesh& mesh);

    //- The phases' rho and nu and the surface tension sigma of
    //  constant/transportProperties, before the mixture reads them
    static void checkTransportProperties(const fvMesh& mesh);

    //- The gravitational acceleration of constant/g, as read
    static void checkGravity(const uniformDimensionedVectorField& g);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
