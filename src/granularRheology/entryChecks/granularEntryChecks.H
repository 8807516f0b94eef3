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
-------------------------------------------------------------------------------
Namespace
    Foam::granularEntryChecks

Description
    Strict reading of model coefficients.

    Every siloFoam coefficient is mandatory and range-checked.  A bad value
    stops the run with a FatalIOError that names the dictionary, the entry,
    the value found and the allowed range.  A coefficient dictionary may
    also be checked for unknown keywords, so that a misspelled optional
    entry is an error instead of a silently applied default.

Usage
    \verbatim
        const scalar muS = granularEntryChecks::readScalar
        (
            coeffs, "mu_s", granularEntryChecks::range::ge(0)
        );
        granularEntryChecks::checkKeywords(coeffs, {"mu_s", "dmu", "I0"});
    \endverbatim

SourceFiles
    granularEntryChecks.C

\*---------------------------------------------------------------------------*/

#ifndef granularEntryChecks_H
#define granularEntryChecks_H

#include "dictionary.H"
#include "wordList.H"
#include "dimensionSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularEntryChecks
{

/*---------------------------------------------------------------------------*\
                            Class range Declaration
\*---------------------------------------------------------------------------*/

//- An interval with open or closed ends, with a printable description
class range
{
    scalar lower_;
    scalar upper_;
    bool lowerClosed_;
    bool upperClosed_;

public:

    range(scalar lower, bool lowerClosed, scalar upper, bool upperClosed)
    :
        lower_(lower),
        upper_(upper),
        lowerClosed_(lowerClosed),
        upperClosed_(upperClosed)
    {}

    //- Upper end of the open-ended ranges: OpenFOAM's GREAT (1e15).  A
    //  value beyond it is refused, and the message says so: "(0, 1e+15]"
    static constexpr scalar largest = GREAT;

    //- [lo, largest]
    static range ge(scalar lo) { return range(lo, true, largest, true); }

    //- (lo, largest]
    static range gt(scalar lo) { return range(lo, false, largest, true); }

    //- [lo, hi]
    static range closed(scalar lo, scalar hi)
    {
        return range(lo, true, hi, true);
    }

    //- (lo, hi]
    static range leftOpen(scalar lo, scalar hi)
    {
        return range(lo, false, hi, true);
    }

    //- (lo, hi)
    static range open(scalar lo, scalar hi)
    {
        return range(lo, false, hi, false);
    }

    //- True if val lies in the interval (NaN never does)
    bool contains(scalar val) const;

    //- The interval as enforced, e.g. "(0, 1]" or "[0, 1e+15]"
    string str() const;
};


//- Read a mandatory scalar entry, checking its type and range
scalar readScalar
(
    const dictionary& dict,
    const word& key,
    const range& allowed
);

//- Read a mandatory scalar entry that OpenFOAM reads as a
//  dimensionedScalar: a plain number ("rho 1.7e-3;") is checked as by
//  readScalar; the dimensioned forms ("rho [1 -3 0 0 0 0 0] 1.7e-3;")
//  are read with their dimensions checked, then range-checked
scalar readDimensionedScalar
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const range& allowed
);

//- Read a mandatory switch (true/false/on/off/yes/no)
bool readSwitch(const dictionary& dict, const word& key);

//- An optional word entry that must be one of allowed; byDefault when
//  the entry is absent.  A bad value stops with the entry, the dictionary,
//  the value and the allowed words named
word readOptionalWord
(
    const dictionary& dict,
    const word& key,
    const wordList& allowed,
    const word& byDefault
);

//- FatalIOError if dict holds a keyword that is not in allowed
void checkKeywords(const dictionary& dict, const wordList& allowed);

//- The optional model sub-dictionary key of parent, named parent/key;
//  an absent one is { type none; }
dictionary modelDict(const dictionary& parent, const word& key);


} // End namespace granularEntryChecks
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
