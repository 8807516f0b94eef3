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

#include "etaDifference.H"
#include "granularEntryChecks.H"
#include "coulombWallFvPatchVectorField.H"
#include "fvcGrad.H"
#include "fvcSnGrad.H"
#include "fvcLaplacian.H"
#include "fvmLaplacian.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscousTransposeModels
{
    defineTypeNameAndDebug(etaDifference, 0);
    addToRunTimeSelectionTable
    (
        viscousTransposeModel,
        etaDifference,
        dictionary
    );
}
}

const Foam::Enum
<
    Foam::viscousTransposeModels::etaDifference::wallTractionType
>
Foam::viscousTransposeModels::etaDifference::wallTractionNames
({
    { wallTractionType::cellGradient, "cellGradient" },
    { wallTractionType::zero, "zero" },
});

const Foam::Enum<Foam::viscousTransposeModels::etaDifference::faceSet>
Foam::viscousTransposeModels::etaDifference::faceSetNames
({
    { faceSet::all, "all" },
    { faceSet::bulk, "bulk" },
});

const Foam::scalar Foam::viscousTransposeModels::etaDifference::alphaBulk
(
    0.99
);


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Whether a patch field has one value on all its faces (of this rank)
bool uniformValue(const Foam::fvPatchVectorField& Up)
{
    forAll(Up, facei)
    {
        if (Foam::mag(Up[facei] - Up[0]) > Foam::SMALL) return false;
    }
    return true;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscousTransposeModels::etaDifference::etaDifference
(
    const dictionary& dict,
    const volVectorField& U,
    const volScalarField& alpha
)
:
    viscousTransposeModel(dict, U, alpha),
    wallTraction_
    (
        wallTractionNames[granularEntryChecks::readOptionalWord
        (
            dict, "wallTraction", wallTractionNames.names(), "zero"
        )]
    ),
    stabilisation_
    (
        dict.found("stabilisation")
      ? granularEntryChecks::readScalar
        (
            dict, "stabilisation", granularEntryChecks::range::closed(0, 10)
        )
      : 1
    ),
    stabilisationFaces_
    (
        faceSetNames[granularEntryChecks::readOptionalWord
        (
            dict, "stabilisationFaces", faceSetNames.names(), "bulk"
        )]
    )
{
    granularEntryChecks::checkKeywords
    (
        dict,
        {"type", "wallTraction", "stabilisation", "stabilisationFaces"}
    );

    Info<< "        wallTraction " << wallTractionNames[wallTraction_] << nl
        << "        stabilisation " << stabilisation_ << nl
        << "        stabilisationFaces "
        << faceSetNames[stabilisationFaces_] << nl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::boolList
Foam::viscousTransposeModels::etaDifference::interfaceCells() const
{
    const fvMesh& mesh = alpha_.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalarField& w = mesh.weights().primitiveField();
    const scalarField& a = alpha_.primitiveField();

    boolList interface(mesh.nCells(), false);
    forAll(own, facei)
    {
        const scalar wf = w[facei];
        if (wf*a[own[facei]] + (1 - wf)*a[nei[facei]] < alphaBulk)
        {
            interface[own[facei]] = true;
            interface[nei[facei]] = true;
        }
    }
    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& pp = mesh.boundary()[patchi];
        if (pp.size() == 0) continue;
        const fvPatchScalarField& ap = alpha_.boundaryField()[patchi];
        scalarField ab(ap);
        if (ap.coupled())
        {
            const scalarField& wp = mesh.weights().boundaryField()[patchi];
            ab = wp*ap.patchInternalField() + (1 - wp)*ap.patchNeighbourField();
        }
        const labelUList& fc = pp.faceCells();
        forAll(fc, facei)
        {
            if (ab[facei] < alphaBulk) interface[fc[facei]] = true;
        }
    }
    return interface;
}


bool Foam::viscousTransposeModels::etaDifference::zeroTraction
(
    const label patchi
) const
{
    const fvPatchVectorField& Up = U_.boundaryField()[patchi];
    return
        wallTraction_ == wallTractionType::zero
     && !Up.coupled()
     && (
            (Up.fixesValue() && uniformValue(Up))
         || isA<coulombWallFvPatchVectorField>(Up)
        );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volVectorField>
Foam::viscousTransposeModels::etaDifference::divEtaGradUT
(
    const volScalarField& muEff,
    const surfaceScalarField& muEffFace
) const
{
    // In one pass over the faces:
    //   res_P = 1/V_P sum_f (eta_f - eta_P) Sf.(grad U)^T_f
    // with eta_f the face viscosity of the Laplacian, zeroed in the cells
    // of the grain-air interface
    const volTensorField gradU(fvc::grad(U_));
    const fvMesh& mesh = U_.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalarField& w = mesh.weights().primitiveField();
    const vectorField& Sf = mesh.Sf().primitiveField();
    const tensorField& G = gradU.primitiveField();
    const scalarField& mu = muEff.primitiveField();
    const scalarField& muF = muEffFace.primitiveField();

    tmp<volVectorField> tres(zeroTerm(muEff));
    vectorField& res = tres.ref().primitiveFieldRef();
    const boolList interfaceCell(interfaceCells());

    forAll(own, facei)
    {
        const label P = own[facei];
        const label N = nei[facei];
        const scalar wf = w[facei];
        const vector t = Sf[facei] & (wf*G[P].T() + (1 - wf)*G[N].T());
        const scalar muf = muF[facei];
        res[P] += (muf - mu[P])*t;
        res[N] -= (muf - mu[N])*t;
    }

    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& pp = mesh.boundary()[patchi];
        if (pp.size() == 0 || zeroTraction(patchi)) continue;

        const labelUList& fc = pp.faceCells();
        const vectorField& Sfp = pp.Sf();
        const fvPatchTensorField& Gp = gradU.boundaryField()[patchi];
        const scalarField& mub = muEffFace.boundaryField()[patchi];

        tensorField Gb(Gp);
        if (Gp.coupled())
        {
            const scalarField& wp = mesh.weights().boundaryField()[patchi];
            Gb = wp*Gp.patchInternalField() + (1 - wp)*Gp.patchNeighbourField();
        }

        forAll(fc, facei)
        {
            const label P = fc[facei];
            res[P] += (mub[facei] - mu[P])*(Sfp[facei] & Gb[facei].T());
        }
    }

    const scalarField& V = mesh.V();
    forAll(res, celli)
    {
        res[celli] = interfaceCell[celli] ? Zero : res[celli]/V[celli];
    }
    tres.ref().correctBoundaryConditions();

    return tres;
}


Foam::tmp<Foam::fvVectorMatrix>
Foam::viscousTransposeModels::etaDifference::stabilisation
(
    const volScalarField& muEff
) const
{
    surfaceScalarField K
    (
        "transposeStabilisation",
        stabilisation_*mag(fvc::snGrad(muEff))/U_.mesh().deltaCoeffs()
    );

    // bulk: only where the transpose term acts (faces of two grain-bulk
    // cells); at the free surface K would be about etaMax and its lag
    // drives the air
    if (stabilisationFaces_ == faceSet::bulk)
    {
        const fvMesh& mesh = U_.mesh();
        const boolList interface(interfaceCells());
        const labelUList& own = mesh.owner();
        const labelUList& nei = mesh.neighbour();
        scalarField& Ki = K.primitiveFieldRef();
        forAll(Ki, facei)
        {
            if (interface[own[facei]] || interface[nei[facei]]) Ki[facei] = 0;
        }
        forAll(mesh.boundary(), patchi)
        {
            const labelUList& fc = mesh.boundary()[patchi].faceCells();
            scalarField& Kp = K.boundaryFieldRef()[patchi];
            forAll(Kp, facei)
            {
                if (interface[fc[facei]]) Kp[facei] = 0;
            }
        }
    }

    return fvc::laplacian(K, U_) - fvm::laplacian(K, U_);
}


// ************************************************************************* //
