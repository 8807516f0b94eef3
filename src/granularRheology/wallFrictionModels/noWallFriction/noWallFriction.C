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
