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

#include "granularProperties.H"
#include "granularEntryChecks.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::wordList Foam::granularProperties::keywords
({
    "bodyForceDirection",
    "viscousTranspose",
    "transposeStabilisation",
    "transposeStabilisationFaces",
    "faceViscosity",
    "transposeAtWalls",
    "ddtFluxCorrection",
    "wallFriction",
    "dilatancy"
});

const Foam::Enum<Foam::granularProperties::transposeForm>
Foam::granularProperties::transposeFormNames
({
    { transposeForm::etaDifference, "etaDifference" },
    { transposeForm::none, "none" },
    { transposeForm::interFoam, "interFoam" },
});

const Foam::Enum<Foam::granularProperties::faceInterpolation>
Foam::granularProperties::faceInterpolationNames
({
    { faceInterpolation::linear, "linear" },
    { faceInterpolation::harmonic, "harmonic" },
});

const Foam::Enum<Foam::granularProperties::wallTraction>
Foam::granularProperties::wallTractionNames
({
    { wallTraction::cellGradient, "cellGradient" },
    { wallTraction::zero, "zero" },
});

const Foam::Enum<Foam::granularProperties::stabilisationFaces>
Foam::granularProperties::stabilisationFacesNames
({
    { stabilisationFaces::all, "all" },
    { stabilisationFaces::bulk, "bulk" },
});

const Foam::Enum<Foam::granularProperties::fluxCorrection>
Foam::granularProperties::fluxCorrectionNames
({
    { fluxCorrection::standard, "standard" },
    { fluxCorrection::full, "full" },
    { fluxCorrection::none, "none" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

//- An optional word entry of dict that must be one of names; value is kept
//  when the entry is absent
template<class EnumType>
void readOptionalEnum
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::Enum<EnumType>& names,
    EnumType& value
)
{
    value = names[Foam::granularEntryChecks::readOptionalWord
    (
        dict, key, names.names(), names[value]
    )];
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularProperties::granularProperties(const objectRegistry& obr)
:
    IOdictionary
    (
        IOobject
        (
            "granularProperties",
            obr.time().constant(),
            obr,
            IOobject::MUST_READ_IF_MODIFIED,
            IOobject::NO_WRITE
        )
    ),
    viscousTranspose_(transposeForm::etaDifference),
    transposeStabilisation_(0),
    transposeStabilisationFaces_(stabilisationFaces::all),
    faceViscosity_(faceInterpolation::linear),
    transposeAtWalls_(wallTraction::cellGradient),
    ddtFluxCorrection_(fluxCorrection::standard),
    bodyForce_(false),
    bodyForceDirection_(Zero)
{
    granularEntryChecks::checkKeywords(*this, keywords);

    if (found("bodyForceDirection"))
    {
        const vector dir(get<vector>("bodyForceDirection"));
        if (mag(dir) < SMALL)
        {
            FatalIOErrorInFunction(*this)
                << "Entry 'bodyForceDirection' in dictionary " << name()
                << " = " << dir << " has zero length." << nl
                << "    allowed: any non-zero vector" << nl
                << exit(FatalIOError);
        }
        bodyForce_ = true;
        bodyForceDirection_ = dir/mag(dir);
    }

    readOptionalEnum(*this, "viscousTranspose", transposeFormNames,
                     viscousTranspose_);
    readOptionalEnum(*this, "faceViscosity", faceInterpolationNames,
                     faceViscosity_);
    readOptionalEnum(*this, "transposeAtWalls", wallTractionNames,
                     transposeAtWalls_);
    readOptionalEnum(*this, "ddtFluxCorrection", fluxCorrectionNames,
                     ddtFluxCorrection_);
    readOptionalEnum(*this, "transposeStabilisationFaces",
                     stabilisationFacesNames, transposeStabilisationFaces_);
    if (found("transposeStabilisation"))
    {
        transposeStabilisation_ = granularEntryChecks::readScalar
        (
            *this,
            "transposeStabilisation",
            granularEntryChecks::range::closed(0, 10)
        );
        if
        (
            transposeStabilisation_ > 0
         && viscousTranspose_ != transposeForm::etaDifference
        )
        {
            FatalIOErrorInFunction(*this)
                << "Entry 'transposeStabilisation' in dictionary " << name()
                << " = " << transposeStabilisation_ << " needs "
                << "viscousTranspose etaDifference, not "
                << transposeFormNames[viscousTranspose_] << "." << nl
                << "    allowed with "
                << transposeFormNames[viscousTranspose_] << ": 0" << nl
                << exit(FatalIOError);
        }
    }

    Info<< "    viscousTranspose "
        << transposeFormNames[viscousTranspose_] << nl
        << "    transposeStabilisation " << transposeStabilisation_ << nl
        << "    transposeStabilisationFaces "
        << stabilisationFacesNames[transposeStabilisationFaces_] << nl
        << "    faceViscosity "
        << faceInterpolationNames[faceViscosity_] << nl
        << "    transposeAtWalls "
        << wallTractionNames[transposeAtWalls_] << nl
        << "    ddtFluxCorrection "
        << fluxCorrectionNames[ddtFluxCorrection_] << nl;
}


// ************************************************************************* //
