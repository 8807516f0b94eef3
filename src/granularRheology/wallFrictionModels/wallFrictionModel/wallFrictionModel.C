/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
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
