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

#include "solutionGuard.H"
#include "fvMesh.H"
#include "Time.H"
#include "fvcSurfaceIntegrate.H"
#include <cmath>

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::solutionGuard::fail
(
    const word& fieldName,
    const label celli,
    const string& what
) const
{
    const point pt =
        (celli >= 0 && celli < mesh_.nCells()) ? mesh_.C()[celli] : point::max;

    FatalErrorInFunction
        << "Numerical trouble at time " << mesh_.time().timeName()
        << " (time index " << mesh_.time().timeIndex() << "):" << nl
        << "    field " << fieldName << ": " << what.c_str() << nl
        << "    cell " << celli << " at " << pt
        << " (processor " << Pstream::myProcNo() << ")" << nl
        << "    The run is stopped; the last written time is intact."
        << " Reduce deltaT/maxCo or check the case." << nl
        << exit(FatalError);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solutionGuard::solutionGuard
(
    const fvMesh& mesh,
    const uniformDimensionedVectorField& g,
    const scalar maxCo
)
:
    mesh_(mesh),
    maxU_(GREAT),
    maxCourant_(10*max(maxCo, scalar(1)))
{
    const scalar L = mag(mesh.bounds().span());
    const scalar magG = mag(g.value());
    if (magG > SMALL)
    {
        maxU_ = 10*::sqrt(2*magG*L);
    }

    Info<< "solutionGuard: stop if |U| > " << maxU_
        << ", Co > " << maxCourant_ << ", alpha outside ["
        << -alphaTol_ << ", " << 1 + alphaTol_ << "] or non-finite values"
        << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::solutionGuard::check
(
    const volVectorField& U,
    const surfaceScalarField& phi,
    const volScalarField& p_rgh,
    const volScalarField& alpha
) const
{
    // Local checks first; the reduction makes every rank stop together
    label badCell = -1;
    word badField;
    string what;

    const vectorField& Ui = U.primitiveField();
    const scalarField& pi = p_rgh.primitiveField();
    const scalarField& ai = alpha.primitiveField();

    forAll(Ui, celli)
    {
        const scalar magU = mag(Ui[celli]);
        if (!std::isfinite(magU) || magU > maxU_)
        {
            badCell = celli; badField = U.name();
            OStringStream os;
            os << "|U| = " << magU << " (limit " << maxU_ << ")";
            what = os.str();
            break;
        }
        if (!std::isfinite(pi[celli]))
        {
            badCell = celli; badField = p_rgh.name();
            OStringStream os;
            os << "value " << pi[celli];
            what = os.str();
            break;
        }
        if
        (
            !std::isfinite(ai[celli])
         || ai[celli] < -alphaTol_ || ai[celli] > 1 + alphaTol_
        )
        {
            badCell = celli; badField = alpha.name();
            OStringStream os;
            os << "value " << ai[celli] << " outside ["
               << -alphaTol_ << ", " << 1 + alphaTol_ << "]";
            what = os.str();
            break;
        }
    }

    const bool localBad = (badCell >= 0);
    const bool anyBad = returnReduce(localBad, orOp<bool>());

    if (anyBad)
    {
        if (localBad)
        {
            fail(badField, badCell, what);
        }
        else
        {
            // Wait for the failing rank's message, then stop
            FatalErrorInFunction
                << "Numerical trouble on another processor at time "
                << mesh_.time().timeName() << exit(FatalError);
        }
    }

    // Courant number of the step just taken, cell by cell, so that the
    // message can name the cell; a non-finite value counts as the largest
    label coCell = -1;
    scalar localCo = 0;
    scalar coValue = 0;
    if (mesh_.nInternalFaces())
    {
        const scalarField cellCo
        (
            0.5*mesh_.time().deltaTValue()
           *fvc::surfaceSum(mag(phi))().primitiveField()/mesh_.V().field()
        );
        forAll(cellCo, celli)
        {
            const scalar co =
                std::isfinite(cellCo[celli]) ? cellCo[celli] : VGREAT;
            if (co > localCo)
            {
                localCo = co;
                coCell = celli;
                coValue = cellCo[celli];
            }
        }
    }

    const scalar CoNum = returnReduce(localCo, maxOp<scalar>());

    if (CoNum > maxCourant_)
    {
        if (coCell >= 0 && localCo == CoNum)
        {
            OStringStream os;
            os << "Courant number " << coValue << " > " << maxCourant_;
            fail(phi.name(), coCell, os.str());
        }
        else
        {
            FatalErrorInFunction
                << "Numerical trouble on another processor at time "
                << mesh_.time().timeName() << exit(FatalError);
        }
    }
}


// ************************************************************************* //
