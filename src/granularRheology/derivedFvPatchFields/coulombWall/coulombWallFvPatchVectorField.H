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
    Foam::coulombWallFvPatchVectorField

Description
    Velocity condition of a wall with Coulomb friction: the grains stick
    while the wall shear stress stays below mu_w p+, and slide with the
    stress at that bound otherwise (a finite wall friction angle
    delta_w = atan(mu_w); noSlip is the limit mu_w -> infinity).

    A partialSlip condition whose value fraction f (1: no slip, 0: free
    slip) is set from the stress the no-slip wall would carry,

        tau_ns = eta_w |u_t| deltaCoeffs,   u_t = (I - n n) & U_P,
        f      = 1                        if tau_ns <= mu_w p+,
                 mu_w p+ / tau_ns         otherwise,

    so that the wall stress eta_w f |u_t| deltaCoeffs is mu_w p+ where the
    wall slips.  eta_w is the wall value of granularInterFoam's mixture
    viscosity (the field muEff) and p+ = max(p, 0) the pressure on the
    wall face.  f is under-relaxed, f <- f + relaxation (f_target - f), each
    time the coefficients are updated (once per outer iteration).

Usage
    0/U:
    \verbatim
        walls
        {
            type        coulombWall;
            mu_w        0.3;        // tan(delta_w), in (0, 1e+15]
            relaxation  0.5;        // optional, in (0, 1]; default 1
            value       uniform (0 0 0);
        }
    \endverbatim

SourceFiles
    coulombWallFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef coulombWallFvPatchVectorField_H
#define coulombWallFvPatchVectorField_H

#include "partialSlipFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                Class coulombWallFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class coulombWallFvPatchVectorField
:
    public partialSlipFvPatchVectorField
{
    // Private Data

        //- Wall friction coefficient tan(delta_w)
        scalar muW_;

        //- Under-relaxation of the value fraction
        scalar relaxation_;


public:

    //- Runtime type information
    TypeName("coulombWall");


    // Constructors

        //- Construct from patch and internal field
        coulombWallFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        coulombWallFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        coulombWallFvPatchVectorField
        (
            const coulombWallFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Construct as copy
        coulombWallFvPatchVectorField(const coulombWallFvPatchVectorField&);

        //- Construct as copy setting internal field reference
        coulombWallFvPatchVectorField
        (
            const coulombWallFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new coulombWallFvPatchVectorField(*this)
            );
        }

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new coulombWallFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        //- Set the value fraction from the Coulomb bound
        virtual void updateCoeffs();

        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
