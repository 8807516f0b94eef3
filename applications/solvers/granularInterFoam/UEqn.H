    // Momentum, paper Eq. (1):
    //   d(rho U)/dt + div(rho U U) = -grad p + div(2 eta D) + rho g
    MRF.correctBoundaryVelocity(U);

    fvVectorMatrix UEqn
    (
        fvm::ddt(rho, U) + fvm::div(rhoPhi, U)      // inertia
      + MRF.DDt(rho, U)
      + turbulence->divDevRhoReff(rho, U)           // -div(2 eta D), mu(I)
     ==
        fvOptions(rho, U)
    );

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
