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

#include "coulombWallFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "granularEntryChecks.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::coulombWallFvPatchVectorField::coulombWallFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(p, iF),
    muW_(0),
    relaxation_(1)
{}


Foam::coulombWallFvPatchVectorField::coulombWallFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    partialSlipFvPatchVectorField(p, iF),
    muW_(0),
    relaxation_(1)
{
    using namespace granularEntryChecks;

    checkKeywords
    (
        dict,
        {"type", "mu_w", "relaxation", "value", "valueFraction",
         "refValue", "patchType"}
    );
    muW_ = readScalar(dict, "mu_w", range::gt(0));
    if (dict.found("relaxation"))
    {
        relaxation_ = readScalar(dict, "relaxation", range::leftOpen(0, 1));
    }
    patchType() = dict.getOrDefault<word>("patchType", word::null);

    // The wall does not move (partialSlip writes its refValue: a restart
    // reads it back, zero); a restart keeps the fraction it wrote, a
    // fresh start sticks
    refValue() = Zero;
    if (dict.found("refValue"))
    {
        const vectorField ref("refValue", dict, p.size());
        if (max(mag(ref)) > 0)
        {
            FatalIOErrorInFunction(dict)
                << "Dictionary " << dict.name() << ": entry 'refValue' is"
                << " not zero (max |refValue| " << max(mag(ref)) << "):"
                << " a coulombWall does not move" << nl
                << "    allowed: uniform (0 0 0), or leave it out" << nl
                << exit(FatalIOError);
        }
    }
    valueFraction() =
        dict.found("valueFraction")
      ? scalarField("valueFraction", dict, p.size())
      : scalarField(p.size(), 1.0);
    if (min(valueFraction()) < 0 || max(valueFraction()) > 1)
    {
        FatalIOErrorInFunction(dict)
            << "Dictionary " << dict.name() << ": entry 'valueFraction'"
            << " has values outside [0, 1] (min " << min(valueFraction())
            << ", max " << max(valueFraction()) << ")" << nl
            << "    allowed: [0, 1]" << nl << exit(FatalIOError);
    }
    evaluate();
}


Foam::coulombWallFvPatchVectorField::coulombWallFvPatchVectorField
(
    const coulombWallFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    partialSlipFvPatchVectorField(ptf, p, iF, mapper),
    muW_(ptf.muW_),
    relaxation_(ptf.relaxation_)
{}


Foam::coulombWallFvPatchVectorField::coulombWallFvPatchVectorField
(
    const coulombWallFvPatchVectorField& ptf
)
:
    partialSlipFvPatchVectorField(ptf),
    muW_(ptf.muW_),
    relaxation_(ptf.relaxation_)
{}


Foam::coulombWallFvPatchVectorField::coulombWallFvPatchVectorField
(
    const coulombWallFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(ptf, iF),
    muW_(ptf.muW_),
    relaxation_(ptf.relaxation_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::coulombWallFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const objectRegistry& db = this->db();
    if
    (
        !db.foundObject<volScalarField>("muEff")
     || !db.foundObject<volScalarField>("p")
    )
    {
        // Outside the momentum equation (utilities, the first
        // evaluation): the fraction stays as it is
        partialSlipFvPatchVectorField::updateCoeffs();
        return;
    }

    const label patchi = patch().index();
    const scalarField& etaW =
        db.lookupObject<volScalarField>("muEff").boundaryField()[patchi];
    const scalarField pPlus
    (
        max
        (
            static_cast<const scalarField&>
            (
                db.lookupObject<volScalarField>("p").boundaryField()[patchi]
            ),
            scalar(0)
        )
    );

    const vectorField n(patch().nf());
    const vectorField UP(patchInternalField());
    const scalarField magUt(mag(UP - n*(n & UP)));

    // The stress the wall would carry without slip, and its bound
    const scalarField tauNoSlip(etaW*magUt*patch().deltaCoeffs());
    const scalarField tauMax(muW_*pPlus);

    scalarField& f = valueFraction();
    forAll(f, facei)
    {
        const scalar target =
            tauNoSlip[facei] > tauMax[facei]
          ? tauMax[facei]/tauNoSlip[facei]
          : scalar(1);
        f[facei] += relaxation_*(target - f[facei]);
    }

    partialSlipFvPatchVectorField::updateCoeffs();
}


void Foam::coulombWallFvPatchVectorField::write(Ostream& os) const
{
    os.writeEntry("mu_w", muW_);
    os.writeEntry("relaxation", relaxation_);
    partialSlipFvPatchVectorField::write(os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        coulombWallFvPatchVectorField
    );
}

// ************************************************************************* //
