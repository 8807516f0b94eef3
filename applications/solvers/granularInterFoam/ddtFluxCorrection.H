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
    The time-derivative correction of the face flux (pEqn.H), as
    system/fvSolution PIMPLE 'ddtFluxCorrection' says:

    standard
        OpenFOAM's fvc::ddtCorr(U, phi): c (phi_old - flux(U_old))/dt with
        the coupling coefficient c = 1 - min(|phi_old - flux(U_old)|/|phi_old|, 1)
        of v1712 and earlier (v1912 cannot set it).

    full
        x_f (phi_old - flux(U_old)) with x = rho_old rAU/dt (the Euler
        diagonal's share of the momentum diagonal A) interpolated to the
        faces, on every face but those of fixed-value velocity patches:
        the coefficient 1 of Choi (1999).  In a steady state phi = phi_old,
        and 1 - x = a rAU (a: the diagonal without rho/dt), so the face
        flux departs from the interpolated velocity by the pressure
        smoothing of 1/a instead of 1/A ~ dt/rho.  Euler only.
        (Replacing flux(x U_old) inside flux(HbyA) by x_f phi_old instead,
        the weight inside the flux, made the hopper follow the step again:
        docs/numerics.md "2026-12-20".)

    none (default: the courant scheme's)
        No correction: the face flux from HbyA.  Its pressure smoothing is
        rAtU ~ dt/rho wherever inertia dominates the diagonal, so the
        steady state depends on dt (docs/numerics.md "2026-12-20").

Usage
    system/fvSolution:
    \verbatim
        PIMPLE
        {
            ddtFluxCorrection   full;   // standard | full | none
        }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef ddtFluxCorrection_H
#define ddtFluxCorrection_H

#include "fvcDdt.H"
#include "fvcFlux.H"
#include "Enum.H"
#include "granularEntryChecks.H"

namespace Foam
{

//- Time-derivative corrections of the face flux
enum class ddtFluxCorrectionType { standard, full, none };

//- Names of the corrections
static const Enum<ddtFluxCorrectionType> ddtFluxCorrectionNames
({
    { ddtFluxCorrectionType::standard, "standard" },
    { ddtFluxCorrectionType::full, "full" },
    { ddtFluxCorrectionType::none, "none" },
});

//- The correction of fvSolution PIMPLE (absent: none); full is refused
//  with a ddt scheme other than Euler for ddtName
inline ddtFluxCorrectionType readDdtFluxCorrection
(
    const dictionary& pimpleDict,
    const fvMesh& mesh,
    const word& ddtName
)
{
    const ddtFluxCorrectionType type
    (
        ddtFluxCorrectionNames[granularEntryChecks::readOptionalWord
        (
            pimpleDict,
            "ddtFluxCorrection",
            ddtFluxCorrectionNames.names(),
            "none"
        )]
    );
    Info<< "    ddtFluxCorrection " << ddtFluxCorrectionNames[type] << nl;

    if (type != ddtFluxCorrectionType::full)
    {
        return type;
    }
    const word scheme(mesh.ddtScheme(ddtName)[0].wordToken());
    if (scheme != "Euler")
    {
        FatalIOErrorInFunction(pimpleDict)
            << "Entry 'ddtFluxCorrection' in dictionary " << pimpleDict.name()
            << " = full needs the Euler scheme for " << ddtName
            << " in system/fvSchemes ddtSchemes, not " << scheme << "."
            << nl << "    allowed with " << scheme << ": standard, none"
            << nl << exit(FatalIOError);
    }
    return type;
}


//- The full correction (ddtFluxCorrection full):
//      x_f (phi_old - flux(U_old)),  x = rho_old rAU/dt,
//  zero on fixed-value velocity patches
inline tmp<surfaceScalarField> fullDdtFluxCorrection
(
    const volScalarField& rho,
    const volScalarField& rAU,
    const volVectorField& U,
    const surfaceScalarField& phi,
    const autoPtr<surfaceVectorField>& Uf
)
{
    const fvMesh& mesh = U.mesh();
    if (Uf.valid())
    {
        FatalErrorInFunction
            << "Entry 'ddtFluxCorrection' in dictionary "
            << mesh.solutionDict().name() << "/PIMPLE"
            << " = full is for static meshes; this mesh moves." << nl
            << "    allowed on a moving mesh: standard, none" << nl
            << exit(FatalError);
    }
    tmp<surfaceScalarField> tcorr
    (
        new surfaceScalarField
        (
            "ddtCorr(" + U.name() + ',' + phi.name() + ')',
            fvc::interpolate(rho.oldTime()*rAU/mesh.time().deltaT())
           *(phi.oldTime() - fvc::flux(U.oldTime()))
        )
    );
    surfaceScalarField::Boundary& corrBf = tcorr.ref().boundaryFieldRef();
    forAll(U.boundaryField(), patchi)
    {
        if (U.boundaryField()[patchi].fixesValue())
        {
            corrBf[patchi] = Zero;
        }
    }
    return tcorr;
}

} // End namespace Foam

#endif

// ************************************************************************* //
