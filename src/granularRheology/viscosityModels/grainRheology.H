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
Description
    The mu(I) rheology behind a grain viscosity model: every model
    derived from grainViscosityModel (muI, nonlocalFluidity) has one (I,
    d, rho, mu(I)); any other viscosityModel (e.g. Newtonian air) has
    none.

SourceFiles
    grainRheology.C

\*---------------------------------------------------------------------------*/

#ifndef grainRheology_H
#define grainRheology_H

#include "viscosityModel.H"
#include "muIRheology.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The mu(I) rheology of a grainViscosityModel; nullptr otherwise
const muIRheology* grainRheology(const viscosityModel& model);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
