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
// Gravity split for periodic (chute) flows: the component of g along the
// unit vector bodyForceDirection (if given) is applied as an explicit body
// force rho*gBody; the rest, gPerp, enters p_rgh = p - rho*gh as in interFoam.
// Without bodyForceDirection, gPerp = g and no body force term is assembled.

const dimensionedVector gBody
(
    "gBody",
    g.dimensions(),
    granularProps.bodyForce() ? (g.value() & granularProps.bodyForceDirection())
       *granularProps.bodyForceDirection() : vector::zero
);
const dimensionedVector gPerp("gPerp", g.dimensions(), g.value() - gBody.value());

Info<< "Calculating field g.h with g = " << gPerp.value();
if (granularProps.bodyForce())
{
    Info<< " and body force gBody = " << gBody.value();
}
Info<< endl;

dimensionedScalar ghRef
(
    mag(gPerp.value()) > SMALL
  ? gPerp & (cmptMag(gPerp.value())/mag(gPerp.value()))*hRef
  : dimensionedScalar("ghRef", g.dimensions()*dimLength, 0)
);
volScalarField gh("gh", (gPerp & mesh.C()) - ghRef);
surfaceScalarField ghf("ghf", (gPerp & mesh.Cf()) - ghRef);
