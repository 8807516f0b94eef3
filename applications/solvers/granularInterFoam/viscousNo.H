// Viscous number nu dt/dx^2 of the step about to be taken (see setDeltaT.H).
// Evaluated only when system/controlDict sets maxViscousNo.

const scalar maxViscousNo
(
    runTime.controlDict().getOrDefault<scalar>("maxViscousNo", -1)
);

scalar viscousNo = 0;

if (maxViscousNo > 0)
{
    // sum_f |Sf|/|d| per cell; dx^2 = 2 nD V/sum
    const scalarField invDx2
    (
        fvc::surfaceSum(mesh.magSf()*mesh.deltaCoeffs())().primitiveField()
       /(2*mesh.nSolutionD()*mesh.V().field())
    );

    viscousNo =
        gMax(mixture.nu()().primitiveField()*invDx2)*runTime.deltaTValue();

    Info<< "Viscous number max: " << viscousNo << endl;
}
