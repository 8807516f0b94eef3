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
    Under-relaxation of a grain viscosity between outer iterations:

        nu <- w nu(U, p) + (1 - w) nu_prev

    with nu_prev the viscosity before the update, on every outer iteration
    but a time step's last, where fvSolution's relaxationFactors/fields
    names the viscosity field (the first phase's is nu1).  As OpenFOAM's
    field relaxation does, the last iteration takes only the entry of
    name + "Final" (without one it is not relaxed: the step ends with the
    viscosity of its own velocity and pressure):

    \verbatim
        relaxationFactors
        {
            fields
            {
                nu1         0.3;
            }
            equations
            {
                ".*"        1;
            }
        }
    \endverbatim

    Without the entry nothing is copied or relaxed; a factor outside
    [0, 1] stops the run naming the entry.  Where the lagged
    viscosity's fixed-point iteration circles instead of converging (the
    conical hopper, docs/numerics.md "2026-12-21") it damps the cycle.

SourceFiles
    viscosityRelaxation.H (inline)

\*---------------------------------------------------------------------------*/

#ifndef viscosityRelaxation_H
#define viscosityRelaxation_H

#include "volFields.H"
#include "granularCompat.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The relaxation factor of nu at this outer iteration (1: none); a
//  factor outside [0, 1] is a FatalIOError naming the entry
inline scalar viscosityRelaxationFactor(const volScalarField& nu)
{
    const fvMesh& mesh = nu.mesh();
    const word name
    (
        granularCompat::finalIteration(mesh)
      ? word(nu.name() + "Final")
      : nu.name()
    );
    if (!mesh.relaxField(name))
    {
        return 1;
    }

    const scalar w = mesh.fieldRelaxationFactor(name);
    if (w < 0 || w > 1)
    {
        FatalIOErrorInFunction(mesh.solutionDict())
            << "relaxationFactors/fields entry " << name << " = " << w
            << ": the viscosity's relaxation factor must lie in [0, 1]"
            << " (1: not relaxed)" << nl
            << exit(FatalIOError);
    }
    return w;
}


//- Update nu by update() and relax it towards its value before the update
//  by viscosityRelaxationFactor(nu) where that is below 1
template<class Update>
void relaxedViscosityUpdate(volScalarField& nu, const Update& update)
{
    const scalar w = viscosityRelaxationFactor(nu);
    if (w >= 1)
    {
        update();
        return;
    }

    const volScalarField nuPrev(nu.name() + "Prev", nu);
    update();
    nu == nuPrev + w*(nu - nuPrev);
    nu.correctBoundaryConditions();
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
