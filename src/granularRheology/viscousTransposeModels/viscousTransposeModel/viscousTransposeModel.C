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

#include "viscousTransposeModel.H"
#include "fvMesh.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(viscousTransposeModel, 0);
    defineRunTimeSelectionTable(viscousTransposeModel, dictionary);
}

const Foam::word Foam::viscousTransposeModel::dictName("viscousTranspose");


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscousTransposeModel::viscousTransposeModel
(
    const dictionary& dict,
    const volVectorField& U,
    const volScalarField& alpha
)
:
    dict_(dict),
    U_(U),
    alpha_(alpha)
{}


// * * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::viscousTransposeModel> Foam::viscousTransposeModel::New
(
    const volVectorField& U,
    const volScalarField& alpha
)
{
    const dictionary& schemes = U.mesh().schemesDict();
    dictionary dict(schemes.subOrEmptyDict(dictName));
    if (!schemes.found(dictName))
    {
        dict.add("type", word("etaDifference"));
    }
    dict.name() = schemes.name() + '/' + dictName;

    const word modelType(dict.get<word>("type"));

    Info<< "    viscousTranspose " << modelType << nl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'type' in dictionary " << dict.name() << " = "
            << modelType << " is not a form of the viscous transpose term."
            << nl << "    allowed: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << nl << exit(FatalIOError);
    }

    return autoPtr<viscousTransposeModel>(cstrIter()(dict, U, alpha));
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::tmp<Foam::volVectorField> Foam::viscousTransposeModel::zeroTerm
(
    const volScalarField& muEff
) const
{
    return tmp<volVectorField>::New
    (
        IOobject("etaGradUT", U_.time().timeName(), U_.mesh()),
        U_.mesh(),
        dimensionedVector(muEff.dimensions()*dimVelocity/dimArea, Zero)
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::fvVectorMatrix> Foam::viscousTransposeModel::stabilisation
(
    const volScalarField&
) const
{
    NotImplemented;
    return nullptr;
}


// ************************************************************************* //
