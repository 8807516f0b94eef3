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
    Foam::fieldChecks

Description
    Checks of fields as they are read from a time directory.  A non-finite
    value (NaN, Inf: ascii files cannot hold one, a binary file written by
    a broken pre-processor can) stops the run with a FatalIOError that
    names the file, the number of bad cells and boundary faces, and the
    first bad cell and patch.  Call it before the field enters arithmetic:
    with FOAM_SIGFPE, inf - inf traps before any check could run.

Usage
    \verbatim
        volVectorField U(IOobject("U", ..., IOobject::MUST_READ), mesh);
        fieldChecks::checkFinite(U);
    \endverbatim

SourceFiles
    fieldChecks.C

\*---------------------------------------------------------------------------*/

#ifndef fieldChecks_H
#define fieldChecks_H

#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fieldChecks
{

//- FatalIOError unless every cell and boundary value of fld is finite
void checkFinite(const volScalarField& fld);

//- FatalIOError unless every cell and boundary value of fld is finite
void checkFinite(const volVectorField& fld);

} // End namespace fieldChecks
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
