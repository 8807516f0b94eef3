/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2011-2019 OpenFOAM Foundation
    Copyright (C) 2019 OpenCFD Ltd.
    Copyright (C) 2026 siloFoam developers
-------------------------------------------------------------------------------
License
    This file is part of siloFoam, derived from OpenFOAM v1912's
    interFoam/pEqn.H.  It is free software: you can
    redistribute it and/or modify it under the terms of the GNU General
    Public License as published by the Free Software Foundation, either
    version 3 of the License, or (at your option) any later version.
    siloFoam is distributed WITHOUT ANY WARRANTY; see the file LICENSE.
\*---------------------------------------------------------------------------*/
// granularInterFoam: interFoam's pEqn.H; the face forces (buoyancy, body
// force, surface tension) are those assembled in UEqn.H.
{
    if (correctPhi)
    {
        rAU.ref() = 1.0/UEqn.A();
    }
    else
    {
        rAU = 1.0/UEqn.A();
    }

    // SIMPLEC (PIMPLE { consistent yes; }): the pressure and the face
    // forces act through rAtU = 1/(A - H1), about dt/rho where the viscous
    // part dominates A, instead of 1/A, which vanishes as nu dt/dx^2 grows
    // (docs/numerics.md).  HbyA takes the difference at the current p_rgh:
    //   U = HbyA + rAU (F - grad p) = HbyA' + rAtU (F - grad p)
    // and the time-derivative flux correction (ddtCorr) uses rAtU too, so
    // that its weight rho rAtU/dt stays near 1 at any viscous number.
    tmp<volScalarField> rAtU(rAU());
    if (pimple.consistent())
    {
        rAtU = 1.0/(1.0/rAU() - UEqn.H1());
    }

    volVectorField HbyA(constrainHbyA(rAU()*UEqn.H(), U, p_rgh));
    surfaceScalarField phiHbyA("phiHbyA", fvc::flux(HbyA));

    // The old flux's departure from the interpolated velocity unless
    // fvSolution PIMPLE ddtFluxCorrection is none (ddtFluxCorrection.H):
    // standard (fvc::ddtCorr) weights it by 1 - |dphi|/|phi| and
    // rho rAtU/dt; full by 1 and rho rAU/dt, which takes deltaT out of
    // the steady face flux's pressure smoothing (docs/numerics.md
    // "2026-12-20")
    switch (ddtFluxCorrection)
    {
        case ddtFluxCorrectionType::standard:
            phiHbyA += MRF.zeroFilter
            (
                fvc::interpolate(rho*rAtU())*fvc::ddtCorr(U, phi, Uf)
            );
            break;
        case ddtFluxCorrectionType::full:
            phiHbyA += MRF.zeroFilter
            (
                fullDdtFluxCorrection(rho, rAU(), U, phi, Uf)
            );
            break;
        case ddtFluxCorrectionType::none:
            break;
    }

    MRF.makeRelative(phiHbyA);

    if (pimple.consistent())
    {
        const surfaceScalarField drivingFlux
        (
            fvc::snGrad(p_rgh)*mesh.magSf() - faceForceFlux
        );
        phiHbyA += fvc::interpolate(rAtU() - rAU())*drivingFlux;
        HbyA -= (rAU() - rAtU())*fvc::reconstruct(drivingFlux);
    }

    const surfaceScalarField rAUf("rAUf", fvc::interpolate(rAtU()));

    if (p_rgh.needReference())
    {
        fvc::makeRelative(phiHbyA, U);
        adjustPhi(phiHbyA, U, p_rgh);
        fvc::makeAbsolute(phiHbyA, U);
    }

    // Face forces of UEqn.H (surface tension, buoyancy, body force)
    surfaceScalarField phig(faceForceFlux*rAUf);

    phiHbyA += phig;

    // Update the pressure BCs to ensure flux consistency
    constrainPressure(p_rgh, U, phiHbyA, rAUf, MRF);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix p_rghEqn
        (
            fvm::laplacian(rAUf, p_rgh) == fvc::div(phiHbyA)
        );

        // Dilatancy, paper "source term": div(U) = -(1/phi) Dphi/Dt in the
        // grains (linearDilatancy.H); nothing for type none
        if (dilatancy->active())
        {
            p_rghEqn += dilatancy->divU();
        }

        p_rghEqn.setReference(pRefCell, getRefCellValue(p_rgh, pRefCell));

        p_rghEqn.solve(mesh.solver(p_rgh.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - p_rghEqn.flux();

            p_rgh.relax();

            U = HbyA + rAtU()*fvc::reconstruct((phig - p_rghEqn.flux())/rAUf);
            U.correctBoundaryConditions();
            fvOptions.correct(U);
        }
    }

    #include "continuityErrs.H"

    // Correct Uf if the mesh is moving
    fvc::correctUf(Uf, U, phi);

    // Make the fluxes relative to the mesh motion
    fvc::makeRelative(phi, U);

    p == p_rgh + rho*gh;

    if (p_rgh.needReference())
    {
        p += dimensionedScalar
        (
            "p",
            p.dimensions(),
            pRefValue - getRefCellValue(p, pRefCell)
        );
        p_rgh = p - rho*gh;
    }

    if (!correctPhi)
    {
        rAU.clear();
    }
}
