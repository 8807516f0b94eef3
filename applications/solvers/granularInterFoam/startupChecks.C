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

#include "startupChecks.H"
#include "granularEntryChecks.H"
#include "fieldChecks.H"
#include "Time.H"
#include "IFstream.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;
using granularEntryChecks::range;

//- Check an entry of dict if present (or always, if mandatory)
void checkEntry
(
    const dictionary& dict,
    const word& key,
    const range& allowed,
    const bool mandatory = false
)
{
    if (mandatory || dict.found(key, keyType::LITERAL))
    {
        granularEntryChecks::readScalar(dict, key, allowed);
    }
}

const range counts(range::closed(1, 1000));

//- Keywords of fvSolution PIMPLE: OpenFOAM's pimpleControl and interFoam's,
//  and granularInterFoam's ddtFluxCorrection (ddtFluxCorrection.H)
const Foam::wordList pimpleKeywords
({
    "momentumPredictor", "nOuterCorrectors", "nCorrectors",
    "nNonOrthogonalCorrectors", "consistent", "transonic", "SIMPLErho",
    "turbOnFinalIterOnly", "frozenFlow", "solveFlow", "residualControl",
    "outerCorrectorResidualControl", "pRefCell", "pRefValue", "pRefPoint",
    "correctPhi", "checkMeshCourantNo", "moveMeshOuterCorrectors",
    "maxCo", "rDeltaTSmoothingCoeff", "rDeltaTDampingCoeff",
    "ddtFluxCorrection"
});

//- Keywords of fvSchemes: OpenFOAM's, and the viscous transpose term's
//  model (viscousTransposeModel.H)
const Foam::wordList schemesKeywords
({
    "ddtSchemes", "d2dt2Schemes", "gradSchemes", "divSchemes",
    "laplacianSchemes", "interpolationSchemes", "snGradSchemes",
    "fluxRequired", "wallDist", "select", "viscousTranspose"
});

//- constant/transportProperties, unregistered, so that the mixture's own
//  copy is not disturbed
IOobject transportPropertiesIO(const fvMesh& mesh)
{
    return IOobject
    (
        "transportProperties",
        mesh.time().constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
}

//- The entry 'phases' of transportProperties: two phase names, or a
//  FatalIOError
wordList twoPhases(const dictionary& dict)
{
    const wordList phases(dict.get<wordList>("phases"));
    if (phases.size() != 2)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'phases' in dictionary " << dict.name() << " = "
            << phases << " names " << phases.size() << " phases." << nl
            << "    allowed: two, the grains first, e.g. (grains air)" << nl
            << exit(FatalIOError);
    }
    return phases;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::startupChecks::checkControlDict(const fileName& file)
{
    IFstream is(file);
    if (!is.good())
    {
        return;         // Time reports a missing controlDict itself
    }
    const dictionary dict(is);
    const range positive(range::gt(0));

    // Time divides by writeInterval and tests deltaT while it is built:
    // these are checked on the file, before it
    checkEntry(dict, "deltaT", positive, true);
    checkEntry(dict, "writeInterval", positive, true);
    checkEntry(dict, "purgeWrite", range::ge(0));

    const bool adjust = dict.getOrDefault<bool>("adjustTimeStep", false);
    checkEntry(dict, "maxCo", positive, adjust);
    checkEntry(dict, "maxAlphaCo", positive, adjust);
    checkEntry(dict, "maxDeltaT", positive);
    checkEntry(dict, "maxViscousNo", positive);
}


void Foam::startupChecks::checkTimeControls(const Time& runTime)
{
    const dictionary& dict = runTime.controlDict();
    const range positive(range::gt(0));

    if (!(runTime.deltaTValue() > 0))
    {
        FatalIOErrorInFunction(dict)
            << "The time step in force at time " << runTime.timeName()
            << " is " << runTime.deltaTValue() << " (read from "
            << runTime.timePath()/"uniform"/"time" << ")." << nl
            << "    allowed range: " << positive.str().c_str() << nl
            << exit(FatalIOError);
    }
}


void Foam::startupChecks::checkFirstStep(const Time& runTime)
{
    const dictionary& dict = runTime.controlDict();
    const word stopAt(dict.getOrDefault<word>("stopAt", "endTime"));
    const scalar endTime = runTime.endTime().value();
    const scalar deltaT = runTime.deltaTValue();

    if (stopAt == "endTime" && !(endTime > runTime.value()))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'endTime' in dictionary " << dict.name() << " = "
            << endTime << " is not after the start time "
            << runTime.value() << " (time directory " << runTime.timeName()
            << "): the run has nothing to do." << nl
            << "    allowed range: (" << runTime.value() << ", "
            << range::largest << "]" << nl
            << exit(FatalIOError);
    }

    // Time::run() takes a step only while t < endTime - deltaT/2
    if (stopAt == "endTime" && !(runTime.value() < endTime - 0.5*deltaT))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'endTime' in dictionary " << dict.name() << " = "
            << endTime << " lies less than half a time step (deltaT = "
            << deltaT << ") after the start time " << runTime.value()
            << ": the run has nothing to do." << nl
            << "    allowed: endTime > " << runTime.value() + 0.5*deltaT
            << ", or a smaller deltaT" << nl
            << exit(FatalIOError);
    }
}


