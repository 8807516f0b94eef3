/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
-------------------------------------------------------------------------------
Description
    The mu(I) rheology behind a grain viscosity model: muI and
    nonlocalFluidity have one (I, d, rho, mu(I)); any other
    viscosityModel (e.g. Newtonian air) has none.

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

//- The mu(I) rheology of a muI or nonlocalFluidity model; nullptr otherwise
const muIRheology* grainRheology(const viscosityModel& model);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
