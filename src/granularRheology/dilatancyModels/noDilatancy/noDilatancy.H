/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::dilatancyModels::noDilatancy

Description
    Incompressible grains (phi = phiMax everywhere): inactive, so the solver
    adds no term and does no work for it.

Usage
    constant/granularProperties:
    \verbatim
        dilatancy { type none; }
    \endverbatim

SourceFiles
    noDilatancy.C

\*---------------------------------------------------------------------------*/

#ifndef dilatancyModels_noDilatancy_H
#define dilatancyModels_noDilatancy_H

#include "dilatancyModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dilatancyModels
{

/*---------------------------------------------------------------------------*\
                         Class noDilatancy Declaration
\*---------------------------------------------------------------------------*/

class noDilatancy
:
    public dilatancyModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from components
        noDilatancy
        (
            const dictionary& dict,
            const viscosityModel& grainViscosity,
            const volScalarField& alpha,
            const volVectorField& U,
            const volScalarField& p
        );


    //- Destructor
    virtual ~noDilatancy() = default;


    // Member Functions

        //- Inactive
        virtual bool active() const { return false; }

        //- Nothing to do
        virtual void correct() {}

        //- Not to be called: the solver checks active() first
        virtual tmp<volScalarField::Internal> divU() const;

        //- Not to be called: the solver checks active() first
        virtual tmp<volScalarField> mediumFraction() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dilatancyModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
