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
\*---------------------------------------------------------------------------*/

#include "grainViscosityModel.H"
#include "granularEntryChecks.H"
#include "viscosityRelaxation.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(grainViscosityModel, 0);
}
}


// * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * * * * //

namespace
{

// The phase density rho, range-checked
Foam::scalar grainDensity(const Foam::dictionary& viscosityProperties)
{
    using namespace Foam::granularEntryChecks;
    return readScalar(viscosityProperties, "rho", range::gt(0));
}

// The optional writeFields switch of a coefficient dictionary
bool writeFieldsSwitch(const Foam::dictionary& coeffs)
{
    return
        coeffs.found("writeFields")
     && Foam::granularEntryChecks::readSwitch(coeffs, "writeFields");
}

} // End anonymous namespace


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

const Foam::dictionary&
Foam::viscosityModels::grainViscosityModel::coeffs
(
    const dictionary& viscosityProperties
) const
{
    const dictionary& dict =
        viscosityProperties.optionalSubDict(type_ + "Coeffs");

    if (&dict != &viscosityProperties)
    {
        wordList allowed(muIRheology::keywords);
        allowed.append("writeFields");
        allowed.append(extraKeywords_);
        granularEntryChecks::checkKeywords(dict, allowed);
    }
    return dict;
}


const Foam::volScalarField&
Foam::viscosityModels::grainViscosityModel::pressure() const
{
    return muIRheology::confiningPressure
    (
        U_, type_, viscosityProperties_.dictName()
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::grainViscosityModel::grainViscosityModel
(
    const word& type,
    const wordList& extraKeywords,
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    viscosityModel(name, viscosityProperties, U, phi),
    type_(type),
    extraKeywords_(extraKeywords),
    rheology_(coeffs(viscosityProperties), grainDensity(viscosityProperties)),
    writeFields_(writeFieldsSwitch(coeffs(viscosityProperties))),
    nu_
    (
        IOobject
        (
            name,
            U_.time().timeName(),
            U_.db(),
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        U_.mesh(),
        dimensionedScalar(dimViscosity, Zero)
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::viscosityModels::grainViscosityModel::correct()
{
    relaxedViscosityUpdate(nu_, [this]{ calcNu(); });
}


bool Foam::viscosityModels::grainViscosityModel::read
(
    const dictionary& viscosityProperties
)
{
    viscosityModel::read(viscosityProperties);

    const dictionary& dict = coeffs(viscosityProperties);
    rheology_.read(dict, grainDensity(viscosityProperties));
    writeFields_ = writeFieldsSwitch(dict);

    return true;
}


// ************************************************************************* //
