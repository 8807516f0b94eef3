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
    Foam::granularProperties

Description
    The solver-level switches of granularInterFoam, read from
    constant/granularProperties.  Every keyword is checked: an unknown or
    misspelled entry is an error.

Usage
    constant/granularProperties:
    \verbatim
        // Optional: apply the component of g along this direction as an
        // explicit body force (periodic chute flows); see ghSplit.H
        bodyForceDirection (1 0 0);

        // Optional: form of div(eta (grad U)^T): etaDifference (default),
        // interFoam or none; see viscousTransposeTerm.H
        viscousTranspose   etaDifference;

        // Optional, for converged steps (PIMPLE nOuterCorrectors > 1):
        // both-sides diffusion of the explicit transpose term with the
        // coefficient c |eta_N - eta_P| per face; 0 (default) is off.
        // See viscousTransposeTerm.H
        transposeStabilisation 1;
        // Optional: the faces of that diffusion: all (default) or bulk
        // (only between grain-bulk cells, where the transpose term acts;
        // not at the free surface); see viscousTransposeTerm.H
        transposeStabilisationFaces all;
        // Optional: interpolation of eta to the faces for div(eta grad U)
        // and the transpose term: linear (default) or harmonic; see
        // faceViscosity.H
        faceViscosity      linear;
        // Optional: the transpose traction on walls with one velocity
        // (noSlip): cellGradient (default; the cell gradient extrapolated
        // to the wall) or zero (its exact value); see viscousTransposeTerm.H
        transposeAtWalls   cellGradient;
        // Optional: the time-derivative correction of the face flux in
        // pEqn.H: standard (default; OpenFOAM's fvc::ddtCorr, its limited
        // coefficient makes the steady state depend on deltaT), full (the
        // coefficient 1: the steady face flux's pressure smoothing free of
        // deltaT; Euler only) or
        // none (the face flux from HbyA alone, whose pressure smoothing
        // scales with deltaT); see ddtFluxCorrection.H
        ddtFluxCorrection  standard;

        // Optional: front/back wall friction (wallFrictionModel.H); none
        // if absent
        wallFriction
        {
            type    HeleShaw;
            F       0.5;
        }

        // Optional: dilatancy phi(I) and its volume source
        // (dilatancyModel.H); none if absent
        dilatancy
        {
            type    linear;
            phiMax  0.6;
            phiMin  0.2;
            phiG    0.2;
        }
    \endverbatim

SourceFiles
    granularProperties.C

\*---------------------------------------------------------------------------*/

#ifndef granularProperties_H
#define granularProperties_H

#include "IOdictionary.H"
#include "vector.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class granularProperties Declaration
\*---------------------------------------------------------------------------*/

class granularProperties
:
    public IOdictionary
{
public:

    //- Forms of the explicit viscous transpose term
    enum class transposeForm { etaDifference, interFoam, none };

    //- Names of the forms
    static const Enum<transposeForm> transposeFormNames;

    //- Interpolations of the viscosity to the faces
    enum class faceInterpolation { linear, harmonic };

    //- Names of the interpolations
    static const Enum<faceInterpolation> faceInterpolationNames;

    //- Transpose traction on walls with one velocity
    enum class wallTraction { cellGradient, zero };

    //- Names of the wall tractions
    static const Enum<wallTraction> wallTractionNames;

    //- Faces of the both-sides diffusion of the transpose term
    enum class stabilisationFaces { all, bulk };

    //- Names of the face sets
    static const Enum<stabilisationFaces> stabilisationFacesNames;

    //- Time-derivative corrections of the face flux
    enum class fluxCorrection { standard, full, none };

    //- Names of the flux corrections
    static const Enum<fluxCorrection> fluxCorrectionNames;

private:

    // Private Data

        //- Form of div(eta (grad U)^T)
        transposeForm viscousTranspose_;

        //- Both-sides diffusion coefficient c of the transpose term
        scalar transposeStabilisation_;

        //- Faces of the both-sides diffusion
        stabilisationFaces transposeStabilisationFaces_;

        //- Interpolation of eta to the faces
        faceInterpolation faceViscosity_;

        //- Transpose traction on walls with one velocity
        wallTraction transposeAtWalls_;

        //- Time-derivative correction of the face flux
        fluxCorrection ddtFluxCorrection_;

        //- Body-force direction given
        bool bodyForce_;

        //- Unit vector of the body-force direction
        vector bodyForceDirection_;


public:

    //- Keywords allowed in constant/granularProperties
    static const wordList keywords;


    // Constructors

        //- Read constant/granularProperties of the mesh's time
        explicit granularProperties(const objectRegistry& obr);


    // Member Functions

        //- True if part of g is applied as an explicit body force
        bool bodyForce() const { return bodyForce_; }

        //- Unit vector along which g is applied as a body force
        const vector& bodyForceDirection() const
        {
            return bodyForceDirection_;
        }

        //- Form of the explicit viscous transpose term
        transposeForm viscousTranspose() const { return viscousTranspose_; }

        //- Interpolation of eta to the faces
        faceInterpolation faceViscosity() const { return faceViscosity_; }

        //- Transpose traction on walls with one velocity
        wallTraction transposeAtWalls() const { return transposeAtWalls_; }

        //- Time-derivative correction of the face flux
        fluxCorrection ddtFluxCorrection() const
        {
            return ddtFluxCorrection_;
        }

        //- Both-sides diffusion coefficient c (0: off)
        scalar transposeStabilisation() const
        {
            return transposeStabilisation_;
        }

        //- Faces of the both-sides diffusion
        stabilisationFaces transposeStabilisationFaces() const
        {
            return transposeStabilisationFaces_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
