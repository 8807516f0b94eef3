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
Application
    granularRheometer

Description
    Evaluates the grain phase's viscosity model of a case under an imposed
    linear flow and uniform pressure p, at the (gammaDot, p) points of
    system/rheometerDict, and prints one line per point.  The flow is
        simpleShear             U = (gammaDot y, 0, 0)   (default)
        axisymmetricStretching  U = gammaDot (-x/2, y, 0), with x the radius
                                of an axisymmetric wedge mesh: the strain
                                rate diag(-1/2, 1, -1/2) gammaDot includes
                                the hoop strain u_r/r, so |gammaDot| =
                                sqrt(3) gammaDot (sqrt(5/2) without it)
    and each line reads

        rheometer gammaDot p nu eta spread

    nu is the model's kinematic viscosity in cell 0, eta = rho nu, and
    spread is the largest relative deviation of nu over all cells (0 for a
    uniform state).  Use it to check a coefficient set before a run; the
    tests compare it with the closed-form mu(I) law.

Usage
    system/rheometerDict:
    \verbatim
        phase   grains;               // phase of transportProperties
        points  ((1 10) (0.01 1e-3) (5 0) (2 -1));   // (gammaDot p) pairs
        flow    simpleShear;      // optional: or axisymmetricStretching
        write   false;    // optional: write the model's fields (nu, and
                          // e.g. the fluidity of nonlocalFluidity) of the
                          // last point to the start time directory
    \endverbatim
    then run \c granularRheometer in the case.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "viscosityModel.H"
#include "Tuple2.H"
#include "granularEntryChecks.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Evaluate the grain viscosity model under imposed uniform shear"
    );
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    IOdictionary rheometerDict
    (
        IOobject
        (
            "rheometerDict",
            runTime.system(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    const word phaseName(rheometerDict.get<word>("phase"));
    const List<Tuple2<scalar, scalar>> points
    (
        rheometerDict.get<List<Tuple2<scalar, scalar>>>("points")
    );

    IOdictionary transportProperties
    (
        IOobject
        (
            "transportProperties",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    const bool stretching =
        granularEntryChecks::readOptionalWord
        (
            rheometerDict, "flow", {"simpleShear", "axisymmetricStretching"},
            "simpleShear"
        ) == "axisymmetricStretching";

    const dictionary& phaseDict = transportProperties.subDict(phaseName);
    const scalar rho = phaseDict.get<scalar>("rho");

    volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh),
        mesh,
        dimensionedVector(dimVelocity, Zero)
    );
    volScalarField p
    (
        IOobject("p", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimPressure, Zero)
    );
    surfaceScalarField phi
    (
        IOobject("phi", runTime.timeName(), mesh),
        fvc::flux(U)
    );

    // Model constructed with U = 0, p = 0; each point re-evaluates it
    autoPtr<viscosityModel> model
    (
        viscosityModel::New("nu." + phaseName, phaseDict, U, phi)
    );

    Info<< "# rheometer gammaDot p nu eta spread" << nl;

    for (const Tuple2<scalar, scalar>& pt : points)
    {
        const scalar gammaDot = pt.first();

        // The imposed linear flow at the points x (cells, patch faces)
        const auto flowAt = [=](const vectorField& x)
        {
            tmp<vectorField> tu(new vectorField(x.size(), Zero));
            vectorField& u = tu.ref();
            forAll(x, i)
            {
                u[i] =
                    stretching
                  ? gammaDot*vector(-0.5*x[i].x(), x[i].y(), 0)
                  : gammaDot*vector(x[i].y(), 0, 0);
            }
            return tu;
        };
        U.primitiveFieldRef() = flowAt(mesh.C().primitiveField());
        forAll(U.boundaryField(), patchi)
        {
            // constraint patches (empty, wedge) follow the cells
            if (!polyPatch::constraintType(mesh.boundary()[patchi].type()))
            {
                U.boundaryFieldRef()[patchi] ==
                    flowAt(mesh.C().boundaryField()[patchi]);
            }
        }
        U.correctBoundaryConditions();
        p == dimensionedScalar("p", dimPressure, pt.second());

        model->correct();

        const scalarField nu(model->nu()().primitiveField());
        const scalar nu0 = nu[0];
        const scalar spread =
            max(mag(nu - nu0))/max(mag(nu0), VSMALL);

        Sout.precision(17);
        Sout<< "rheometer " << gammaDot << ' '
            << pt.second() << ' ' << nu0 << ' ' << rho*nu0 << ' '
            << spread << endl;
    }

    // Optional: write the model's fields of the last point (e.g. the
    // fluidity of nonlocalFluidity) to the start time directory
    if
    (
        rheometerDict.found("write")
     && granularEntryChecks::readSwitch(rheometerDict, "write")
    )
    {
        runTime.writeNow();
        Info<< "Wrote the fields of the last point to "
            << runTime.timePath() << nl;
    }

    Info<< nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
