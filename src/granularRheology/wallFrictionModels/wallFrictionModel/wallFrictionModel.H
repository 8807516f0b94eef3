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
    Foam::wallFrictionModel

Description
    Base class of the front/back wall friction of a pseudo-2-D silo: a
    momentum sink of the grain phase, selected in constant/granularProperties.

    A model gives the coefficient K >= 0 of an implicit sink, added to the
    momentum equation as + fvm::Sp(K, U).  The 'none' model is inactive and
    the solver then adds nothing to the momentum equation.

Usage
    constant/granularProperties:
    \verbatim
        wallFriction
        {
            type    none;       // or HeleShaw (see HeleShaw.H)
        }
    \endverbatim
    No wallFriction entry is the same as type none.

SourceFiles
    wallFrictionModel.C

\*---------------------------------------------------------------------------*/

#ifndef wallFrictionModel_H
#define wallFrictionModel_H

#include "volFields.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class wallFrictionModel Declaration
\*---------------------------------------------------------------------------*/

class wallFrictionModel
{
protected:

    // Protected Data

        //- The model's dictionary (granularProperties/wallFriction)
        const dictionary dict_;

        //- Grain volume fraction
        const volScalarField& alpha_;

        //- Total pressure
        const volScalarField& p_;


public:

    //- Runtime type information
    TypeName("wallFrictionModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            wallFrictionModel,
            dictionary,
            (
                const dictionary& dict,
                const volScalarField& alpha,
                const volScalarField& p
            ),
            (dict, alpha, p)
        );


    // Constructors

        //- Construct from the model dictionary, alpha of the grains and p
        wallFrictionModel
        (
            const dictionary& dict,
            const volScalarField& alpha,
            const volScalarField& p
        );

        //- No copy construct
        wallFrictionModel(const wallFrictionModel&) = delete;


    // Selectors

        //- Select from the optional wallFriction sub-dictionary of
        //  granularDict (absent: none)
        static autoPtr<wallFrictionModel> New
        (
            const dictionary& granularDict,
            const volScalarField& alpha,
            const volScalarField& p
        );


    //- Destructor
    virtual ~wallFrictionModel() = default;


    // Member Functions

        //- False for 'none': the solver then adds no term
        virtual bool active() const = 0;

        //- Coefficient K [kg/m^3/s] of the implicit sink + fvm::Sp(K, U)
        virtual tmp<volScalarField> Sp(const volVectorField& U) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
