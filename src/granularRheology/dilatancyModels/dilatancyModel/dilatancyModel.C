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

#include "dilatancyModel.H"
#include "granularEntryChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(dilatancyModel, 0);
    defineRunTimeSelectionTable(dilatancyModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dilatancyModel::dilatancyModel
(
    const dictionary& dict,
    const viscosityModel& grainViscosity,
    const volScalarField& alpha,
    const volVectorField& U,
    const volScalarField& p
)
:
    dict_(dict),
    grainViscosity_(grainViscosity),
    alpha_(alpha),
    U_(U),
    p_(p)
{}


// * * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::dilatancyModel> Foam::dilatancyModel::New
(
    const dictionary& granularDict,
    const viscosityModel& grainViscosity,
    const volScalarField& alpha,
    const volVectorField& U,
    const volScalarField& p
)
{
    const dictionary dict
    (
        granularEntryChecks::modelDict(granularDict, "dilatancy")
    );

    const word modelType(dict.get<word>("type"));

    Info<< "    dilatancy " << modelType << nl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'type' in dictionary " << dict.name() << " = "
            << modelType << " is not a dilatancy model." << nl
            << "    allowed: " << dictionaryConstructorTablePtr_->sortedToc()
            << nl << exit(FatalIOError);
    }

    return autoPtr<dilatancyModel>
    (
        cstrIter()(dict, grainViscosity, alpha, U, p)
    );
}


// ************************************************************************* //
