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
// granularInterFoam: a misspelled time-step control in controlDict is an
// error, not a silently applied default.  OpenFOAM reads these entries
// with defaults, so a typo (maxViscosNo, maxco, ...) would otherwise pass
// unnoticed.  Any keyword within two edits of one of them, but not equal
// to it, stops the run before anything is written.
{
    const wordList controls
    ({
        "adjustTimeStep", "maxCo", "maxAlphaCo", "maxDeltaT", "maxViscousNo"
    });

    // Edit (Levenshtein) distance of two short words
    const auto distance = [](const std::string& a, const std::string& b)
    {
        std::vector<std::size_t> row(b.size() + 1);
        for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
        for (std::size_t i = 1; i <= a.size(); ++i)
        {
            std::size_t diag = row[0];
            row[0] = i;
            for (std::size_t j = 1; j <= b.size(); ++j)
            {
                const std::size_t up = row[j];
                row[j] = std::min
                (
                    {row[j] + 1, row[j - 1] + 1,
                     diag + (a[i - 1] == b[j - 1] ? 0 : 1)}
                );
                diag = up;
            }
        }
        return row[b.size()];
    };

    for (const word& key : runTime.controlDict().toc())
    {
        for (const word& control : controls)
        {
            if (key != control && distance(key, control) <= 2)
            {
                FatalIOErrorInFunction(runTime.controlDict())
                    << "Entry '" << key << "' in dictionary "
                    << runTime.controlDict().name()
                    << " looks like a misspelled '" << control << "'." << nl
                    << "    time-step controls: " << controls << nl
                    << exit(FatalIOError);
            }
        }
    }
}
