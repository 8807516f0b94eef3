/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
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
    "faceViscosity",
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
    faceViscosity_(faceInterpolation::linear),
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

    if (found("viscousTranspose"))
    {
        const word form(get<word>("viscousTranspose"));
        if (!transposeFormNames.found(form))
        {
            FatalIOErrorInFunction(*this)
                << "Entry 'viscousTranspose' in dictionary " << name()
                << " = " << form << " is not valid." << nl
                << "    allowed: " << transposeFormNames << nl
                << exit(FatalIOError);
        }
        viscousTranspose_ = transposeFormNames[form];
    }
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

    if (found("faceViscosity"))
    {
        const word interp(get<word>("faceViscosity"));
        if (!faceInterpolationNames.found(interp))
        {
            FatalIOErrorInFunction(*this)
                << "Entry 'faceViscosity' in dictionary " << name()
                << " = " << interp << " is not valid." << nl
                << "    allowed: " << faceInterpolationNames << nl
                << exit(FatalIOError);
        }
        faceViscosity_ = faceInterpolationNames[interp];
    }

    Info<< "    viscousTranspose "
        << transposeFormNames[viscousTranspose_] << nl
        << "    transposeStabilisation " << transposeStabilisation_ << nl
        << "    faceViscosity "
        << faceInterpolationNames[faceViscosity_] << nl;
}


// ************************************************************************* //
