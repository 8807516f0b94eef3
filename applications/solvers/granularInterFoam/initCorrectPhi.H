/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2011-2019 OpenFOAM Foundation
    Copyright (C) 2019 OpenCFD Ltd.
    Copyright (C) 2026 siloFoam developers
-------------------------------------------------------------------------------
License
    This file is part of siloFoam, derived from OpenFOAM v1912's
    interFoam/initCorrectPhi.H.  It is free software: you can
    redistribute it and/or modify it under the terms of the GNU General
    Public License as published by the Free Software Foundation, either
    version 3 of the License, or (at your option) any later version.
    siloFoam is distributed WITHOUT ANY WARRANTY; see the file LICENSE.
\*---------------------------------------------------------------------------*/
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
