/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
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

\*---------------------------------------------------------------------------*/

#ifndef viscousTransposeTerm_H
#define viscousTransposeTerm_H

#include "volFields.H"
#include "surfaceFields.H"
#include "fvcGrad.H"
#include "fvcDiv.H"
#include "fvcCellReduce.H"
#include "fvcSurfaceIntegrate.H"
#include "surfaceInterpolate.H"
#include "granularProperties.H"

namespace Foam
{

inline tmp<volVectorField> viscousTransposeTerm
(
    const granularProperties& props,
    const volScalarField& muEff,
    const volScalarField& alpha,
    const volVectorField& U
)
{
    typedef granularProperties::transposeForm form;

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

    // etaDifference
    const surfaceTensorField gradUTf(fvc::interpolate(T(gradU)));
    const surfaceVectorField& Sf = U.mesh().Sf();

    const volScalarField alphaMin
    (
        fvc::cellReduce(fvc::interpolate(alpha)(), minEqOp<scalar>(), GREAT)
    );

    return
        pos0(alphaMin - 0.99)
       *(
            fvc::surfaceIntegrate(Sf & (fvc::interpolate(muEff)*gradUTf))
          - muEff*fvc::surfaceIntegrate(Sf & gradUTf)
        );
}

} // End namespace Foam

#endif

// ************************************************************************* //
