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

#include "fieldChecks.H"
#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

bool isFinite(const scalar s) { return std::isfinite(s); }

bool isFinite(const vector& v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

//- FatalIOError naming the non-finite values of a vol field
template<class Type>
void checkFiniteField(const GeometricField<Type, fvPatchField, volMesh>& fld)
{
    const fileName file(fld.time().timeName()/fld.name());
    label nBad = 0, first = -1;
    forAll(fld.primitiveField(), celli)
    {
        if (!isFinite(fld.primitiveField()[celli]))
        {
            if (first < 0) first = celli;
            ++nBad;
        }
    }
    label nBadFaces = 0;
    word firstPatch;
    forAll(fld.boundaryField(), patchi)
    {
        for (const Type& val : fld.boundaryField()[patchi])
        {
            if (!isFinite(val))
            {
                if (firstPatch.empty())
                {
                    firstPatch = fld.mesh().boundary()[patchi].name();
                }
                ++nBadFaces;
            }
        }
    }
    reduce(nBad, sumOp<label>());
    reduce(nBadFaces, sumOp<label>());
    if (nBad || nBadFaces)
    {
        OStringStream where;
        if (first >= 0)
        {
            where << "; the first is cell " << first << " at "
                << fld.mesh().C()[first];
        }
        if (!firstPatch.empty())
        {
            where << "; on patch " << firstPatch;
        }
        FatalIOErrorInFunction(fld.objectPath())
            << "Initial field " << file << ": " << nBad << " of "
            << returnReduce(fld.size(), sumOp<label>())
            << " cells and " << nBadFaces << " boundary faces are not finite"
            << " (NaN or Inf)" << where.str().c_str() << nl
            << "    allowed: finite values everywhere" << nl
            << exit(FatalIOError);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fieldChecks::checkFinite(const volScalarField& fld)
{
    checkFiniteField(fld);
}


void Foam::fieldChecks::checkFinite(const volVectorField& fld)
{
    checkFiniteField(fld);
}


// ************************************************************************* //
