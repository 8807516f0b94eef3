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
    Foam::viscousTransposeModels::etaDifference

Description
    The explicit transpose term in the form that vanishes where eta is
    uniform.  For div(U) = 0, div(eta (grad U)^T) = (grad U).grad(eta): only
    the variation of eta contributes.  It is evaluated in flux form as

        1/V sum_f (eta_f - eta_P) Sf . (grad U)^T_f

    i.e. interFoam's face sum minus eta_P times the same sum, so that it is
    exactly zero wherever eta is uniform.  interFoam's form keeps
    eta_P sum_f Sf.(grad U)^T_f ~ eta grad(div U), which multiplies the
    divergence error of the cell-centred U by eta ~ etaMax.  The term is
    switched off in the cells that touch the grain-air interface (a face
    value of alpha below 0.99), where eta jumps by ~1e7 in one cell; there
    the free surface keeps the implicit part only.

    wallTraction
        On a wall with one velocity (noSlip) the traction of the transpose
        stress, Sf.(grad U)^T = grad(U.Sf), is exactly zero: U has no
        tangential derivative there and dU_n/dn = 0 by continuity.  zero
        (default) drops it, on noSlip walls and on coulombWall walls (where
        it is zero while the wall sticks, and its normal part -div_t(U_t)
        small where it slides).  cellGradient evaluates it with the cell
        gradient extrapolated to the wall, which keeps the cell's
        tangential derivatives: on walls along the mesh lines they are
        small, on a wall oblique to them (the conical hopper) the term
        feeds back into U and the converged scheme diverges; without the
        exact traction the courant scheme is unstable above a viscous
        number of 50 (docs/numerics.md "2026-12-15").

    stabilisation c (default 1; 0 is off)
        For steps converged by outer iterations.  The explicit term, lagged
        by one outer iteration, is as large as the implicit div(eta grad U)
        where eta jumps from etaMax to the flowing value, and at viscous
        numbers nu dt/dx^2 >> 1 the lagged iteration diverges.  Both-sides
        diffusion adds the same Laplacian implicitly and explicitly,
            - laplacian(K, U) + laplacian(K, U^k),  K_f = c |eta_N - eta_P|,
        which damps the lag and cancels when the outer iterations have
        converged (U = U^k); docs/numerics.md "Converged steps".  With one
        outer iteration per step it does not cancel: use 0 there.

    stabilisationFaces
        bulk (default): K_f only on the faces of two cells where the
        transpose term acts (no interface cell).  all: on every face, the
        free surface included, where |eta_N - eta_P| is about etaMax
        although the transpose term is off there.  Measured at dt 0.025
        (docs/numerics.md "2026-12-18"): on the 128 x 128 silo, with all
        the lag of K at the free surface drives the air at up to
        4.3 sqrt(g d) and carries grains to the top; with bulk the air
        stays at 0.47.

Usage
    system/fvSchemes:
    \verbatim
        viscousTranspose
        {
            type                etaDifference;
            wallTraction        zero;           // or cellGradient
            stabilisation       1;              // [0, 10]
            stabilisationFaces  bulk;           // or all
        }
    \endverbatim

SourceFiles
    etaDifference.C

\*---------------------------------------------------------------------------*/

#ifndef etaDifference_H
#define etaDifference_H

#include "viscousTransposeModel.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscousTransposeModels
{

/*---------------------------------------------------------------------------*\
                        Class etaDifference Declaration
\*---------------------------------------------------------------------------*/

class etaDifference
:
    public viscousTransposeModel
{
public:

    //- Transpose traction on walls with one velocity
    enum class wallTractionType { cellGradient, zero };

    //- Names of the wall tractions
    static const Enum<wallTractionType> wallTractionNames;

    //- Faces of the both-sides diffusion
    enum class faceSet { all, bulk };

    //- Names of the face sets
    static const Enum<faceSet> faceSetNames;

    //- Face alpha below which a face is part of the grain-air interface
    static const scalar alphaBulk;


private:

    // Private Data

        //- Transpose traction on walls with one velocity
        wallTractionType wallTraction_;

        //- Both-sides diffusion coefficient c (0: off)
        scalar stabilisation_;

        //- Faces of the both-sides diffusion
        faceSet stabilisationFaces_;


    // Private Member Functions

        //- Cells with a face value of alpha below alphaBulk: the grain-air
        //  interface, where the term is switched off
        boolList interfaceCells() const;

        //- Whether the traction on patch patchi is dropped
        //  (wallTraction zero, a wall with one velocity)
        bool zeroTraction(const label patchi) const;


public:

    //- Runtime type information
    TypeName("etaDifference");


    // Constructors

        //- Construct from the model dictionary, U and alpha
        etaDifference
        (
            const dictionary& dict,
            const volVectorField& U,
            const volScalarField& alpha
        );


    //- Destructor
    virtual ~etaDifference() = default;


    // Member Functions

        //- 1/V sum_f (eta_f - eta_P) Sf.(grad U)^T_f, zero at the interface
        virtual tmp<volVectorField> divEtaGradUT
        (
            const volScalarField& muEff,
            const surfaceScalarField& muEffFace
        ) const;

        //- True for stabilisation c > 0
        virtual bool stabilised() const
        {
            return stabilisation_ > 0;
        }

        //- laplacian(K, U^k) - fvm::laplacian(K, U), K_f = c |eta_N - eta_P|
        virtual tmp<fvVectorMatrix> stabilisation
        (
            const volScalarField& muEff
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscousTransposeModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
