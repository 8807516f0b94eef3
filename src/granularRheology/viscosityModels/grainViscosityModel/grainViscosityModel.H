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
    Foam::viscosityModels::grainViscosityModel

Description
    Abstract base of the grain viscosity models (muI, nonlocalFluidity):
    an incompressible viscosityModel with a mu(I) rheology (muIRheology),
    read from the keyword-checked <type>Coeffs sub-dictionary and the
    phase's rho, the optional writeFields switch, and the kinematic
    viscosity field nu.  A derived model computes nu in calcNu();
    correct() relaxes the update between outer iterations where
    fvSolution's relaxationFactors/fields names the field
    (viscosityRelaxation.H).

    grainRheology(model) returns the rheology of any model derived from
    this class, nullptr for other viscosity models (Newtonian air).

Usage
    A derived model's coefficients, e.g. for muI:
    \verbatim
        grains
        {
            transportModel  muI;
            rho             1;
            muICoeffs
            {
                mu_s        0.62;
                dmu         0.48;
                I0          0.6;
                d           1;
                etaMax      1800;
                writeFields false;   // optional
            }
        }
    \endverbatim

SourceFiles
    grainViscosityModel.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_grainViscosityModel_H
#define viscosityModels_grainViscosityModel_H

#include "viscosityModel.H"
#include "muIRheology.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                    Class grainViscosityModel Declaration
\*---------------------------------------------------------------------------*/

class grainViscosityModel
:
    public viscosityModel
{
    // Private Data

        //- The derived model's type name (its coefficient dictionary is
        //  type + "Coeffs")
        const word type_;

        //- Keywords of the coefficient dictionary beyond the rheology's
        const wordList extraKeywords_;


protected:

    // Protected Data

        //- The local rheology (coefficients and kernels)
        muIRheology rheology_;

        //- Write the model's diagnostic fields
        bool writeFields_;

        //- Kinematic viscosity eta/rho
        volScalarField nu_;


    // Protected Member Functions

        //- The coefficient dictionary, keyword-checked
        const dictionary& coeffs(const dictionary& viscosityProperties) const;

        //- The registered confining pressure 'p' (FatalError if absent)
        const volScalarField& pressure() const;

        //- Update nu_ from the current velocity and pressure
        virtual void calcNu() = 0;


public:

    //- Runtime type information
    TypeName("grainViscosityModel");


    // Constructors

        //- Construct for the derived model of the given type; the derived
        //  constructor computes the first nu (calcNu)
        grainViscosityModel
        (
            const word& type,
            const wordList& extraKeywords,
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    //- Destructor
    virtual ~grainViscosityModel() = default;


    // Member Functions

        //- The rheology
        const muIRheology& rheology() const { return rheology_; }

        //- Return the laminar viscosity
        virtual tmp<volScalarField> nu() const { return nu_; }

        //- Return the laminar viscosity for patch
        virtual tmp<scalarField> nu(const label patchi) const
        {
            return nu_.boundaryField()[patchi];
        }

        //- Correct the laminar viscosity, relaxed towards the previous
        //  outer iteration's where fvSolution relaxationFactors/fields
        //  names this field (viscosityRelaxation.H)
        virtual void correct();

        //- Re-read the rheology and writeFields from transportProperties
        virtual bool read(const dictionary& viscosityProperties);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
