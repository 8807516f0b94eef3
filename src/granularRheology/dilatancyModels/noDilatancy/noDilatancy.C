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
