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
    Foam::wallFrictionModels::HeleShaw

Description
    Coulomb friction of the grains on the front and back walls of a
    pseudo-2-D silo of thickness W_d (paper Eqs. wall_NS and hele-shaw):
    a force per unit volume of grains

        f = -F p+ u/|u|,    F = 2 mu_w/W_d,    p+ = max(p, 0)

    opposite to the in-plane velocity.  It is discretised implicitly, as the
    sink + fvm::Sp(K, U) with

        K = alpha F p+ / max(|U|, Ureg)

    (alpha: grain fraction, so the air feels no wall friction).  Because
    the sink only enlarges the diagonal, it slows the velocity towards zero
    and cannot reverse it, whatever the time step: this is the paper's rule
    "if the update exceeds the velocity, set it to zero" without its
    time-step limit.  Below |U| = Ureg the friction force falls linearly to
    zero with |U| (a regularisation of the Coulomb law at rest).

Usage
    constant/granularProperties:
    \verbatim
        wallFriction
        {
            type    HeleShaw;
            F       0.5;        // 2 mu_w/W_d [1/m], >= 0
            // or, instead of F:
            // mu_w  0.25;      // wall friction coefficient, >= 0
            // Wd    1;         // wall gap [m], > 0
            Ureg    1e-4;       // optional [m/s], > 0; default 1e-4
        }
    \endverbatim

SourceFiles
    HeleShaw.C

\*---------------------------------------------------------------------------*/

#ifndef wallFrictionModels_HeleShaw_H
#define wallFrictionModels_HeleShaw_H

#include "wallFrictionModel.H"
#include "dimensionedScalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace wallFrictionModels
{

/*---------------------------------------------------------------------------*\
                          Class HeleShaw Declaration
\*---------------------------------------------------------------------------*/

class HeleShaw
:
    public wallFrictionModel
{
    // Private Data

        //- Friction strength F = 2 mu_w/W_d
        dimensionedScalar F_;

        //- Speed below which the Coulomb force is regularised
        dimensionedScalar Ureg_;


public:

    //- Runtime type information
    TypeName("HeleShaw");

    //- Default of Ureg [m/s]
    static const scalar UregDefault;


    // Constructors

        //- Construct from the model dictionary, alpha and p
        HeleShaw
        (
            const dictionary& dict,
            const volScalarField& alpha,
            const volScalarField& p
        );


    //- Destructor
    virtual ~HeleShaw() = default;


    // Member Functions

        //- Active
        virtual bool active() const { return true; }

        //- Friction strength F
        const dimensionedScalar& F() const { return F_; }

        //- K = alpha F p+ / max(|U|, Ureg)
        virtual tmp<volScalarField> Sp(const volVectorField& U) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace wallFrictionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
