/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2011-2019 OpenFOAM Foundation
    Copyright (C) 2019 OpenCFD Ltd.
    Copyright (C) 2026 siloFoam developers
-------------------------------------------------------------------------------
License
    This file is part of siloFoam, derived from OpenFOAM v1912's
    interFoam/createFields.H.  It is free software: you can
    redistribute it and/or modify it under the terms of the GNU General
    Public License as published by the Free Software Foundation, either
    version 3 of the License, or (at your option) any later version.
    siloFoam is distributed WITHOUT ANY WARRANTY; see the file LICENSE.
\*---------------------------------------------------------------------------*/
// granularInterFoam: interFoam's createFields.H with the pressure p created
// before the mixture and gravity split into a p_rgh part and an optional
// explicit body force (ghSplit.H).

#include "createRDeltaT.H"

Info<< "Reading field p_rgh\n" << endl;
volScalarField p_rgh
(
    IOobject
    (
        "p_rgh",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);
fieldChecks::checkFinite(p_rgh);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);
fieldChecks::checkFinite(U);

#include "createPhi.H"

// The total pressure p exists before the mixture: the mu(I) viscosity looks
// it up.  Its value is set from p_rgh + rho*gh below, and the mixture is
// corrected again then, so the first time step sees the real pressure.
volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedScalar(p_rgh.dimensions(), Zero),
    calculatedFvPatchScalarField::typeName
);

Info<< "Reading transportProperties\n" << endl;
startupChecks::checkPhaseFraction(mesh);
startupChecks::checkTransportProperties(mesh);
immiscibleIncompressibleTwoPhaseMixture mixture(U, phi);

volScalarField& alpha1(mixture.alpha1());
volScalarField& alpha2(mixture.alpha2());

const dimensionedScalar& rho1 = mixture.rho1();
const dimensionedScalar& rho2 = mixture.rho2();


// Need to store rho for ddt(rho, U)
volScalarField rho
(
    IOobject
    (
        "rho",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT
    ),
    alpha1*rho1 + alpha2*rho2
);
rho.oldTime();


// Mass flux
surfaceScalarField rhoPhi
(
    IOobject
    (
        "rhoPhi",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    fvc::interpolate(rho)*phi
);


// Construct incompressible turbulence model
autoPtr<incompressible::turbulenceModel> turbulence
(
    incompressible::turbulenceModel::New(U, phi, mixture)
);


#include "readGravitationalAcceleration.H"
startupChecks::checkGravity(g);
#include "readhRef.H"
#include "readGranularProperties.H"
#include "ghSplit.H"

// Front/back wall friction (granularProperties/wallFriction; none if absent)
autoPtr<wallFrictionModel> wallFriction
(
    wallFrictionModel::New(granularProps, alpha1, p)
);

// The explicit part of the viscous stress, div(eta (grad U)^T)
// (fvSchemes/viscousTranspose; etaDifference if absent)
autoPtr<viscousTransposeModel> viscousTranspose
(
    viscousTransposeModel::New(U, alpha1)
);

// The face viscosity's scheme (fvSchemes interpolationSchemes
// interpolate(muEff): linear, or grainHarmonic between grain cells),
// selected here once so that a bad entry stops the run before it starts
Info<< "    interpolate(muEff) "
    << surfaceInterpolationScheme<scalar>::New
       (
           mesh, mesh.interpolationScheme("interpolate(muEff)")
       )->type() << nl;

p == p_rgh + rho*gh;

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell
(
    p,
    p_rgh,
    pimple.dict(),
    pRefCell,
    pRefValue
);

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

// Dilatancy of the grains, from the real pressure (granularProperties/
// dilatancy; none if absent)
autoPtr<dilatancyModel> dilatancy
(
    dilatancyModel::New(granularProps, mixture.nuModel1(), alpha1, U, p)
);

mesh.setFluxRequired(p_rgh.name());
mesh.setFluxRequired(alpha1.name());

// Viscosity from the real pressure before the first time step
mixture.correct();

#include "createMRF.H"
#include "createFvOptions.H"
