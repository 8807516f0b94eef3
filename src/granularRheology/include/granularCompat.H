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
    The one place where siloFoam branches on the OpenFOAM (openfoam.com)
    version.  Other files include this header instead of testing OPENFOAM.

    Supported: v1912 (Debian bookworm: built, every test) and the ESI
    releases v2306, v2312, v2412 and v2506 (every source file compiled,
    syntax only, by etc/checkPortability).

    Interfaces siloFoam relies on, and their status:
    - viscosityModel (incompressible) run-time table: unchanged since v1912
    - objectRegistry::findObject, dictionary::findEntry: since v1812
    - fvMatrix::A(), H(), constrainHbyA, constrainPressure: unchanged
    - the mesh's "finalIteration" flag, set by pimpleControl on a step's
      last outer iteration, and the solver performance dictionary: up to
      v2306 in the mesh's data dictionary (class data, a base of
      polyMesh); from v2312 in class meshState, reached through
      mesh.data(), the flag in its "controls" sub-dictionary.  Careful:
      mesh.data().lookupOrDefault("finalIteration", false) compiles on
      v2312+ and is always false there; isFinalIteration() is the
      accessor.  finalIteration(), solverPerformanceDict() and
      setSolverPerformance() below.
    - interFoam's VoF/createAlphaFluxes.H declares alphaPhiUn from v2112
      on: the solver ships its own copy in that layout (no branch)
    Add a branch here, and only here, when a release changes one of them.

\*---------------------------------------------------------------------------*/

#ifndef granularCompat_H
#define granularCompat_H

#ifndef OPENFOAM
    #error "siloFoam needs OpenFOAM from openfoam.com (OPENFOAM macro unset)"
#endif

#if OPENFOAM < 1912
    #error "siloFoam needs OpenFOAM v1912 or newer (openfoam.com)"
#endif

#include "fvMesh.H"
#include "SolverPerformance.H"

namespace Foam
{
namespace granularCompat
{

//- Whether the current outer iteration is the time step's last
inline bool finalIteration(const fvMesh& mesh)
{
#if OPENFOAM >= 2312
    return mesh.data().isFinalIteration();
#else
    return mesh.data::template lookupOrDefault<bool>("finalIteration", false);
#endif
}

//- The solver performance of this time step's solutions, by field name
inline const dictionary& solverPerformanceDict(const fvMesh& mesh)
{
#if OPENFOAM >= 2312
    return mesh.data().solverPerformanceDict();
#else
    return mesh.solverPerformanceDict();
#endif
}

//- Add a solver performance entry for the named field
template<class Type>
inline void setSolverPerformance
(
    const fvMesh& mesh,
    const word& name,
    const SolverPerformance<Type>& sp
)
{
#if OPENFOAM >= 2312
    mesh.data().setSolverPerformance(name, sp);
#else
    mesh.setSolverPerformance(name, sp);
#endif
}

} // End namespace granularCompat
} // End namespace Foam

#endif

// ************************************************************************* //
