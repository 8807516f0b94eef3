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
