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
    Foam::viscousTransposeModel

Description
    Base class of the explicit part of granularInterFoam's viscous stress,
    div(eta (grad U)^T) of div(2 eta D) = div(eta grad U) + div(eta (grad U)^T)
    (paper Eq. 1), selected in system/fvSchemes: a numerical choice, the
    implicit div(eta grad U) being the same for all.

    A model gives the explicit term, and may add an implicit matrix that
    stabilises its lag over the outer iterations (stabilised(),
    stabilisation()).  Types: etaDifference (etaDifference.H), interFoam
    (interFoamTranspose.H) and none (noTranspose.H).

Usage
    system/fvSchemes:
    \verbatim
        viscousTranspose
        {
            type                etaDifference;
            wallTraction        zero;
            stabilisation       1;
            stabilisationFaces  bulk;
        }
    \endverbatim
    No viscousTranspose entry is type etaDifference with its defaults
    (those above, the courant scheme's).

SourceFiles
    viscousTransposeModel.C

\*---------------------------------------------------------------------------*/

#ifndef viscousTransposeModel_H
#define viscousTransposeModel_H

#include "volFields.H"
#include "surfaceFields.H"
#include "fvMatrices.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class viscousTransposeModel Declaration
\*---------------------------------------------------------------------------*/

class viscousTransposeModel
{
protected:

    // Protected Data

        //- The model's dictionary (fvSchemes/viscousTranspose)
        const dictionary dict_;

        //- Velocity
        const volVectorField& U_;

        //- Grain volume fraction
        const volScalarField& alpha_;


    // Protected Member Functions

        //- A zero explicit term, named and dimensioned as the others
        tmp<volVectorField> zeroTerm(const volScalarField& muEff) const;


public:

    //- Runtime type information
    TypeName("viscousTransposeModel");

    //- Name of the model's sub-dictionary of fvSchemes
    static const word dictName;


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            viscousTransposeModel,
            dictionary,
            (
                const dictionary& dict,
                const volVectorField& U,
                const volScalarField& alpha
            ),
            (dict, U, alpha)
        );


    // Constructors

        //- Construct from the model dictionary, U and alpha of the grains
        viscousTransposeModel
        (
            const dictionary& dict,
            const volVectorField& U,
            const volScalarField& alpha
        );

        //- No copy construct
        viscousTransposeModel(const viscousTransposeModel&) = delete;


    // Selectors

        //- Select from the optional viscousTranspose sub-dictionary of the
        //  mesh's fvSchemes (absent: etaDifference with its defaults)
        static autoPtr<viscousTransposeModel> New
        (
            const volVectorField& U,
            const volScalarField& alpha
        );


    //- Destructor
    virtual ~viscousTransposeModel() = default;


    // Member Functions

        //- The explicit term div(eta (grad U)^T), with eta the cell
        //  viscosity muEff and muEffFace its face values
        virtual tmp<volVectorField> divEtaGradUT
        (
            const volScalarField& muEff,
            const surfaceScalarField& muEffFace
        ) const = 0;

        //- True if stabilisation() adds a matrix (default: false)
        virtual bool stabilised() const
        {
            return false;
        }

        //- The implicit stabilisation of the explicit term's lag
        virtual tmp<fvVectorMatrix> stabilisation
        (
            const volScalarField& muEff
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
