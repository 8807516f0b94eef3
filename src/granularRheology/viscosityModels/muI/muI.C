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

#include "muI.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(muI, 0);
    addToRunTimeSelectionTable(viscosityModel, muI, dictionary);
}
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::viscosityModels::muI::calcNu()
{
    const volScalarField& p = pressure();

    const volScalarField gammaDot(muIRheology::shearRate(U_));

    nu_ = rheology_.eta(gammaDot, p)
        /dimensionedScalar("rho", dimDensity, rheology_.rho());
    nu_.correctBoundaryConditions();

    // Capped fraction over grain cells
    const word alphaName("alpha." + viscosityProperties_.dictName());
    const volScalarField* alphaPtr =
        U_.db().findObject<volScalarField>(alphaName);

    if (alphaPtr)
    {
        const scalarField& alpha = alphaPtr->primitiveField();
        const scalarField& g = gammaDot.primitiveField();
        const scalarField& pc = p.primitiveField();
        scalar nGrain = 0, nCapped = 0;
        forAll(alpha, celli)
        {
            if (alpha[celli] > 0.5)
            {
                nGrain += 1;
                if (rheology_.capped(g[celli], pc[celli])) nCapped += 1;
            }
        }
        reduce(nGrain, sumOp<scalar>());
        reduce(nCapped, sumOp<scalar>());
        cappedFraction_ = nCapped/max(nGrain, scalar(1));

        Info<< typeName << '(' << viscosityProperties_.dictName()
            << "): cells at etaMax: " << 100*cappedFraction_
            << "% of grain cells" << endl;
    }

    if (writeFields_ && U_.time().writeTime())
    {
        writeDiagnostics(gammaDot, p);
    }
}


void Foam::viscosityModels::muI::writeDiagnostics
(
    const volScalarField& gammaDot,
    const volScalarField& p
) const
{
    tmp<volScalarField> tI(rheology_.I(gammaDot, p));
    tmp<volScalarField> tMu(rheology_.mu(gammaDot, p));
    tmp<volScalarField> tCap(rheology_.cappedIndicator(gammaDot, p));

    for (const tmp<volScalarField>* f : {&tI, &tMu, &tCap})
    {
        (*f)().write();
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::muI::muI
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    grainViscosityModel
    (
        typeName, wordList(), name, viscosityProperties, U, phi
    ),
    cappedFraction_(0)
{
    calcNu();
}


// ************************************************************************* //
