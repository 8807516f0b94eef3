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
    "wallFriction",
    "dilatancy"
});

const Foam::List<Foam::Pair<Foam::word>>
Foam::granularProperties::movedKeywords
({
    { "viscousTranspose", "system/fvSchemes viscousTranspose { type ...; }" },
    {
        "transposeStabilisation",
        "system/fvSchemes viscousTranspose { stabilisation ...; }"
    },
    {
        "transposeStabilisationFaces",
        "system/fvSchemes viscousTranspose { stabilisationFaces ...; }"
    },
    {
        "transposeAtWalls",
        "system/fvSchemes viscousTranspose { wallTraction ...; }"
    },
    {
        "faceViscosity",
        "system/fvSchemes interpolationSchemes { interpolate(muEff) ...; }"
    },
    {
        "ddtFluxCorrection",
        "system/fvSolution PIMPLE { ddtFluxCorrection ...; }"
    }
});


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
    bodyForce_(false),
    bodyForceDirection_(Zero)
{
    for (const Pair<word>& moved : movedKeywords)
    {
        if (found(moved.first()))
        {
            FatalIOErrorInFunction(*this)
                << "Entry '" << moved.first() << "' in dictionary " << name()
                << " is a numerical choice: it is read from "
                << moved.second() << nl
                << "    allowed keywords here: " << keywords << nl
                << exit(FatalIOError);
        }
    }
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
}


// ************************************************************************* //
