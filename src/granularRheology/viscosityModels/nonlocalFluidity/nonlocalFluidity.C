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

#include "nonlocalFluidity.H"
#include "fieldChecks.H"
#include "fvm.H"
#include "wallFvPatch.H"
#include "zeroGradientFvPatchFields.H"
#include "fixedValueFvPatchFields.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(nonlocalFluidity, 0);
    addToRunTimeSelectionTable(viscosityModel, nonlocalFluidity, dictionary);
}
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::viscosityModels::nonlocalFluidity::readNonlocal
(
    const dictionary& dict
)
{
    using namespace granularEntryChecks;

    A_ = readScalar(dict, "A", range::ge(0));
    xiMax_ = readScalar(dict, "xiMax", range::gt(0));

    if (A_ > 0 && !(rheology_.dMu() > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'dmu' in dictionary " << dict.name() << " = "
            << rheology_.dMu() << ": the cooperativity length xi divides by"
            << " dmu, so A > 0 needs dmu > 0." << nl
            << "    allowed range: (0, 1e+15] when A > 0" << nl
            << exit(FatalIOError);
    }

    const IOobject::writeOption w =
        writeFields_ ? IOobject::AUTO_WRITE : IOobject::NO_WRITE;
    gLoc_.writeOpt() = w;
    xi_.writeOpt() = w;

    Info<< typeName << '(' << viscosityProperties_.dictName() << "): A = "
        << A_ << ", xiMax = " << xiMax_ << ", wallFluidity " << wallFluidity_
        << (A_ > 0 ? "" : " (A = 0: local mu(I), no fluidity solve)") << nl;
}


Foam::word Foam::viscosityModels::nonlocalFluidity::readWallFluidity
(
    const dictionary& coeffs
)
{
    return granularEntryChecks::readOptionalWord
    (
        coeffs, "wallFluidity", {"zero", "zeroGradient", "local"}, "zero"
    );
}


Foam::wordList Foam::viscosityModels::nonlocalFluidity::fluidityPatchTypes
(
    const fvMesh& mesh,
    const word& wallFluidity
)
{
    wordList types(mesh.boundary().size());
    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& patch = mesh.boundary()[patchi];
        if (isA<wallFvPatch>(patch))
        {
            types[patchi] =
                wallFluidity == "zeroGradient"
              ? zeroGradientFvPatchScalarField::typeName
              : fixedValueFvPatchScalarField::typeName;
        }
        else if (polyPatch::constraintType(patch.type()))
        {
            types[patchi] = patch.type();
        }
        else
        {
            types[patchi] = zeroGradientFvPatchScalarField::typeName;
        }
    }
    return types;
}


void Foam::viscosityModels::nonlocalFluidity::checkWallTypes
(
    const dictionary& coeffs
) const
{
    const bool fixed = (wallFluidity_ != "zeroGradient");
    forAll(g_.boundaryField(), patchi)
    {
        const fvPatchScalarField& gp = g_.boundaryField()[patchi];
        if
        (
            isA<wallFvPatch>(gp.patch())
         && (
                fixed
              ? !isA<fixedValueFvPatchScalarField>(gp)
              : !isA<zeroGradientFvPatchScalarField>(gp)
            )
        )
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry 'wallFluidity' in dictionary " << coeffs.name()
                << " = " << wallFluidity_ << " needs type "
                << (fixed ? "fixedValue" : "zeroGradient")
                << " on wall patch " << gp.patch().name() << ", but "
                << g_.objectPath() << " has type " << gp.type() << '.' << nl
                << "    Remove the field file (it is written by the solver)"
                << " or make the two agree." << nl
                << exit(FatalIOError);
        }
    }
}


void Foam::viscosityModels::nonlocalFluidity::setLocalWallFluidity()
{
    forAll(g_.boundaryField(), patchi)
    {
        fvPatchScalarField& gp = g_.boundaryFieldRef()[patchi];
        if (isA<wallFvPatch>(gp.patch()))
        {
            gp == gLoc_.boundaryField()[patchi].patchInternalField();
        }
    }
}


