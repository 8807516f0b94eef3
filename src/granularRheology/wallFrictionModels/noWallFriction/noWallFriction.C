/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
\*---------------------------------------------------------------------------*/

#include "noWallFriction.H"
#include "granularEntryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace wallFrictionModels
{
    defineTypeNameAndDebug(noWallFriction, 0);
    addToRunTimeSelectionTable(wallFrictionModel, noWallFriction, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallFrictionModels::noWallFriction::noWallFriction
(
    const dictionary& dict,
    const volScalarField& alpha,
    const volScalarField& p
)
:
    wallFrictionModel(dict, alpha, p)
{
    granularEntryChecks::checkKeywords(dict, {"type"});
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::wallFrictionModels::noWallFriction::Sp(const volVectorField&) const
{
    NotImplemented;
    return nullptr;
}


// ************************************************************************* //
