/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | www.openfoam.com
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2011-2017 OpenFOAM Foundation
    Copyright (C) 2026 siloFoam developers
-------------------------------------------------------------------------------
License
    This file is part of siloFoam, derived from OpenFOAM v1912's
    interFoam/interFoam.C.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    OpenFOAM is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with OpenFOAM.  If not, see <http://www.gnu.org/licenses/>.

Application
    granularInterFoam

Group
    grpMultiphaseSolvers

Description
    Dense granular flow (grains + air) with the mu(I) rheology: interFoam
    (VOF, PIMPLE) with the pressure available to the viscosity model from
    the first step, optional explicit gravity body force for periodic chutes,
    an optional viscous-number time-step limit and a solution guard that
    stops the run at the first non-finite or exploding value.

    siloFoam project; derived from OpenFOAM's interFoam.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "dynamicFvMesh.H"
#include "CMULES.H"
#include "EulerDdtScheme.H"
#include "localEulerDdtScheme.H"
#include "CrankNicolsonDdtScheme.H"
#include "subCycle.H"
#include "immiscibleIncompressibleTwoPhaseMixture.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "CorrectPhi.H"
#include "fvcSmooth.H"
#include "granularProperties.H"
#include "wallFrictionModel.H"
#include "dilatancyModel.H"
#include "mediumViscosity.H"
#include "solutionGuard.H"
#include "startupChecks.H"
#include "outerIterationMonitor.H"
#include "progressReport.H"
#include "grainRheology.H"
#include "ddtFluxCorrection.H"
#include "viscousTransposeModel.H"
#include "stopSignals.H"
#include "IFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Solver for two incompressible, isothermal immiscible fluids"
        " using VOF phase-fraction based interface capturing,"
        " for dense granular flow (grains + air) with the mu(I) rheology."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    startupChecks::checkControlDict
    (
        args.rootPath()/args.globalCaseName()/"system"/"controlDict"
    );
    #include "createTime.H"
    #include "restoreTimeValue.H"
    startupChecks::checkTimeControls(runTime);
    #include "createDynamicFvMesh.H"
    #include "initContinuityErrs.H"
    #include "createDyMControls.H"
    #include "createFields.H"
    #include "createAlphaFluxes.H"
    #include "initCorrectPhi.H"
    #include "createUfIfPresent.H"

    turbulence->validate();

    // Before the first step, nothing written yet: refuse bad solution
    // controls (the initial fields are checked as read, createFields.H)
    startupChecks::checkSolutionControls(mesh, alpha1.name());

    // One PISO step per deltaT makes the Hele-Shaw sink's slow cells
    // jitter, and most of its effect on Q is then the splitting
    // (docs/numerics.md "2026-12-20")
    if (wallFriction->active() && pimple.nCorrPIMPLE() == 1)
    {
        WarningInFunction
            << "Hele-Shaw wall friction with PIMPLE nOuterCorrectors 1:"
            << " the flow rate then depends on the time scheme (-23 % with"
            << " one PISO step, -5 % with 4 outer iterations, on the same"
            << " silo; docs/numerics.md \"2026-12-20\"). Use"
            << " nOuterCorrectors >= 4 (the courant presets) where the"
            << " flow rate matters." << nl << endl;
    }

    const solutionGuard guard(mesh, g, maxCo);

    // Converged time steps (PIMPLE nOuterCorrectors > 1): the change of
    // the grain viscosity between outer iterations, logged per step
    outerIterationMonitor outerMonitor
    (
        pimple,
        alpha1,
        mesh.lookupObject<volScalarField>("nu1")
    );

    // A progress line each time unit sqrt(d/g): grep '^Progress:'
    const muIRheology* rheology = grainRheology(mixture.nuModel1());
    autoPtr<progressReport> progress;
    if (rheology)
    {
        progress.reset(new progressReport(alpha1, rheology->d(), g.value()));
    }

    #include "checkTimeControls.H"

    // The viscous-number limit is optional: say which way it is set, so a
    // misspelled maxViscousNo does not go unnoticed
    if (runTime.controlDict().found("maxViscousNo"))
    {
        Info<< "Viscous-number limit: maxViscousNo "
            << runTime.controlDict().get<scalar>("maxViscousNo") << nl << endl;
    }
    else
    {
        Info<< "Viscous-number limit: off (no maxViscousNo in controlDict)"
            << nl << endl;
    }

    // SIGTERM/SIGINT: write the current time step and stop cleanly
    stopSignals::install();

    if (!LTS)
    {
        #include "CourantNo.H"

        // A restart keeps the time step it wrote (uniform/time): it then
        // repeats the uninterrupted run exactly (tests/reliability)
        if (!isFile(runTime.timePath()/"uniform"/"time"))
        {
            #include "setInitialDeltaT.H"
        }
    }

    startupChecks::checkFirstStep(runTime);

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //
    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readDyMControls.H"

        if (LTS)
        {
            #include "setRDeltaT.H"
        }
        else
        {
            #include "CourantNo.H"
            #include "alphaCourantNo.H"
            #include "viscousNo.H"
            #include "setDeltaT.H"

            // A step whose outer iterations did not converge: half the step
            if (outerMonitor.failed())
            {
                runTime.setDeltaT(0.5*runTime.deltaTValue(), false);
                Info<< "deltaT halved to " << runTime.deltaTValue()
                    << " (outer iterations not converged)" << endl;
            }
        }

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        // --- Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            outerMonitor.storeViscosity();

            if (pimple.firstIter() || moveMeshOuterCorrectors)
            {
                mesh.update();

                if (mesh.changing())
                {
                    // Do not apply previous time-step mesh compression flux
                    // if the mesh topology changed
                    if (mesh.topoChanging())
                    {
                        talphaPhi1Corr0.clear();
                    }

                    gh = (gPerp & mesh.C()) - ghRef;
                    ghf = (gPerp & mesh.Cf()) - ghRef;

                    MRF.update();

                    if (correctPhi)
                    {
                        // Calculate absolute flux
                        // from the mapped surface velocity
                        phi = mesh.Sf() & Uf();

                        #include "correctPhi.H"

                        // Make the flux relative to the mesh motion
                        fvc::makeRelative(phi, U);

                        mixture.correct();
                    }

                    if (checkMeshCourantNo)
                    {
                        #include "meshCourantNo.H"
                    }
                }
            }

            #include "alphaControls.H"
            #include "alphaEqnSubCycle.H"

            mixture.correct();
            outerMonitor.recordViscosityChange();

            // Packing fraction phi(I) of the dilatancy model (pEqn.H)
            if (dilatancy->active())
            {
                dilatancy->correct();
            }

            if (pimple.frozenFlow())
            {
                continue;
            }

            #include "UEqn.H"

            // --- Pressure corrector loop
            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (pimple.turbCorr())
            {
                turbulence->correct();
            }

            // Converged steps: a step diverging within its outer iterations
            // is stopped here, before the next iteration divides by its
            // fields (measured: alpha of 3e5 and a floating-point exception
            // at a fixed deltaT of 5 without this check)
            if (outerMonitor.active())
            {
                guard.check(U, phi, p_rgh, alpha1);
            }
        }

        outerMonitor.endStep(pimple);

        // Stop before writing anything non-finite or exploding
        guard.check(U, phi, p_rgh, alpha1);

        if (stopSignals::requested())
        {
            Info<< nl << "Signal received: writing time " << runTime.timeName()
                << " and stopping" << nl << endl;
            runTime.writeAndEnd();
        }
        else if
        (
            !runTime.writeTime()
         && runTime.value() >= runTime.endTime().value()
          - 0.5*runTime.deltaTValue()
        )
        {
            // The last step is written, on the write schedule or not
            runTime.writeNow();
        }
        else
        {
            runTime.write();
        }

        if (progress)
        {
            progress->update(outerMonitor.nIter());
        }

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
