# SPDX-License-Identifier: GPL-3.0-or-later
"""Small granularInterFoam cases for the tests: a box mesh, fields, schemes
and PIMPLE controls shared with the silo tutorials."""

import os

from conftest import transport_properties
from foamcase import run, write_dict, write_field

SCHEMES = {
    "ddtSchemes": {"default": "Euler"},
    "gradSchemes": {"default": "Gauss linear"},
    "divSchemes": {
        "div(rhoPhi,U)": "Gauss linearUpwind grad(U)",
        "div(phi,alpha)": "Gauss vanLeer",
        "div(phirb,alpha)": "Gauss linear",
        "div(etaGradUT)": "Gauss linear"},
    "laplacianSchemes": {"default": "Gauss linear corrected"},
    "interpolationSchemes": {"default": "linear"},
    "snGradSchemes": {"default": "corrected"},
    # the viscous-limit scheme's transpose term (the linear face viscosity
    # is the interpolationSchemes default)
    "viscousTranspose": {"type": "etaDifference",
                         "wallTraction": "cellGradient",
                         "stabilisation": 0, "stabilisationFaces": "all"},
}


def schemes(face_viscosity=None, transpose=None):
    """fvSchemes: SCHEMES with interpolate(muEff) face_viscosity (e.g.
    'grainHarmonic alpha.grains 0.99') and the viscousTranspose entries
    of transpose replacing SCHEMES' (a dict with 'type': the whole model)."""
    out = dict(SCHEMES)
    if face_viscosity:
        out["interpolationSchemes"] = dict(
            SCHEMES["interpolationSchemes"],
            **{"interpolate(muEff)": face_viscosity})
    if transpose:
        out["viscousTranspose"] = dict(
            transpose if "type" in transpose
            else dict(SCHEMES["viscousTranspose"], **transpose))
    return out


def solution(pimple_extra=None):
    pimple = {"momentumPredictor": "yes", "nOuterCorrectors": 1,
              "nCorrectors": 3, "nNonOrthogonalCorrectors": 0,
              "ddtFluxCorrection": "standard"}
    pimple.update(pimple_extra or {})
    return {
        "solvers": {
            '"alpha.grains.*"': {
                "nAlphaCorr": 2, "nAlphaSubCycles": 1, "cAlpha": 1,
                "MULESCorr": "yes", "nLimiterIter": 3,
                "solver": "smoothSolver", "smoother": "symGaussSeidel",
                "tolerance": 1e-10, "relTol": 0},
            '"pcorr.*"': {"solver": "PCG", "preconditioner": "DIC",
                          "tolerance": 1e-10, "relTol": 0},
            "p_rgh": {"solver": "PCG", "preconditioner": "DIC",
                      "tolerance": 1e-10, "relTol": 0.01},
            "p_rghFinal": {"solver": "PCG", "preconditioner": "DIC",
                           "tolerance": 1e-10, "relTol": 0},
            '"U.*"': {"solver": "PBiCGStab", "preconditioner": "DILU",
                      "tolerance": 1e-11, "relTol": 0}},
        "PIMPLE": pimple,
        "relaxationFactors": {"equations": {'".*"': 1}},
    }


def control(endTime, deltaT, writeInterval, maxDeltaT, maxCo=0.5,
            adjust=True, extra=None):
    d = {"libs": '("libgranularRheology.so")',
         "application": "granularInterFoam", "startFrom": "latestTime",
         "startTime": 0, "stopAt": "endTime", "endTime": endTime,
         "deltaT": deltaT, "writeControl": "adjustable" if adjust
         else "runTime", "writeInterval": writeInterval, "purgeWrite": 0,
         "writeFormat": "ascii", "writePrecision": 12,
         "writeCompression": "off", "timeFormat": "general",
         "timePrecision": 8, "runTimeModifiable": "false",
         "adjustTimeStep": "yes" if adjust else "no", "maxCo": maxCo,
         "maxAlphaCo": maxCo, "maxDeltaT": maxDeltaT}
    d.update(extra or {})
    return d


def write_common(path, g, coeffs=None, granular=None, pimple_extra=None,
                 fv_schemes=None):
    write_dict(os.path.join(path, "system", "fvSchemes"),
               fv_schemes or SCHEMES)
    write_dict(os.path.join(path, "system", "fvSolution"),
               solution(pimple_extra))
    write_dict(os.path.join(path, "constant", "g"),
               {"dimensions": "[0 1 -2 0 0 0 0]",
                "value": "(%r %r %r)" % tuple(g)},
               cls="uniformDimensionedVectorField")
    write_dict(os.path.join(path, "constant", "transportProperties"),
               transport_properties(coeffs))
    write_dict(os.path.join(path, "constant", "turbulenceProperties"),
               {"simulationType": "laminar"})
    write_dict(os.path.join(path, "constant", "granularProperties"),
               granular or {})


def fill_fields(path, fill_height, width, boundary_U, boundary_p,
                boundary_alpha):
    write_field(os.path.join(path, "0", "U"), "volVectorField",
                "[0 1 -1 0 0 0 0]", "uniform (0 0 0)", boundary_U)
    write_field(os.path.join(path, "0", "p_rgh"), "volScalarField",
                "[1 -1 -2 0 0 0 0]", "uniform 0", boundary_p)
    write_field(os.path.join(path, "0", "alpha.grains"), "volScalarField",
                "[0 0 0 0 0 0 0]", "uniform 0", boundary_alpha)
    write_dict(os.path.join(path, "system", "setFieldsDict"), {
        "defaultFieldValues": "(volScalarFieldValue alpha.grains 0)",
        "regions": "(boxToCell { box (-1 -1 -1) (%r %r 1e3); fieldValues "
                   "(volScalarFieldValue alpha.grains 1); })"
                   % (width + 1, fill_height)})
    run("blockMesh", path, log="log.blockMesh")
    run("setFields", path, log="log.setFields")