void Foam::startupChecks::checkSolutionControls
(
    const fvMesh& mesh,
    const word& alphaName
)
{
    const dictionary& solution = mesh.solutionDict();

    const dictionary& pimple = solution.subDict("PIMPLE");
    granularEntryChecks::checkKeywords(pimple, pimpleKeywords);
    checkEntry(pimple, "nOuterCorrectors", counts);
    checkEntry(pimple, "nCorrectors", counts);
    checkEntry(pimple, "nNonOrthogonalCorrectors", range::closed(0, 1000));

    const dictionary& alphaControls = mesh.solverDict(alphaName);
    checkEntry(alphaControls, "nAlphaCorr", counts, true);
    checkEntry(alphaControls, "nAlphaSubCycles", counts, true);
    checkEntry(alphaControls, "nLimiterIter", counts);
    checkEntry(alphaControls, "cAlpha", range::ge(0));

    for (const entry& e : solution.subDict("solvers"))
    {
        if (!e.isDict()) continue;
        const dictionary& solver = e.dict();
        checkEntry(solver, "tolerance", range::ge(0));
        checkEntry(solver, "relTol", range(0, true, 1, false));
        checkEntry(solver, "maxIter", range::ge(1));
    }

    granularEntryChecks::checkKeywords(mesh.schemesDict(), schemesKeywords);
}


void Foam::startupChecks::checkPhaseFraction(const fvMesh& mesh)
{
    // The phase fraction alpha.<first phase> as the mixture will read it
    const wordList phases
    (
        twoPhases(IOdictionary(transportPropertiesIO(mesh)))
    );
    const volScalarField alpha
    (
        IOobject
        (
            IOobject::groupName("alpha", phases[0]),
            mesh.time().timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh
    );

    fieldChecks::checkFinite(alpha);

    const scalar lo = -alphaTol, hi = 1 + alphaTol;
    label nBad = 0, first = -1;
    forAll(alpha, celli)
    {
        if (alpha[celli] < lo || alpha[celli] > hi)
        {
            if (first < 0) first = celli;
            ++nBad;
        }
    }

    const label nBadAll = returnReduce(nBad, sumOp<label>());
    if (nBadAll)
    {
        OStringStream where;
        if (first >= 0)
        {
            where << "; the first is cell " << first << " at "
                << mesh.C()[first] << " with " << alpha[first];
        }
        FatalIOErrorInFunction(alpha.objectPath())
            << "Initial field " << alpha.time().timeName()/alpha.name()
            << ": " << nBadAll << " of "
            << returnReduce(alpha.size(), sumOp<label>())
            << " cells are outside the phase-fraction range"
            << where.str().c_str() << nl
            << "    allowed range: [" << lo << ", " << hi << "] ([0, 1]"
            << " to the tolerance " << alphaTol << " of the solution guard)"
            << nl << exit(FatalIOError);
    }
}


void Foam::startupChecks::checkTransportProperties(const fvMesh& mesh)
{
    const IOdictionary dict(transportPropertiesIO(mesh));

    const wordList phases(twoPhases(dict));

    const range positive(range::gt(0));
    for (const word& phase : phases)
    {
        const dictionary& phaseDict = dict.subDict(phase);
        granularEntryChecks::readDimensionedScalar
        (
            phaseDict, "rho", dimDensity, positive
        );
        if (phaseDict.get<word>("transportModel") == "Newtonian")
        {
            granularEntryChecks::readDimensionedScalar
            (
                phaseDict, "nu", dimViscosity, positive
            );
        }
    }

    // sigma: a number (a constant), or a surfaceTensionModel dictionary
    const dimensionSet dimSigma(1, 0, -2, 0, 0);
    const entry* sigmaPtr = dict.findEntry("sigma", keyType::LITERAL);
    if (!sigmaPtr || !sigmaPtr->isDict())
    {
        granularEntryChecks::readDimensionedScalar
        (
            dict, "sigma", dimSigma, range::ge(0)
        );
    }
    else if (sigmaPtr->dict().get<word>("type") == "constant")
    {
        granularEntryChecks::readDimensionedScalar
        (
            sigmaPtr->dict(), "sigma", dimSigma, range::ge(0)
        );
    }
}


void Foam::startupChecks::checkGravity
(
    const uniformDimensionedVectorField& g
)
{
    // Component by component: |g| of a huge component would overflow
    const range allowed(range::ge(0));
    const scalar largest = cmptMax(cmptMag(g.value()));
    if (!allowed.contains(largest))
    {
        FatalErrorInFunction
            << "Entry 'value' in " << g.objectPath() << " = " << g.value()
            << ": a component of magnitude " << largest
            << " is out of range." << nl
            << "    allowed range of each component's magnitude: "
            << allowed.str().c_str() << nl
            << exit(FatalError);
    }
}


// ************************************************************************* //
