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
Description
    Mixture dynamic viscosity with the grain viscosity weighted by the
    medium fraction alpha_m (dilatancyModel::mediumFraction) instead of the
    grain volume fraction alpha:

        eta = alpha_m rho_1 nu_1 + (1 - alpha_m) rho_2 nu_2

    Used only when a dilatancy model is active; otherwise the solver keeps
    interFoam's rho*nuEff.

\*---------------------------------------------------------------------------*/

#ifndef mediumViscosity_H
#define mediumViscosity_H

#include "volFields.H"
#include "incompressibleTwoPhaseMixture.H"

namespace Foam
{

inline tmp<volScalarField> mediumViscosity
(
    const tmp<volScalarField>& tAlphaM,
    const incompressibleTwoPhaseMixture& mixture
)
{
    const volScalarField& alphaM = tAlphaM();
    return tmp<volScalarField>::New
    (
        "mediumViscosity",
        alphaM*mixture.rho1()*mixture.nuModel1().nu()
      + (scalar(1) - alphaM)*mixture.rho2()*mixture.nuModel2().nu()
    );
}

} // End namespace Foam

#endif

// ************************************************************************* //
