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

#include "HeleShaw.H"
#include "granularEntryChecks.H"
#include "wedgePolyPatch.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace wallFrictionModels
{
    defineTypeNameAndDebug(HeleShaw, 0);
    addToRunTimeSelectionTable(wallFrictionModel, HeleShaw, dictionary);
}
}

const Foam::scalar Foam::wallFrictionModels::HeleShaw::UregDefault = 1e-4;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallFrictionModels::HeleShaw::HeleShaw
(
    const dictionary& dict,
    const volScalarField& alpha,
    const volScalarField& p
)
:
    wallFrictionModel(dict, alpha, p),
    F_("F", dimless/dimLength, Zero),
    Ureg_("Ureg", dimVelocity, UregDefault)
{
    using namespace granularEntryChecks;

    checkKeywords(dict, {"type", "F", "mu_w", "Wd", "Ureg"});

    // The sink models the front and back walls of a thin slab: an
    // axisymmetric (wedge) mesh has no such walls
    for (const polyPatch& pp : alpha.mesh().boundaryMesh())
    {
        if (isA<wedgePolyPatch>(pp))
        {
            FatalIOErrorInFunction(dict)
                << "Dictionary " << dict.name() << ": type HeleShaw is the"
                << " friction of the front and back walls of a planar slab;"
                << " the mesh is axisymmetric (wedge patch " << pp.name()
                << "), which has none." << nl
                << "    allowed here: type none" << nl
                << exit(FatalIOError);
        }
    }

    const bool hasF = dict.found("F");
    const bool hasMuW = dict.found("mu_w") || dict.found("Wd");
    if (hasF == hasMuW)
    {
        FatalIOErrorInFunction(dict)
            << "Dictionary " << dict.name() << ": give either 'F' or both "
            << "'mu_w' and 'Wd' (F = 2 mu_w/Wd)"
            << (hasF ? ", not both." : ".") << nl
            << "    allowed: F in [0, 1e+15], or mu_w in [0, 1e+15] and"
            << " Wd in (0, 1e+15]" << nl
            << exit(FatalIOError);
    }
    if (hasF)
    {
        F_.value() = readScalar(dict, "F", range::ge(0));
    }
    else
    {
        const scalar muW = readScalar(dict, "mu_w", range::ge(0));
        const scalar Wd = readScalar(dict, "Wd", range::gt(0));
        F_.value() = 2*muW/Wd;
    }
    if (dict.found("Ureg"))
    {
        Ureg_.value() = readScalar(dict, "Ureg", range::gt(0));
    }

    Info<< "    HeleShaw wall friction: F = " << F_.value()
        << ", Ureg = " << Ureg_.value() << nl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::wallFrictionModels::HeleShaw::Sp(const volVectorField& U) const
{
    const dimensionedScalar pZero(p_.dimensions(), Zero);

    return tmp<volScalarField>::New
    (
        "wallFrictionSp",
        alpha_*F_*max(p_, pZero)/max(mag(U), Ureg_)
    );
}


// ************************************************************************* //
