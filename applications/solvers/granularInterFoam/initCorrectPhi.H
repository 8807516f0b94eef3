// Start-up flux projection (interFoam's initCorrectPhi.H), with one change:
// a flux read from the start time is the converged flux of the run that
// wrote it and is kept.  Projecting it again changes it at the pcorr
// tolerance (the restart would not continue the run exactly) and removes the
// divergence that dilatancy gives it (docs/numerics.md, "Restart").

tmp<volScalarField> rAU;

const bool phiFromStartTime =
    IOobject("phi", runTime.timeName(), mesh, IOobject::MUST_READ)
   .typeHeaderOk<surfaceScalarField>(true);

if (correctPhi)
{
    rAU = new volScalarField
    (
        IOobject
        (
            "rAU",
            runTime.timeName(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("rAU", dimTime/dimDensity, 1)
    );

    #include "correctPhi.H"
}
else if (!phiFromStartTime)
{
    CorrectPhi
    (
        U,
        phi,
        p_rgh,
        dimensionedScalar("rAUf", dimTime/rho.dimensions(), 1),
        geometricZeroField(),
        pimple
    );

    #include "continuityErrs.H"
}
