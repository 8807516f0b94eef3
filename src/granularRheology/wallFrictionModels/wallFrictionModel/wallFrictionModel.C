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

#include "wallFrictionModel.H"
#include "granularEntryChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(wallFrictionModel, 0);
    defineRunTimeSelectionTable(wallFrictionModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallFrictionModel::wallFrictionModel
(
    const dictionary& dict,
    const volScalarField& alpha,
    const volScalarField& p
)
:
    dict_(dict),
    alpha_(alpha),
    p_(p)
{}


// * * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::wallFrictionModel> Foam::wallFrictionModel::New
(
    const dictionary& granularDict,
    const volScalarField& alpha,
    const volScalarField& p
)
{
    const dictionary dict
    (
        granularEntryChecks::modelDict(granularDict, "wallFriction")
    );

    const word modelType(dict.get<word>("type"));

    Info<< "    wallFriction " << modelType << nl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'type' in dictionary " << dict.name() << " = "
            << modelType << " is not a wall-friction model." << nl
            << "    allowed: " << dictionaryConstructorTablePtr_->sortedToc()
            << nl << exit(FatalIOError);
    }

    return autoPtr<wallFrictionModel>(cstrIter()(dict, alpha, p));
}


// ************************************************************************* //
