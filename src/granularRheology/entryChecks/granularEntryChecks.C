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

#include "granularEntryChecks.H"
#include "IOstreams.H"
#include "dimensionedScalar.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The single token of a mandatory entry, with a clear error otherwise
const Foam::token& singleToken
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const char* expected
)
{
    using namespace Foam;

    const entry* eptr = dict.findEntry(key, keyType::LITERAL);

    if (!eptr)
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry '" << key << "' in dictionary "
            << dict.name() << nl
            << "    expected: " << expected << nl
            << exit(FatalIOError);
    }
    if (eptr->isDict())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " is a sub-dictionary; expected: " << expected << nl
            << exit(FatalIOError);
    }

    const ITstream& is = eptr->stream();
    if (is.size() != 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " has " << is.size() << " tokens " << is
            << "; expected a single " << expected << nl
            << exit(FatalIOError);
    }
    return is[0];
}

// The value of an entry, if allowed contains it; a FatalIOError otherwise
Foam::scalar checkRange
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::scalar val,
    const Foam::granularEntryChecks::range& allowed
)
{
    using namespace Foam;

    if (!allowed.contains(val))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " = " << val << " is out of range." << nl
            << "    allowed range: " << allowed.str().c_str() << nl
            << exit(FatalIOError);
    }
    return val;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::granularEntryChecks::range::contains(scalar val) const
{
    if (!(val == val)) return false;   // NaN
    const bool lowOk = lowerClosed_ ? val >= lower_ : val > lower_;
    const bool highOk = upperClosed_ ? val <= upper_ : val < upper_;
    return lowOk && highOk;
}


Foam::string Foam::granularEntryChecks::range::str() const
{
    OStringStream os;
    os  << (lowerClosed_ ? "[" : "(") << lower_ << ", "
        << upper_ << (upperClosed_ ? "]" : ")");
    return os.str();
}


Foam::scalar Foam::granularEntryChecks::readScalar
(
    const dictionary& dict,
    const word& key,
    const range& allowed
)
{
    const token& tok = singleToken(dict, key, "number");

    if (!tok.isNumber())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " is '" << tok << "', not a number." << nl
            << "    allowed range: " << allowed.str().c_str() << nl
            << exit(FatalIOError);
    }

    return checkRange(dict, key, tok.number(), allowed);
}


Foam::scalar Foam::granularEntryChecks::readDimensionedScalar
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const range& allowed
)
{
    const entry* eptr = dict.findEntry(key, keyType::LITERAL);

    if (eptr && !eptr->isDict() && eptr->stream().size() > 1)
    {
        const dimensionedScalar value(key, dims, dict);
        return checkRange(dict, key, value.value(), allowed);
    }
    return readScalar(dict, key, allowed);
}


bool Foam::granularEntryChecks::readSwitch
(
    const dictionary& dict,
    const word& key
)
{
    const token& tok = singleToken(dict, key, "switch (true|false)");

    if (tok.isBool())
    {
        return tok.boolToken();
    }
    if (tok.isWord())
    {
        // The words the message names (Switch's parser is deprecated from
        // v2412 and its replacement is missing in v1912)
        const word& w = tok.wordToken();
        if (w == "true" || w == "on" || w == "yes") return true;
        if (w == "false" || w == "off" || w == "no") return false;
    }

    FatalIOErrorInFunction(dict)
        << "Entry '" << key << "' in dictionary " << dict.name()
        << " is '" << tok << "', not a switch." << nl
        << "    allowed: true|false|on|off|yes|no" << nl
        << exit(FatalIOError);

    return false;
}


Foam::word Foam::granularEntryChecks::readOptionalWord
(
    const dictionary& dict,
    const word& key,
    const wordList& allowed,
    const word& byDefault
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return byDefault;
    }

    const token& tok = singleToken(dict, key, "word");
    if (!tok.isWord() || !allowed.found(tok.wordToken()))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " = " << tok << " is not valid." << nl
            << "    allowed: " << allowed << " (default " << byDefault
            << ')' << nl
            << exit(FatalIOError);
    }
    return tok.wordToken();
}


void Foam::granularEntryChecks::checkKeywords
(
    const dictionary& dict,
    const wordList& allowed
)
{
    for (const entry& e : dict)
    {
        if (!allowed.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown entry '" << e.keyword() << "' in dictionary "
                << dict.name() << nl
                << "    allowed entries: " << allowed << nl
                << "    (a misspelled keyword is an error, not a default)"
                << nl << exit(FatalIOError);
        }
    }
}


Foam::dictionary Foam::granularEntryChecks::modelDict
(
    const dictionary& parent,
    const word& key
)
{
    dictionary dict(parent.subOrEmptyDict(key));
    if (!parent.found(key))
    {
        dict.add("type", word("none"));
    }
    dict.name() = parent.name() + '/' + key;
    return dict;
}


// ************************************************************************* //
