/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
\*---------------------------------------------------------------------------*/

#include "grainRheology.H"
#include "muI.H"
#include "nonlocalFluidity.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

const Foam::muIRheology* Foam::grainRheology(const viscosityModel& model)
{
    if (isA<viscosityModels::muI>(model))
    {
        return &refCast<const viscosityModels::muI>(model).rheology();
    }
    if (isA<viscosityModels::nonlocalFluidity>(model))
    {
        return
            &refCast<const viscosityModels::nonlocalFluidity>(model)
            .rheology();
    }
    return nullptr;
}


// ************************************************************************* //
