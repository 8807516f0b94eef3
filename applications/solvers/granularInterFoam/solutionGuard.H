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
Class
    Foam::solutionGuard

Description
    Stops granularInterFoam at the first sign of numerical trouble, with a
    diagnostic that names the field, the cell, its location and the time,
    and a non-zero exit.  Checked after every time step:

    - a non-finite value (NaN, Inf) in U, p_rgh or the phase fraction
    - the phase fraction outside [-alphaTol, 1 + alphaTol], alphaTol = 0.01
    - |U| above 10 free-fall speeds sqrt(2 |g| L), L = the mesh's bounding
      box diagonal: no gravity-driven flow in the domain can get there
    - a Courant number above 10 max(maxCo, 1)

    The limits follow from the case (g, mesh, maxCo): there is no setting
    to mistype.  Cost: one pass over three fields per time step.

SourceFiles
    solutionGuard.C

\*---------------------------------------------------------------------------*/

#ifndef solutionGuard_H
#define solutionGuard_H

#include "volFields.H"
#include "surfaceFields.H"
#include "uniformDimensionedFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class solutionGuard Declaration
\*---------------------------------------------------------------------------*/

class solutionGuard
{
    // Private Data

        const fvMesh& mesh_;

        //- Largest admissible |U|
        scalar maxU_;

        //- Largest admissible Courant number
        scalar maxCourant_;


    // Private Member Functions

        //- FatalError naming the field, cell and time
        void fail
        (
            const word& fieldName,
            const label celli,
            const string& what
        ) const;


public:

    //- Admissible over/undershoot of the phase fraction
    static constexpr scalar alphaTol_ = 0.01;


    // Constructors

        solutionGuard
        (
            const fvMesh& mesh,
            const uniformDimensionedVectorField& g,
            const scalar maxCo
        );


    // Member Functions

        //- Largest admissible |U|
        scalar maxU() const { return maxU_; }

        //- Check the solution; FatalError on trouble
        void check
        (
            const volVectorField& U,
            const surfaceScalarField& phi,
            const volScalarField& p_rgh,
            const volScalarField& alpha
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
