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
    The physics switches of granularInterFoam, read from
    constant/granularProperties.  Every keyword is checked: an unknown or
    misspelled entry is an error, and the numerical entries of earlier
    versions name their place in system/fvSchemes or fvSolution.

Usage
    constant/granularProperties:
    \verbatim
        // Optional: apply the component of g along this direction as an
        // explicit body force (periodic chute flows); see ghSplit.H
        bodyForceDirection (1 0 0);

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
#include "Pair.H"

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
private:

    // Private Data

        //- Body-force direction given
        bool bodyForce_;

        //- Unit vector of the body-force direction
        vector bodyForceDirection_;


public:

    //- Keywords allowed in constant/granularProperties
    static const wordList keywords;

    //- Numerical keywords of earlier versions and where they now live
    static const List<Pair<word>> movedKeywords;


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
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
