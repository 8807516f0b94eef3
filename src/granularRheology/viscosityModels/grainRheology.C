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

#include "grainRheology.H"
#include "grainViscosityModel.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

const Foam::muIRheology* Foam::grainRheology(const viscosityModel& model)
{
    const auto* grain =
        dynamic_cast<const viscosityModels::grainViscosityModel*>(&model);
    return grain ? &grain->rheology() : nullptr;
}


// ************************************************************************* //
