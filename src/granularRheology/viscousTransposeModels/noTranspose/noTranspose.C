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

#include "noTranspose.H"
#include "granularEntryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscousTransposeModels
{
    defineTypeNameAndDebug(noTranspose, 0);
    addToRunTimeSelectionTable
    (
        viscousTransposeModel,
        noTranspose,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscousTransposeModels::noTranspose::noTranspose
(
    const dictionary& dict,
    const volVectorField& U,
    const volScalarField& alpha
)
:
    viscousTransposeModel(dict, U, alpha)
{
    granularEntryChecks::checkKeywords(dict, {"type"});
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volVectorField>
Foam::viscousTransposeModels::noTranspose::divEtaGradUT
(
    const volScalarField& muEff,
    const surfaceScalarField&
) const
{
    return zeroTerm(muEff);
}


// ************************************************************************* //
