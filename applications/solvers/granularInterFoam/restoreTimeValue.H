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
// A restart takes its time value from the name of the time directory,
// which is rounded to timePrecision digits (8 in the tutorials): after an
// interrupt at an arbitrary time the run would continue from a time that
// differs from the written state's by up to 1e-8 relative.  The exact value
// is in <time>/uniform/time; use it when it names the same directory.
{
    const fileName timeFile(runTime.timePath()/"uniform"/"time");

    if (isFile(timeFile))
    {
        IFstream is(timeFile);
        const dictionary timeDict(is);
        scalar value = 0;

        if
        (
            timeDict.readIfPresent("value", value)
         && runTime.timeName(value) == runTime.timeName()
         && value != runTime.value()
        )
        {
            runTime.setTime(value, runTime.timeIndex());
        }
    }
}
