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
    Foam::grainHarmonic

Description
    The harmonic mean of a viscosity between grain cells, the linear mean
    elsewhere: the face viscosity of granularInterFoam's div(eta grad U)
    and transpose term.

    On a face whose linear alpha is at least alphaBulk,
        1/eta_f = w/eta_P + (1 - w)/eta_N,
    the viscosity of two layers in series, so that the shear stress is
    continuous across the face.  Where eta jumps from etaMax in a dead zone
    to the flowing value (the orifice lips, the dead-zone boundary) the
    linear mean is about etaMax/2 and drags the flowing cell; the harmonic
    one is about twice the flowing value.  Across the grain-air interface
    (face alpha below alphaBulk) the linear mean is kept: harmonic there let
    the top grain layer of the Bagnold chute decouple through the air
    (docs/numerics.md "The harmonic face viscosity").  Zero viscosities
    (grains at p <= 0) are floored at 1e-15 of the largest, so that a face
    next to one gets about zero.

    For the mixture viscosity muEff of granularInterFoam's UEqn.H only: a
    scalar scheme, with the linear weights w of the mesh.

Usage
    system/fvSchemes:
    \verbatim
        interpolationSchemes
        {
            default             linear;
            // the grain phase's alpha and the face alpha from which a face
            // is a grain face, in (0, 1]
            interpolate(muEff)  grainHarmonic alpha.grains 0.99;
        }
    \endverbatim

SourceFiles
    grainHarmonic.C

\*---------------------------------------------------------------------------*/

#ifndef grainHarmonic_H
#define grainHarmonic_H

#include "surfaceInterpolationScheme.H"
#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class grainHarmonic Declaration
\*---------------------------------------------------------------------------*/

class grainHarmonic
:
    public surfaceInterpolationScheme<scalar>
{
    // Private Data

        //- Name of the grain phase fraction
        const word alphaName_;

        //- Face alpha from which the harmonic mean is taken
        const scalar alphaBulk_;


    // Private Member Functions

        //- Read and check alphaBulk from the scheme's stream
        static scalar readAlphaBulk(Istream& is);

        //- No copy assignment
        void operator=(const grainHarmonic&) = delete;


public:

    //- Runtime type information
    TypeName("grainHarmonic");


    // Constructors

        //- Construct from mesh and Istream: alpha's name, then alphaBulk
        grainHarmonic(const fvMesh& mesh, Istream& is);

        //- Construct from mesh, face flux (unused) and Istream
        grainHarmonic
        (
            const fvMesh& mesh,
            const surfaceScalarField& faceFlux,
            Istream& is
        );


    // Member Functions

        //- Name of the grain phase fraction
        const word& alphaName() const { return alphaName_; }

        //- Face alpha from which the harmonic mean is taken
        scalar alphaBulk() const { return alphaBulk_; }

        //- Not defined: the mean depends on the field
        virtual tmp<surfaceScalarField> weights(const volScalarField&) const;

        //- The face viscosity: harmonic between grain cells, else linear
        virtual tmp<surfaceScalarField> interpolate
        (
            const volScalarField& vf
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
