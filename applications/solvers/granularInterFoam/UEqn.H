/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2011-2019 OpenFOAM Foundation
    Copyright (C) 2019 OpenCFD Ltd.
    Copyright (C) 2026 siloFoam developers
-------------------------------------------------------------------------------
License
    This file is part of siloFoam, derived from OpenFOAM v1912's
    interFoam/UEqn.H.  It is free software: you can
    redistribute it and/or modify it under the terms of the GNU General
    Public License as published by the Free Software Foundation, either
    version 3 of the License, or (at your option) any later version.
    siloFoam is distributed WITHOUT ANY WARRANTY; see the file LICENSE.
\*---------------------------------------------------------------------------*/
    // Momentum, paper Eq. (1):
    //   d(rho U)/dt + div(rho U U) = -grad p + div(2 eta D) + rho g
    // with div(2 eta D) = div(eta grad U) + div(eta (grad U)^T), the second
    // part explicit, in the form chosen in fvSchemes viscousTranspose
    // (viscousTransposeModel.H)
    MRF.correctBoundaryVelocity(U);

    // Mixture dynamic viscosity: alpha-weighted eta of grains and air (with
    // dilatancy weighted by the medium fraction, linearDilatancy.H)
    const volScalarField muEff
    (
        "muEff",
        dilatancy->active()
      ? mediumViscosity(dilatancy->mediumFraction(), mixture)
      : rho*turbulence->nuEff()
    );

    // Its face values: fvSchemes interpolationSchemes interpolate(muEff),
    // linear or grainHarmonic (grainHarmonic.H)
    const surfaceScalarField muEffFace(fvc::interpolate(muEff));

    fvVectorMatrix UEqn
    (
        fvm::ddt(rho, U) + fvm::div(rhoPhi, U)      // inertia
      + MRF.DDt(rho, U)
      - fvm::laplacian(muEffFace, U)                // div(eta grad U)
      - viscousTranspose->divEtaGradUT(muEff, muEffFace)
                                                    // div(eta (grad U)^T)
     ==
        fvOptions(rho, U)
    );

    // Converged steps: the implicit stabilisation of the explicit term's
    // lag (etaDifference stabilisation c > 0, etaDifference.H)
    if (viscousTranspose->stabilised())
    {
        UEqn += viscousTranspose->stabilisation(muEff);
    }

    // Hele-Shaw front/back wall friction, paper Eq. (wall_NS): the implicit
    // sink F p+ U/|U| of the grains (HeleShaw.H); nothing for type none
    if (wallFriction->active())
    {
        UEqn += fvm::Sp(wallFriction->Sp(U), U);
    }

    UEqn.relax();

    fvOptions.constrain(UEqn);

    // Face forces (x |Sf|): surface tension, -gh grad(rho) (the p_rgh form of
    // rho gPerp) and the optional explicit body force rho gBody (ghSplit.H)
    surfaceScalarField faceForceFlux
    (
        "faceForceFlux",
        (mixture.surfaceTensionForce() - ghf*fvc::snGrad(rho))*mesh.magSf()
    );
    if (granularProps.bodyForce())
    {
        faceForceFlux += fvc::interpolate(rho)*(gBody & mesh.Sf());
    }

    if (pimple.momentumPredictor())
    {
        solve
        (
            UEqn
         ==
            fvc::reconstruct
            (
                faceForceFlux - fvc::snGrad(p_rgh)*mesh.magSf()
            )
        );

        fvOptions.correct(U);
    }
