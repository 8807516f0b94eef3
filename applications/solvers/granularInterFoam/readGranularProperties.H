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
Info<< "Reading granularProperties\n" << endl;
granularProperties granularProps(mesh);
const ddtFluxCorrectionType ddtFluxCorrection
(
    readDdtFluxCorrection
    (
        mesh.solutionDict().subDict("PIMPLE"), mesh, "ddt(rho,U)"
    )
);