void Foam::viscosityModels::nonlocalFluidity::calcNu()
{
    const volScalarField& p = pressure();
    const volScalarField gammaDot(muIRheology::shearRate(U_));
    const dimensionedScalar rho("rho", dimDensity, rheology_.rho());

    if (writeFields_ && U_.time().writeTime())
    {
        rheology_.I(gammaDot, p)().write();
    }

    if (A_ == 0)
    {
        // Local limit: the muI viscosity itself, and g = g_loc
        nu_ = rheology_.eta(gammaDot, p)/rho;
        nu_.correctBoundaryConditions();
        if (writeFields_ && U_.time().writeTime())
        {
            const volScalarField mu(rheology_.mu(gammaDot, p));
            gLoc_ = gammaDot/max(mu, dimensionedScalar("small", dimless, SMALL));
            g_ = gLoc_;
            xi_ = dimensionedScalar(dimLength, Zero);
        }
        return;
    }

    const volScalarField mu(rheology_.mu(gammaDot, p));

    // Local fluidity |gammaDot|/mu(I), paper: |gammaDot| = mu g
    gLoc_ = gammaDot/max(mu, dimensionedScalar("small", dimless, SMALL));

    // Cooperativity length, paper Eq. (non_local) times d, capped at xiMax
    const scalar muS = rheology_.muS();
    const scalar dMu = rheology_.dMu();
    const scalar Ad = A_*rheology_.d();
    const scalar xiMaxSqr = sqr(xiMax_);
    const auto xiSqrOf = [=](scalar m)
    {
        const scalar excess = m - muS;
        const scalar num = sqr(Ad)*max(muS + dMu - m, scalar(0));
        // xi^2 = num/(dmu excess) <= xiMax^2, written without dividing by 0
        return (num >= xiMaxSqr*dMu*excess) ? xiMaxSqr : num/(dMu*excess);
    };

    volScalarField xiSqr
    (
        IOobject("xiSqr", U_.time().timeName(), U_.mesh()),
        U_.mesh(),
        dimensionedScalar(sqr(dimLength), Zero)
    );
    forAll(xiSqr, celli)
    {
        xiSqr[celli] = xiSqrOf(mu[celli]);
    }
    forAll(xiSqr.boundaryField(), patchi)
    {
        scalarField& xb = xiSqr.boundaryFieldRef()[patchi];
        const scalarField& mb = mu.boundaryField()[patchi];
        forAll(xb, facei)
        {
            xb[facei] = xiSqrOf(mb[facei]);
        }
    }
    xi_ = sqrt(xiSqr);

    if (wallFluidity_ == "local")
    {
        setLocalWallFluidity();
    }

    // g - xi^2 laplacian(g) = g_loc (paper: g = g_loc + xi^2 laplacian(g))
    fvScalarMatrix gEqn
    (
        fvm::Sp(dimensionedScalar("one", dimless, 1), g_)
      - xiSqr.internalField()*fvm::laplacian(g_)
     ==
        gLoc_
    );
    gEqn.solve();

    // Guard g >= 0 (the exact solution is; a slightly negative value is
    // round-off of the solve): clip and report how many cells
    label nClipped = 0;
    forAll(g_, celli)
    {
        if (g_[celli] < 0)
        {
            g_[celli] = 0;
            ++nClipped;
        }
    }
    reduce(nClipped, sumOp<label>());
    g_.correctBoundaryConditions();
    if (nClipped)
    {
        Info<< typeName << '(' << viscosityProperties_.dictName()
            << "): clipped g < 0 in " << nClipped << " cells" << endl;
    }

    nuFromFluidity(p);

    if (writeFields_ && U_.time().writeTime())
    {
        volScalarField ratio
        (
            IOobject
            (
                "fluidityRatio." + viscosityProperties_.dictName(),
                U_.time().timeName(),
                U_.mesh()
            ),
            g_/max(gLoc_, dimensionedScalar("gSmall", g_.dimensions(), VSMALL))
        );
        ratio.write();
    }
}


void Foam::viscosityModels::nonlocalFluidity::nuFromFluidity
(
    const volScalarField& p
)
{
    // eta* = p+/g, capped at etaMax as in mu(I) (etaMaxCap min, harmonic
    // or smooth)
    const dimensionedScalar rho("rho", dimDensity, rheology_.rho());
    const dimensionedScalar pZero(p.dimensions(), Zero);
    const dimensionedScalar etaMax
    (
        "etaMax", dimDynamicViscosity, rheology_.etaMax()
    );
    const dimensionedScalar gSmall("gSmall", g_.dimensions(), VSMALL);
    const volScalarField pPlus(max(p, pZero));

    switch (rheology_.cap())
    {
        case muIRheology::capForm::harmonic:
            nu_ = pPlus/(g_ + pPlus/etaMax + gSmall)/rho;
            break;
        case muIRheology::capForm::smooth:
            nu_ = pPlus/(sqrt(sqr(g_) + sqr(pPlus/etaMax)) + gSmall)/rho;
            break;
        default:
            nu_ = pPlus/max(g_, pPlus/etaMax + gSmall)/rho;
    }
    nu_.correctBoundaryConditions();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::nonlocalFluidity::nonlocalFluidity
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    grainViscosityModel
    (
        typeName,
        wordList({"A", "xiMax", "wallFluidity"}),
        name,
        viscosityProperties,
        U,
        phi
    ),
    A_(0),
    xiMax_(1),
    wallFluidity_(readWallFluidity(coeffs(viscosityProperties))),
    g_
    (
        IOobject
        (
            "fluidity." + viscosityProperties.dictName(),
            U_.time().timeName(),
            U_.db(),
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        U_.mesh(),
        dimensionedScalar(dimless/dimTime, Zero),
        fluidityPatchTypes(U_.mesh(), wallFluidity_)
    ),
    gLoc_
    (
        IOobject
        (
            "fluidityLocal." + viscosityProperties.dictName(),
            U_.time().timeName(),
            U_.db(),
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        U_.mesh(),
        dimensionedScalar(dimless/dimTime, Zero)
    ),
    xi_
    (
        IOobject
        (
            "xi." + viscosityProperties.dictName(),
            U_.time().timeName(),
            U_.db(),
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        U_.mesh(),
        dimensionedScalar(dimLength, Zero)
    )
{
    if (g_.headerOk())
    {
        fieldChecks::checkFinite(g_);
        Info<< typeName << ": boundary conditions of " << g_.name()
            << " from its field file" << nl;
        checkWallTypes(coeffs(viscosityProperties));
    }
    readNonlocal(coeffs(viscosityProperties));

    // A restart takes the written g as it is (no solve), so that its first
    // step starts the g solve from the same state as the uninterrupted run
    if (A_ > 0 && g_.headerOk())
    {
        nuFromFluidity(pressure());
    }
    else
    {
        calcNu();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::viscosityModels::nonlocalFluidity::read
(
    const dictionary& viscosityProperties
)
{
    grainViscosityModel::read(viscosityProperties);

    const dictionary& dict = coeffs(viscosityProperties);
    readNonlocal(dict);
    if (readWallFluidity(dict) != wallFluidity_)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'wallFluidity' in dictionary " << dict.name()
            << " = " << readWallFluidity(dict) << ": it sets the boundary"
            << " types of " << g_.name() << " and cannot change during a"
            << " run (it was " << wallFluidity_ << ")." << nl
            << exit(FatalIOError);
    }

    return true;
}


// ************************************************************************* //
