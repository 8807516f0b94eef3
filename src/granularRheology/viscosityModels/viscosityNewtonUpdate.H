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
    How a grain viscosity is updated between outer iterations: system/
    fvSolution PIMPLE 'viscosityUpdate'.

    - picard (default): nu <- nu(U, p), the lagged viscosity of the
      velocity just solved (with viscosityRelaxation.H's factor).
    - newton: the Picard update extrapolated per cell in log space by the
      inverse of the local stress exponent n = d ln tau/d ln gammaDot
      (at fixed p):

          ln nu <- ln nu_prev + w (ln nu(U, p) - ln nu_prev),
          w = min(1/n, viscosityNewtonMaxFactor)

      Where the stress is set by equilibrium (gravity and the walls), the
      lagged viscosity's iteration multiplies the error of ln nu by
      1 - n per iteration (n = I mu'(I)/mu(I) is small near the yield
      stress: the loop stalls); w = 1/n is Newton's step along the strain
      rate.  At the cap (n = 1), at rest or where p <= 0 it is the Picard
      update.  The last outer iteration of a step is always Picard (the
      step ends with the viscosity of its own velocity and pressure).

    \verbatim
        PIMPLE
        {
            viscosityUpdate            newton;   // picard | newton
            viscosityNewtonMaxFactor   10;       // [1, 1000]
        }
    \endverbatim

SourceFiles
    viscosityNewtonUpdate.H (inline)

\*---------------------------------------------------------------------------*/

#ifndef viscosityNewtonUpdate_H
#define viscosityNewtonUpdate_H

#include "volFields.H"
#include "granularCompat.H"
#include "granularEntryChecks.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The extrapolation factor's cap of fvSolution PIMPLE viscosityUpdate
//  newton at this outer iteration; 0 for picard or on a step's last
//  iteration
inline scalar viscosityNewtonMaxFactor(const fvMesh& mesh)
{
    const dictionary& pimple = mesh.solutionDict().subOrEmptyDict("PIMPLE");
    const word update
    (
        granularEntryChecks::readOptionalWord
        (
            pimple, "viscosityUpdate", {"picard", "newton"}, "picard"
        )
    );
    if (update == "picard" || granularCompat::finalIteration(mesh))
    {
        return 0;
    }
    if (!pimple.found("viscosityNewtonMaxFactor"))
    {
        return 10;
    }
    return granularEntryChecks::readScalar
    (
        pimple,
        "viscosityNewtonMaxFactor",
        granularEntryChecks::range::closed(1, 1000)
    );
}


//- nu <- exp(ln nuPrev + w (ln nu - ln nuPrev)), w = min(1/n, maxFactor),
//  per cell where nuPrev and nu are positive and n < 1, kept within
//  [1e-12 nuMax, nuMax]
inline void viscosityNewtonExtrapolate
(
    volScalarField& nu,
    const volScalarField& nuPrev,
    const scalarField& n,
    const scalar maxFactor,
    const scalar nuMax
)
{
    scalarField& nuc = nu.primitiveFieldRef();
    const scalarField& prev = nuPrev.primitiveField();
    const scalar logNuMax = ::log(nuMax), logNuMin = logNuMax - 12*::log(10.0);
    forAll(nuc, celli)
    {
        if (nuc[celli] > 0 && prev[celli] > 0 && n[celli] < 1)
        {
            const scalar w = min(1/max(n[celli], 1/maxFactor), maxFactor);
            // in log space, within [1e-12 nuMax, nuMax]: no overflow
            const scalar y = min
            (
                max
                (
                    ::log(prev[celli]) + w*::log(nuc[celli]/prev[celli]),
                    logNuMin
                ),
                logNuMax
            );
            nuc[celli] = ::exp(y);
        }
    }
    nu.correctBoundaryConditions();
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
