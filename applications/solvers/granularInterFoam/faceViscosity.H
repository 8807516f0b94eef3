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
    The viscosity on the faces for div(eta grad U) and the transpose term,
    interpolated as granularProperties 'faceViscosity' says:

    linear (default)
        eta_f = w eta_P + (1 - w) eta_N, OpenFOAM's Gauss linear.

    harmonic
        1/eta_f = w/eta_P + (1 - w)/eta_N: the viscosity of two layers in
        series, so that the shear stress is continuous across the face.
        Where eta jumps from etaMax in a dead zone to the flowing value
        (the orifice lips, the dead-zone boundary) the linear mean is about
        etaMax/2 and drags the flowing cell; the harmonic one is about
        twice the flowing value.  Used between grain cells only (face
        alpha >= 0.99); across the grain-air interface the linear mean is
        kept (harmonic there let the top grain layer of the Bagnold chute
        decouple through the air: docs/numerics.md "The harmonic face
        viscosity").  Zero viscosities (grains at p <= 0) are floored at
        1e-15 of the largest, so a face next to one gets ~0.

\*---------------------------------------------------------------------------*/

#ifndef faceViscosity_H
#define faceViscosity_H

#include "volFields.H"
#include "surfaceFields.H"
#include "surfaceInterpolate.H"
#include "granularProperties.H"

namespace Foam
{

inline tmp<surfaceScalarField> faceViscosity
(
    const granularProperties& props,
    const volScalarField& muEff,
    const volScalarField& alpha
)
{
    if
    (
        props.faceViscosity()
     == granularProperties::faceInterpolation::linear
    )
    {
        return fvc::interpolate(muEff);
    }

    const dimensionedScalar muFloor
    (
        "muFloor",
        muEff.dimensions(),
        1e-15*max(gMax(muEff.primitiveField()), VSMALL)
    );
    const volScalarField rMu("rMuEff", 1/max(muEff, muFloor));
    tmp<surfaceScalarField> tmuF
    (
        surfaceScalarField::New("muEffFace", 1/fvc::interpolate(rMu))
    );

    // Harmonic between grain cells only: across the grain-air interface
    // (a face alpha below 0.99) the linear mean, as interFoam
    const surfaceScalarField alphaf(fvc::interpolate(alpha));
    const surfaceScalarField muLinear(fvc::interpolate(muEff));
    surfaceScalarField& muF = tmuF.ref();
    forAll(muF, facei)
    {
        if (alphaf[facei] < 0.99)
        {
            muF[facei] = muLinear[facei];
        }
    }
    forAll(muF.boundaryField(), patchi)
    {
        fvsPatchScalarField& mup = muF.boundaryFieldRef()[patchi];
        const fvsPatchScalarField& ap = alphaf.boundaryField()[patchi];
        const fvsPatchScalarField& mlp = muLinear.boundaryField()[patchi];
        forAll(mup, facei)
        {
            if (ap[facei] < 0.99)
            {
                mup[facei] = mlp[facei];
            }
        }
    }
    return tmuF;
}

} // End namespace Foam

#endif

// ************************************************************************* //
