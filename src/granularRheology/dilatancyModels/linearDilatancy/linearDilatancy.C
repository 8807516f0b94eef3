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

#include "linearDilatancy.H"
#include "granularEntryChecks.H"
#include "grainRheology.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dilatancyModels
{
    defineTypeNameAndDebug(linearDilatancy, 0);
    addToRunTimeSelectionTable(dilatancyModel, linearDilatancy, dictionary);
}
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

const Foam::muIRheology&
Foam::dilatancyModels::linearDilatancy::rheologyOf
(
    const viscosityModel& model
)
{
    const muIRheology* rheology = grainRheology(model);
    if (!rheology)
    {
        FatalErrorInFunction
            << "dilatancy type " << typeName << " needs the inertial number"
            << " of a mu(I) grain viscosity model (muI or nonlocalFluidity);"
            << " the grain phase uses " << model.type() << '.' << nl
            << exit(FatalError);
    }
    return *rheology;
}


void Foam::dilatancyModels::linearDilatancy::markBulk()
{
    // A cell is bulk if it and all its face neighbours are well filled
    const scalar alphaMin = 0.5*phiMin_/phiMax_;
    const fvMesh& mesh = alpha_.mesh();
    const scalarField& alpha = alpha_.primitiveField();

    bulk_ = pos0(alpha - alphaMin);

    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    forAll(own, facei)
    {
        if (min(alpha[own[facei]], alpha[nei[facei]]) < alphaMin)
        {
            bulk_[own[facei]] = 0;
            bulk_[nei[facei]] = 0;
        }
    }
    forAll(alpha_.boundaryField(), patchi)
    {
        const fvPatchScalarField& ap = alpha_.boundaryField()[patchi];
        const scalarField alphaOut
        (
            ap.coupled() ? ap.patchNeighbourField()() : scalarField(ap)
        );
        const labelUList& faceCells = ap.patch().faceCells();
        forAll(faceCells, facei)
        {
            if (alphaOut[facei] < alphaMin)
            {
                bulk_[faceCells[facei]] = 0;
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dilatancyModels::linearDilatancy::linearDilatancy
(
    const dictionary& dict,
    const viscosityModel& grainViscosity,
    const volScalarField& alpha,
    const volVectorField& U,
    const volScalarField& p
)
:
    dilatancyModel(dict, grainViscosity, alpha, U, p),
    phiMax_(0),
    phiMin_(0),
    phiG_(0),
    relaxation_(1),
    sign_(1),
    rheology_(rheologyOf(grainViscosity)),
    phiEq_
    (
        IOobject
        (
            "packingFraction." + alpha.group(),
            U.time().timeName(),
            U.db(),
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        U.mesh(),
        dimensionedScalar(dimless, Zero)
    ),
    rTau_
    (
        IOobject("rTau", U.time().timeName(), U.mesh()),
        U.mesh(),
        dimensionedScalar(dimless/dimTime, Zero)
    ),
    pConf_
    (
        IOobject
        (
            "confiningPressure." + alpha.group(),
            U.time().timeName(),
            U.db(),
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        max(p, dimensionedScalar(p.dimensions(), Zero))
    ),
    bulk_(U.mesh().nCells(), Zero)
{
    using namespace granularEntryChecks;

    checkKeywords
    (
        dict,
        {"type", "phiMax", "phiMin", "phiG", "relaxation", "divergenceSign"}
    );
    phiMax_ = readScalar(dict, "phiMax", range::leftOpen(0, 1));
    phiMin_ = readScalar(dict, "phiMin", range::open(0, phiMax_));
    phiG_ = readScalar(dict, "phiG", range::ge(0));
    relaxation_ = readScalar(dict, "relaxation", range::gt(0));
    sign_ =
        readOptionalWord
        (
            dict, "divergenceSign", {"massConserving", "paper"},
            "massConserving"
        ) == "paper"
      ? -1 : 1;

    Info<< "    linear dilatancy: phiMax = " << phiMax_ << ", phiMin = "
        << phiMin_ << ", phiG = " << phiG_ << ", relaxation = "
        << relaxation_ << " (loop gain phiG/(relaxation phiMin) = "
        << phiG_/(relaxation_*phiMin_) << ')'
        << (active() ? "" : "; phiG = 0: incompressible, no term added")
        << nl;
    if (sign_ < 0)
    {
        Info<< "    divergenceSign paper: div(U) = +(1/phi) Dphi/Dt, the"
            << " paper's sign: NOT mass-conserving (the phi(I) law's grain"
            << " mass changes at 2 rho sum(phi S V) per unit time, logged"
            << " each step)" << nl;
    }

    // The law from the start (or restart) state, without a relaxation
    // step, so that a restart repeats the uninterrupted run
    if (active())
    {
        update(false);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::dilatancyModels::linearDilatancy::correct()
{
    update(true);

    if (sign_ < 0)
    {
        // The continuity residual of the law's density rho phi/phiMax
        // under the paper's sign: d(rho phi)/dt + div(rho phi U) =
        // 2 rho phi S, once per correct()
        const tmp<volScalarField::Internal> tS(divU());
        const scalar created =
            2*rheology_.rho()
           *gSum(phiEq_.primitiveField()*tS().field()*U_.mesh().V().field())
           /phiMax_;
        Info<< "linearDilatancy: divergenceSign paper: grain mass created "
            << created << " per unit time (as volume at phiMax: "
            << created/rheology_.rho() << ")" << endl;
    }
}


void Foam::dilatancyModels::linearDilatancy::update(const bool relax)
{
    // The law sees the pressure relaxed over tau: p_conf += dt/(tau + dt)
    // (p+ - p_conf).  With p itself the volume source, which sets p, fed
    // back on itself within a step and the pressure oscillated by +-100 %
    // (measured on the chute); relaxed, the loop is slow and stable and the
    // steady state is unchanged.
    const scalar rho = rheology_.rho();
    const scalar tauLength = relaxation_*rheology_.d();
    const dimensionedScalar pZero(p_.dimensions(), Zero);
    if (relax)
    {
        const volScalarField pPlus(max(p_, pZero));
        const volScalarField rate
        (
            sqrt(pPlus/dimensionedScalar("rho", dimDensity, rho))
           /dimensionedScalar("tauL", dimLength, tauLength)
        );
        const volScalarField w(rate*U_.time().deltaT());
        pConf_ = (pConf_ + w*pPlus)/(1 + w);
    }

    const volScalarField I
    (
        rheology_.I(muIRheology::deviatoricShearRate(U_), pConf_)
    );
    phiEq_ = max
    (
        dimensionedScalar("phiMax", dimless, phiMax_) - phiG_*I,
        dimensionedScalar("phiMin", dimless, phiMin_)
    );

    // 1/tau = sqrt(p_conf/rho)/(relaxation d): no relaxation where p = 0
    const scalarField& pc = pConf_.primitiveField();
    forAll(rTau_, celli)
    {
        rTau_[celli] = ::sqrt(pc[celli]/rho)/tauLength;
    }

    markBulk();
}


Foam::tmp<Foam::volScalarField::Internal>
Foam::dilatancyModels::linearDilatancy::divU() const
{
    // -(1/phi) Dphi/Dt with Dphi/Dt = (phi_eq - phi)/tau and phi = alpha
    // phiMax in a filled cell (paper "source term", with the sign of mass
    // conservation; sign_ = -1: the paper's)
    tmp<volScalarField::Internal> tS
    (
        new volScalarField::Internal
        (
            IOobject("dilatancySource", U_.time().timeName(), U_.mesh()),
            U_.mesh(),
            dimensionedScalar(dimless/dimTime, Zero)
        )
    );
    scalarField& S = tS.ref().field();
    const scalarField& alpha = alpha_.primitiveField();
    const scalarField& phiEq = phiEq_.primitiveField();
    const scalar deltaT = U_.time().deltaTValue();
    forAll(S, celli)
    {
        if (bulk_[celli] > 0)
        {
            // Relaxation rate taken implicitly, 1/(tau + dt): one step
            // never moves phi past phi_eq, whatever dt
            const scalar phi = alpha[celli]*phiMax_;
            const scalar rate = rTau_[celli]/(1 + rTau_[celli]*deltaT);
            S[celli] = sign_*rate*(phi - phiEq[celli])/phi;
        }
    }

    return tS;
}


Foam::tmp<Foam::volScalarField>
Foam::dilatancyModels::linearDilatancy::mediumFraction() const
{
    tmp<volScalarField> tm
    (
        volScalarField::New
        (
            "mediumFraction",
            min
            (
                max(alpha_, dimensionedScalar(dimless, Zero))*phiMax_/phiEq_,
                dimensionedScalar("one", dimless, 1)
            )
        )
    );
    scalarField& m = tm.ref().primitiveFieldRef();
    forAll(m, celli)
    {
        if (bulk_[celli] > 0)
        {
            m[celli] = 1;
        }
    }
    return tm;
}


// ************************************************************************* //
