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
-------------------------------------------------------------------------------
Description
    The explicit part of the viscous stress, div(eta (grad U)^T), paper
    Eq. (1), in the form chosen by granularProperties 'viscousTranspose':

    etaDifference (default)
        For div(U) = 0, div(eta (grad U)^T) = (grad U).grad(eta): only the
        variation of eta contributes.  It is evaluated in flux form as

            1/V sum_f (eta_f - eta_P) Sf . (grad U)^T_f

        i.e. interFoam's face sum minus eta_P times the same sum, so it is
        exactly zero wherever eta is uniform.  interFoam's form keeps
        eta_P sum_f Sf.(grad U)^T_f ~ eta grad(div U), which multiplies the
        divergence error of the cell-centred U by eta ~ etaMax.  The term
        is switched off in cells that touch the grain-air interface
        (a face value of alpha below 0.99), where eta jumps by ~1e7 in one
        cell; there the free surface keeps the implicit part only.

    interFoam
        div(eta dev2((grad U)^T)) exactly as interFoam's laminar model.
        Kept for comparison: in a grain column at rest it drives a
        circulation whose wall shear carries 6 % of the weight
        (tests/verification/test_column_at_rest.py).

    none
        Drops the term (div(eta grad U) only): exact for uniform eta.

    fvSchemes needs div(etaGradUT) only for the interFoam form.

    transposeStabilisationFaces (with transposeStabilisation c > 0)
        all (default): K_f = c |eta_N - eta_P| on every face, the free
        surface included, where |eta_N - eta_P| is about etaMax although
        the transpose term is off there.  bulk: only on faces of two cells
        where the transpose term acts (no interface cell).  Measured at
        dt 0.025 (docs/numerics.md "2026-12-18"): on the 128 x 128 silo,
        with all the lag of K at the free surface drives the air at up to
        4.3 sqrt(g d) and carries grains to the top; with bulk the air
        stays at 0.47.  On the 192 x 192 silo a second driver remains.

    transposeAtWalls (etaDifference)
        On a wall with one velocity (noSlip) the traction of the transpose
        stress, Sf.(grad U)^T = grad(U.Sf), is exactly zero: U has no
        tangential derivative there and dU_n/dn = 0 by continuity.
        cellGradient (default) evaluates it with the cell gradient
        extrapolated to the wall, which keeps the cell's tangential
        derivatives: on walls along the mesh lines they are small, on a
        wall oblique to them (the conical hopper) the term feeds back
        into U and the converged scheme diverges.  zero drops it, on
        noSlip walls and on coulombWall walls (where it is zero while the
        wall sticks, and its normal part -div_t(U_t) small where it slides).

    transposeStabilisation c > 0 (converged steps)
        The explicit term, lagged by one outer iteration, is as large as
        the implicit div(eta grad U) where eta jumps from etaMax to the
        flowing value, and at viscous numbers nu dt/dx^2 >> 1 the lagged
        iteration diverges.  Both-sides diffusion adds the same Laplacian
        implicitly and explicitly,
            - laplacian(K, U) + laplacian(K, U^k),  K_f = c |eta_N - eta_P|,
        which damps the lag and cancels when the outer iterations have
        converged (U = U^k).  docs/numerics.md "Converged steps".

\*---------------------------------------------------------------------------*/

#ifndef viscousTransposeTerm_H
#define viscousTransposeTerm_H

#include "volFields.H"
#include "surfaceFields.H"
#include "fvcGrad.H"
#include "fvcSnGrad.H"
#include "fvcLaplacian.H"
#include "fvmLaplacian.H"
#include "fvMatrices.H"
#include "fvcDiv.H"
#include "fvcCellReduce.H"
#include "coulombWallFvPatchVectorField.H"
#include "fvcSurfaceIntegrate.H"
#include "surfaceInterpolate.H"
#include "granularProperties.H"

