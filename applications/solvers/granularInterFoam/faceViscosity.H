/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
-------------------------------------------------------------------------------
Description
    The mixture viscosity on the faces of the stress terms div(eta grad U)
    and div(eta (grad U)^T), in the form chosen by granularProperties
    'faceViscosity':

    interpolate (default)
        Linear interpolation of the cell mixture viscosity muEff, as
        fvm::laplacian(muEff, U) does by itself.

    rheology
        The grain viscosity is evaluated on each face from the face strain
        rate and the face pressure,
            eta_f = min(mu(I_f) p_f+/|gammaDot_f|, etaMax),
            grad(U)_f = interpolate(grad U) + n (snGrad(U) - n.interpolate(grad U)),
        then weighted with the face grain fraction like interFoam's mixture:
            mu_f = w_f rho_1 nu_1,f + (1 - w_f) rho_2 nu_2,f.
        At the edge of a dead zone, linear interpolation puts half of
        etaMax on the face between a resting and a sheared cell, a shear
        stress far above the yield stress mu p; the face rheology bounds
        it by mu_2 p, as the continuum does.  Needs the grain viscosity
        model muI.  docs/numerics.md "Face viscosity".
\*---------------------------------------------------------------------------*/

#ifndef faceViscosity_H
#define faceViscosity_H

#include "volFields.H"
#include "surfaceFields.H"
#include "fvcGrad.H"
#include "fvcSnGrad.H"
#include "surfaceInterpolate.H"
#include "incompressibleTwoPhaseMixture.H"
#include "granularProperties.H"
#include "muI.H"

namespace Foam
{

inline tmp<surfaceScalarField> faceViscosity
(
    const granularProperties& props,
    const volScalarField& muEff,
    const volScalarField& grainWeight,
    const incompressibleTwoPhaseMixture& mixture,
    const volVectorField& U
)
{
    typedef granularProperties::faceViscosityForm form;

    if (props.faceViscosity() == form::interpolate)
    {
        return fvc::interpolate(muEff);
    }

    const viscosityModels::muI* muIPtr =
        dynamic_cast<const viscosityModels::muI*>(&mixture.nuModel1());

    if (!muIPtr)
    {
        FatalIOErrorInFunction(props)
            << "Entry 'faceViscosity' in dictionary " << props.name()
            << " = rheology needs the grain viscosity model muI; phase "
            << mixture.phase1Name() << " uses "
            << mixture.nuModel1().type() << "." << nl
            << "    allowed with " << mixture.nuModel1().type()
            << ": interpolate" << nl << exit(FatalIOError);
    }
    const muIRheology& rheology = muIPtr->rheology();

    const fvMesh& mesh = U.mesh();
    const volScalarField& p = muIRheology::confiningPressure
    (
        U, viscosityModels::muI::typeName, mixture.phase1Name()
    );

    // Face velocity gradient: interpolated, with its normal part from the
    // compact two-cell difference
    const surfaceVectorField nf(mesh.Sf()/mesh.magSf());
    surfaceTensorField gradUf(fvc::interpolate(fvc::grad(U)));
    gradUf += nf*(fvc::snGrad(U) - (nf & gradUf));

    const surfaceScalarField gammaDotf(sqrt(2.0)*mag(symm(gradUf)));
    const surfaceScalarField pf(fvc::interpolate(p));

    // Grain kinematic viscosity on the faces, nu = eta/rho of the model
    surfaceScalarField nu1f(fvc::interpolate(mixture.nuModel1().nu()));
    const scalar rhoModel = rheology.rho();
    {
        scalarField& nu = nu1f.primitiveFieldRef();
        const scalarField& g = gammaDotf.primitiveField();
        const scalarField& pp = pf.primitiveField();
        forAll(nu, facei)
        {
            nu[facei] = rheology.eta(g[facei], pp[facei])/rhoModel;
        }
    }
    forAll(nu1f.boundaryField(), patchi)
    {
        fvsPatchScalarField& nu = nu1f.boundaryFieldRef()[patchi];
        const fvsPatchScalarField& g = gammaDotf.boundaryField()[patchi];
        const fvsPatchScalarField& pp = pf.boundaryField()[patchi];
        forAll(nu, facei)
        {
            nu[facei] = rheology.eta(g[facei], pp[facei])/rhoModel;
        }
    }

    const surfaceScalarField wf
    (
        fvc::interpolate(min(max(grainWeight, scalar(0)), scalar(1)))
    );

    return tmp<surfaceScalarField>::New
    (
        "muEffFace",
        wf*mixture.rho1()*nu1f
      + (scalar(1) - wf)*mixture.rho2()
       *fvc::interpolate(mixture.nuModel2().nu())
    );
}

} // End namespace Foam

#endif

// ************************************************************************* //
