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

#include "muIRheology.H"
#include "fvcGrad.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::muIRheology::capForm>
Foam::muIRheology::capFormNames
({
    { capForm::min, "min" },
    { capForm::harmonic, "harmonic" },
    { capForm::smooth, "smooth" },
});

const Foam::wordList Foam::muIRheology::keywords
({
    "mu_s", "dmu", "I0", "d", "etaMax", "etaMaxCap"
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Apply a point kernel to (gammaDot, p) over cells and boundary faces
template<class Kernel>
Foam::tmp<Foam::volScalarField> pointwise
(
    const Foam::word& name,
    const Foam::dimensionSet& dims,
    const Foam::volScalarField& gammaDot,
    const Foam::volScalarField& p,
    const Kernel& kernel
)
{
    using namespace Foam;

    tmp<volScalarField> tres
    (
        new volScalarField
        (
            IOobject
            (
                name,
                p.time().timeName(),
                p.mesh(),
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            p.mesh(),
            dimensionedScalar(dims, Zero)
        )
    );
    volScalarField& res = tres.ref();

    scalarField& ri = res.primitiveFieldRef();
    const scalarField& gi = gammaDot.primitiveField();
    const scalarField& pi = p.primitiveField();
    forAll(ri, celli)
    {
        ri[celli] = kernel(gi[celli], pi[celli]);
    }

    volScalarField::Boundary& rb = res.boundaryFieldRef();
    forAll(rb, patchi)
    {
        scalarField& rp = rb[patchi];
        const scalarField& gp = gammaDot.boundaryField()[patchi];
        const scalarField& pp = p.boundaryField()[patchi];
        forAll(rp, facei)
        {
            rp[facei] = kernel(gp[facei], pp[facei]);
        }
    }

    return tres;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::muIRheology::muIRheology(const dictionary& coeffs, scalar rho)
:
    muS_(0), dMu_(0), I0_(1), d_(1), rho_(1), etaMax_(1),
    cap_(capForm::min)
{
    read(coeffs, rho);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::muIRheology::read(const dictionary& coeffs, scalar rho)
{
    using namespace granularEntryChecks;

    muS_ = readScalar(coeffs, "mu_s", range::ge(0));
    dMu_ = readScalar(coeffs, "dmu", range::ge(0));
    I0_ = readScalar(coeffs, "I0", range::gt(0));
    d_ = readScalar(coeffs, "d", range::gt(0));
    etaMax_ = readScalar(coeffs, "etaMax", range::gt(0));
    cap_ = capFormNames
    [
        readOptionalWord(coeffs, "etaMaxCap", capFormNames.names(), "min")
    ];

    if (!granularEntryChecks::range::gt(0).contains(rho))
    {
        FatalIOErrorInFunction(coeffs)
            << "Grain density rho = " << rho << " (the phase's 'rho' entry"
            << " in the dictionary enclosing " << coeffs.name()
            << ") is out of range." << nl
            << "    allowed range: (0, 1e+15]" << nl
            << exit(FatalIOError);
    }
    rho_ = rho;
}


Foam::tmp<Foam::volScalarField>
Foam::muIRheology::shearRate(const volVectorField& U)
{
    return sqrt(2.0)*mag(symm(fvc::grad(U)));
}


const Foam::volScalarField& Foam::muIRheology::confiningPressure
(
    const volVectorField& U,
    const word& modelType,
    const word& phaseName
)
{
    const volScalarField* pPtr = U.db().findObject<volScalarField>("p");

    if (!pPtr)
    {
        FatalErrorInFunction
            << "viscosity model " << modelType << " for phase " << phaseName
            << " needs the pressure field 'p', which is not registered."
            << nl << "    Use granularInterFoam (it creates p before the"
            << " mixture)." << exit(FatalError);
    }
    return *pPtr;
}


Foam::tmp<Foam::volScalarField>
Foam::muIRheology::deviatoricShearRate(const volVectorField& U)
{
    const fvMesh& mesh = U.mesh();
    const Vector<label>& solved = mesh.solutionD();
    const direction diagonal[3] = {symmTensor::XX, symmTensor::YY,
                                   symmTensor::ZZ};
    symmTensor P(Zero);
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solved[d] == 1)
        {
            P.component(diagonal[d]) = 1;
        }
    }
    P /= mesh.nSolutionD();

    const volSymmTensorField D(symm(fvc::grad(U)));
    return sqrt(2.0)*mag(D - tr(D)*P);
}


Foam::tmp<Foam::volScalarField> Foam::muIRheology::I
(
    const volScalarField& gammaDot,
    const volScalarField& p
) const
{
    return pointwise
    (
        "I", dimless, gammaDot, p,
        [this](scalar g, scalar pp) { return this->I(g, pp); }
    );
}


Foam::tmp<Foam::volScalarField> Foam::muIRheology::mu
(
    const volScalarField& gammaDot,
    const volScalarField& p
) const
{
    return pointwise
    (
        "muI", dimless, gammaDot, p,
        [this](scalar g, scalar pp) { return this->mu(this->I(g, pp)); }
    );
}


Foam::tmp<Foam::volScalarField> Foam::muIRheology::eta
(
    const volScalarField& gammaDot,
    const volScalarField& p
) const
{
    return pointwise
    (
        "eta", dimDynamicViscosity, gammaDot, p,
        [this](scalar g, scalar pp) { return this->eta(g, pp); }
    );
}


Foam::tmp<Foam::volScalarField> Foam::muIRheology::cappedIndicator
(
    const volScalarField& gammaDot,
    const volScalarField& p
) const
{
    return pointwise
    (
        "etaCapped", dimless, gammaDot, p,
        [this](scalar g, scalar pp) { return scalar(this->capped(g, pp)); }
    );
}


// ************************************************************************* //