namespace Foam
{

//- Cells with a face value of alpha below 0.99: the grain-air interface,
//  where the etaDifference transpose term is switched off
inline boolList interfaceCells(const volScalarField& alpha)
{
    const fvMesh& mesh = alpha.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalarField& w = mesh.weights().primitiveField();
    const scalarField& a = alpha.primitiveField();
    const scalar alphaBulk = 0.99;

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
        const fvPatchScalarField& ap = alpha.boundaryField()[patchi];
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


//- Whether a patch field has one value on all its faces (of this rank)
inline bool uniformValue(const fvPatchVectorField& Up)
{
    forAll(Up, facei)
    {
        if (mag(Up[facei] - Up[0]) > SMALL) return false;
    }
    return true;
}

inline tmp<volVectorField> viscousTransposeTerm
(
    const granularProperties& props,
    const volScalarField& muEff,
    const surfaceScalarField& muEffFace,
    const volScalarField& alpha,
    const volVectorField& U
)
{
    typedef granularProperties::transposeForm form;
    typedef granularProperties::wallTraction wallTraction;

    if (props.viscousTranspose() == form::none)
    {
        return tmp<volVectorField>::New
        (
            IOobject("etaGradUT", U.time().timeName(), U.mesh()),
            U.mesh(),
            dimensionedVector(muEff.dimensions()*dimVelocity/dimArea, Zero)
        );
    }

    const volTensorField gradU(fvc::grad(U));

    if (props.viscousTranspose() == form::interFoam)
    {
        return fvc::div(volTensorField("etaGradUT", muEff*dev2(T(gradU))));
    }

    // etaDifference, in one pass over the faces:
    //   res_P = 1/V_P sum_f (eta_f - eta_P) Sf.(grad U)^T_f
    // with eta_f the face viscosity of the Laplacian (faceViscosity.H),
    // zeroed in the cells of the grain-air interface (interfaceCells)
    const fvMesh& mesh = U.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalarField& w = mesh.weights().primitiveField();
    const vectorField& Sf = mesh.Sf().primitiveField();
    const tensorField& G = gradU.primitiveField();
    const scalarField& mu = muEff.primitiveField();
    const scalarField& muF = muEffFace.primitiveField();

    tmp<volVectorField> tres
    (
        tmp<volVectorField>::New
        (
            IOobject("etaGradUT", U.time().timeName(), mesh),
            mesh,
            dimensionedVector(muEff.dimensions()*dimVelocity/dimArea, Zero)
        )
    );
    vectorField& res = tres.ref().primitiveFieldRef();
    const boolList interfaceCell(interfaceCells(alpha));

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
        if (pp.size() == 0) continue;

        const labelUList& fc = pp.faceCells();
        const vectorField& Sfp = pp.Sf();
        const fvPatchTensorField& Gp = gradU.boundaryField()[patchi];
        const fvsPatchScalarField& muFp = muEffFace.boundaryField()[patchi];

        const fvPatchVectorField& Up = U.boundaryField()[patchi];
        if
        (
            props.transposeAtWalls() == wallTraction::zero
         && !Gp.coupled()
         && (
                (Up.fixesValue() && uniformValue(Up))
             || isA<coulombWallFvPatchVectorField>(Up)
            )
        )
        {
            // transposeAtWalls zero, on a wall with one velocity (noSlip):
            // the traction Sf.(grad U)^T = grad(U.Sf) is zero there (no
            // tangential derivative; dU_n/dn = 0 by continuity); on a
            // Coulomb wall while it sticks, nearly where it slides
            continue;
        }

        tensorField Gb(Gp);
        const scalarField& mub = muFp;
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

//- The both-sides diffusion of the transpose term (c = 0: nothing)
inline tmp<fvVectorMatrix> transposeStabilisation
(
    const granularProperties& props,
    const volScalarField& muEff,
    const volScalarField& alpha,
    const volVectorField& U
)
{
    surfaceScalarField K
    (
        "transposeStabilisation",
        props.transposeStabilisation()
       *mag(fvc::snGrad(muEff))/U.mesh().deltaCoeffs()
    );

    // transposeStabilisationFaces bulk: only where the transpose term acts
    // (faces of two grain-bulk cells); at the free surface K would be
    // about etaMax and its lag drives the air (docs/numerics.md
    // "2026-12-18")
    if
    (
        props.transposeStabilisationFaces()
     == granularProperties::stabilisationFaces::bulk
    )
    {
        const fvMesh& mesh = U.mesh();
        const boolList interface(interfaceCells(alpha));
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

    return fvc::laplacian(K, U) - fvm::laplacian(K, U);
}

} // End namespace Foam

#endif

// ************************************************************************* //
