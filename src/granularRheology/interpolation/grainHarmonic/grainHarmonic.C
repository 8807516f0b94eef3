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

#include "grainHarmonic.H"
#include "linear.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(grainHarmonic, 0);

    surfaceInterpolationScheme<scalar>::
        addMeshConstructorToTable<grainHarmonic>
        addgrainHarmonicScalarMeshConstructorToTable_;

    surfaceInterpolationScheme<scalar>::
        addMeshFluxConstructorToTable<grainHarmonic>
        addgrainHarmonicScalarMeshFluxConstructorToTable_;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::grainHarmonic::readAlphaBulk(Istream& is)
{
    if (is.eof())
    {
        FatalIOErrorInFunction(is)
            << "Scheme grainHarmonic needs the grain alpha's name and the"
            << " face alpha of a grain face, e.g." << nl
            << "    interpolate(muEff) grainHarmonic alpha.grains 0.99;" << nl
            << exit(FatalIOError);
    }
    token t(is);
    if (!t.isNumber() || !(t.number() > 0 && t.number() <= 1))
    {
        FatalIOErrorInFunction(is)
            << "Scheme grainHarmonic: alphaBulk = " << t.info()
            << " is out of range." << nl
            << "    allowed range: (0, 1]" << nl
            << exit(FatalIOError);
    }
    return t.number();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::grainHarmonic::grainHarmonic(const fvMesh& mesh, Istream& is)
:
    surfaceInterpolationScheme<scalar>(mesh),
    alphaName_(is),
    alphaBulk_(readAlphaBulk(is))
{
    if (!mesh.foundObject<volScalarField>(alphaName_))
    {
        FatalIOErrorInFunction(is)
            << "Scheme grainHarmonic: no field " << alphaName_ << "." << nl
            << "    available: " << mesh.sortedNames<volScalarField>() << nl
            << exit(FatalIOError);
    }
}


Foam::grainHarmonic::grainHarmonic
(
    const fvMesh& mesh,
    const surfaceScalarField&,
    Istream& is
)
:
    grainHarmonic(mesh, is)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::surfaceScalarField>
Foam::grainHarmonic::weights(const volScalarField&) const
{
    NotImplemented;
    return nullptr;
}


Foam::tmp<Foam::surfaceScalarField>
Foam::grainHarmonic::interpolate(const volScalarField& vf) const
{
    const volScalarField& alpha =
        this->mesh().lookupObject<volScalarField>(alphaName_);

    const dimensionedScalar floor
    (
        "floor",
        vf.dimensions(),
        1e-15*max(gMax(vf.primitiveField()), VSMALL)
    );
    const volScalarField rVf("r" + vf.name(), 1/max(vf, floor));
    tmp<surfaceScalarField> tvff
    (
        surfaceScalarField::New
        (
            vf.name() + "Face",
            1/linearInterpolate(rVf)
        )
    );

    // The linear mean where a face is not between grain cells
    const surfaceScalarField alphaf(linearInterpolate(alpha));
    const surfaceScalarField vfLinear(linearInterpolate(vf));
    surfaceScalarField& vff = tvff.ref();
    forAll(vff, facei)
    {
        if (alphaf[facei] < alphaBulk_)
        {
            vff[facei] = vfLinear[facei];
        }
    }
    forAll(vff.boundaryField(), patchi)
    {
        fvsPatchScalarField& vfp = vff.boundaryFieldRef()[patchi];
        const fvsPatchScalarField& ap = alphaf.boundaryField()[patchi];
        const fvsPatchScalarField& lp = vfLinear.boundaryField()[patchi];
        forAll(vfp, facei)
        {
            if (ap[facei] < alphaBulk_)
            {
                vfp[facei] = lp[facei];
            }
        }
    }
    return tvff;
}


// ************************************************************************* //
