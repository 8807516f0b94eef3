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

#include "interFoamTranspose.H"
#include "granularEntryChecks.H"
#include "fvcDiv.H"
#include "fvcGrad.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscousTransposeModels
{
    defineTypeNameAndDebug(interFoamTranspose, 0);
    addToRunTimeSelectionTable
    (
        viscousTransposeModel,
        interFoamTranspose,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscousTransposeModels::interFoamTranspose::interFoamTranspose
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
Foam::viscousTransposeModels::interFoamTranspose::divEtaGradUT
(
    const volScalarField& muEff,
    const surfaceScalarField&
) const
{
    return fvc::div
    (
        volTensorField("etaGradUT", muEff*dev2(T(fvc::grad(U_))))
    );
}


// ************************************************************************* //
