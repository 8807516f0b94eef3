/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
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
