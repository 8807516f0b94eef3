/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
\*---------------------------------------------------------------------------*/

#include "noDilatancy.H"
#include "granularEntryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dilatancyModels
{
    defineTypeNameAndDebug(noDilatancy, 0);
    addToRunTimeSelectionTable(dilatancyModel, noDilatancy, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dilatancyModels::noDilatancy::noDilatancy
(
    const dictionary& dict,
    const viscosityModel& grainViscosity,
    const volScalarField& alpha,
    const volVectorField& U,
    const volScalarField& p
)
:
    dilatancyModel(dict, grainViscosity, alpha, U, p)
{
    granularEntryChecks::checkKeywords(dict, {"type"});
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField::Internal>
Foam::dilatancyModels::noDilatancy::divU() const
{
    NotImplemented;
    return nullptr;
}


Foam::tmp<Foam::volScalarField>
Foam::dilatancyModels::noDilatancy::mediumFraction() const
{
    NotImplemented;
    return nullptr;
}


// ************************************************************************* //
