/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
-------------------------------------------------------------------------------
Description
    The explicit part of the viscous stress, div(eta (grad U)^T), in one of
    two forms (granularProperties: viscousTranspose):

    gradEta (default)
        (grad U) & grad(eta).  For div(U) = 0,
        div(eta (grad U)^T) = (grad U) . grad(eta) + eta grad(div U),
        and the last part is dropped.  Discretely the cell-centred U is not
        divergence-free, and eta grad(div U) with eta ~ etaMax turns that
        error into a spurious force of order etaMax |div U|.
    interFoam
        div(eta dev2((grad U)^T)) as in interFoam's laminar model, kept to
        measure the difference (docs/numerics.md): in a column at rest it
        drives a circulation whose wall shear carries 6 % (mu(I)) to 34 %
        (Newtonian, nu = 1800) of the weight.

\*---------------------------------------------------------------------------*/

#ifndef viscousTransposeTerm_H
#define viscousTransposeTerm_H

#include "volFields.H"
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
    const volTensorField gradU(fvc::grad(U));

    if (props.viscousTranspose() == granularProperties::transposeForm::interFoam)
    {
        // fvSchemes: div(etaGradUT)
        return fvc::div(volTensorField("etaGradUT", muEff*dev2(T(gradU))));
    }

    // (grad U) . grad(eta) in cells whose faces all lie inside the grains
    const volScalarField alphaMin
    (
        fvc::cellReduce(fvc::interpolate(alpha)(), minEqOp<scalar>(), GREAT)
    );
    return pos0(alphaMin - 0.99)*(gradU & fvc::grad(muEff));
}

} // End namespace Foam

#endif

// ************************************************************************* //
