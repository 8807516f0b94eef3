# SPDX-License-Identifier: GPL-3.0-or-later
"""Linear dilatancy on the Bagnold chute: grain mass, phi(I) and phi_g = 0.

The periodic chute of test_bagnold (tan(theta) = 0.8, a 20 d layer) with
an open top (atmosphere) instead of the lid, so the dilating layer can push
the air out.  The steady flow has the uniform inertial number

    I_theta = I0 (tan(theta) - mu_s)/(mu_s + dmu - tan(theta)) = 0.36,

so phi = phiMax - phiG I_theta = 0.528 for (0.6, 0.2, 0.2), and the layer
swells from 20 d to 20 phiMax/phi = 22.7 d.

Checks:
* grain mass: the grain volume sum(alpha V) (the mass over rho_1) stays
  at its initial value to 1e-8 relative over the whole run (the layer
  shears from rest, so I and phi vary in space and time), and so does the
  balance that counts the grain flux through the open top;
* in the bulk (y < 18 d) phi equals the formula at I_theta within 1 %, and
  the medium fraction alpha phiMax/phi is 1 within 2 % (the volume source
  keeps the medium filled);
* the free surface (alpha = half its bulk value) is at 22.7 d within
  1.5 cells;
* phiG = 0 gives the incompressible result to round-off (measured: 0);
* divergenceSign paper (the paper's div(U) = +(1/rho) Drho/Dt): the
  source compacts the sheared layer instead of dilating it, alpha runs
  past 1 and the guard stops the run (measured: alpha = 1.0105 at
  t = 2.76), and the log reports the grain mass the form destroys
  (about -1.2 per unit time just before, 0.6 % of the layer); the
  mass-conserving run logs nothing of the kind.
The dilating chute runs with the viscous-limit scheme's coupling and with
the courant scheme's (measured: the same phi, surface and drift 3.5e-13).
"""

import glob
import math
import os
import re

import numpy as np
import pytest

from conftest import MEDIUM
from foamcase import block_box, read_internal_scalar, read_internal_vector
from foamcase import run, write_dict
from solvercase import control, fill_fields, solution, write_common
from silofoam import flowrate
from verification.test_bagnold import (COURANT_SCHEMES, COURANT_PIMPLE,
                                       H_DOMAIN, H_GRAIN, NY, TAN_THETA)

PHI_MAX, PHI_MIN, PHI_G = 0.6, 0.2, 0.2
END = 1200.0


def make_open_chute(path, dilatancy, end=END, scheme="viscousLimit"):
    theta = math.atan(TAN_THETA)
    g = (math.sin(theta), -math.cos(theta), 0.0)
    patches = {
        "left": ("cyclic", ["xmin"], {"neighbourPatch": "right"}),
        "right": ("cyclic", ["xmax"], {"neighbourPatch": "left"}),
        "bed": ("wall", ["ymin"], {}),
        "atmosphere": ("patch", ["ymax"], {}),
        "frontAndBack": ("empty", ["zmin", "zmax"], {}),
    }
    write_dict(os.path.join(path, "system", "blockMeshDict"),
               block_box(1, NY, 1, 10.0, H_DOMAIN, 1.0, patches))
    ctrl = control(end, 1e-3, end / 3, 0.1, extra={
        "writePrecision": 17,
        "functions": "{ grainVolume { type volFieldValue; libs "
                     "(\"libfieldFunctionObjects.so\"); fields "
                     "(alpha.grains); operation volIntegrate; regionType "
                     "all; writeFields false; log false; writeControl "
                     "timeStep; writeInterval 1; } atmosphereFlux { type "
                     "surfaceFieldValue; libs (\"libfieldFunctionObjects.so\");"
                     " fields (alphaPhi0.grains phi); operation sum; "
                     "regionType patch; name atmosphere; writeFields false; "
                     "log false; writeControl timeStep; writeInterval 1; } }"})
    write_dict(os.path.join(path, "system", "controlDict"), ctrl)
    granular = {"bodyForceDirection": "(1 0 0)", "dilatancy": dilatancy}
    pimple = {}
    fv_schemes = None
    if scheme == "courant":
        fv_schemes = COURANT_SCHEMES
        pimple.update(COURANT_PIMPLE)
    write_common(path, g, granular=granular, pimple_extra=pimple,
                 fv_schemes=fv_schemes)
    # grain mass is conserved to the tolerance of the implicit alpha
    # predictor: 1e-10 gave a drift of 1e-8 per 100 time units, 1e-15 one
    # of 1e-13 (measured)
    sol = solution(pimple)
    sol["solvers"]['"alpha.grains.*"']["tolerance"] = 1e-15
    write_dict(os.path.join(path, "system", "fvSolution"), sol)
    cyc = {"type": "cyclic"}
    empty = {"type": "empty"}
    fill_fields(
        path, H_GRAIN, 10.0,
        {"left": cyc, "right": cyc, "bed": {"type": "noSlip"},
         "atmosphere": {"type": "pressureInletOutletVelocity",
                        "value": "uniform (0 0 0)"},
         "frontAndBack": empty},
        {"left": cyc, "right": cyc,
         "bed": {"type": "fixedFluxPressure", "value": "uniform 0"},
         "atmosphere": {"type": "prghTotalPressure", "p0": "uniform 0",
                        "value": "uniform 0"},
         "frontAndBack": empty},
        {"left": cyc, "right": cyc, "bed": {"type": "zeroGradient"},
         "atmosphere": {"type": "inletOutlet", "inletValue": "uniform 0",
                        "value": "uniform 0"},
         "frontAndBack": empty})


def linear(phi_g):
    # relaxation 5: with 1 the pressure oscillated (measured, t > 25)
    return {"type": "linear", "phiMax": PHI_MAX, "phiMin": PHI_MIN,
            "phiG": phi_g, "relaxation": 5}


def grain_volume(path):
    f = glob.glob(os.path.join(path, "postProcessing", "grainVolume", "*",
                               "volFieldValue.dat"))[0]
    return np.loadtxt(f, comments="#")[:, 1]


@pytest.mark.parametrize("scheme", ["viscousLimit", "courant"])
def test_dilating_chute(case_dir, scheme):
    make_open_chute(case_dir, linear(PHI_G), scheme=scheme)
    run("granularInterFoam", case_dir, log="log.granularInterFoam")
    V = grain_volume(case_dir)
    drift = np.max(np.abs(V - V[0])) / V[0]
    # the balance also counts grains through the open top (none expected)
    balance = flowrate.analyse(case_dir, ["atmosphere"],
                               t_skip=1.0)[0]["mass_balance_rel_error"]

    t = "%g" % END
    run("postProcess -func writeCellCentres -time %s" % t, case_dir,
        log="log.cellCentres")
    y = read_internal_vector(os.path.join(case_dir, t, "C"))[:, 1]
    alpha = read_internal_scalar(os.path.join(case_dir, t, "alpha.grains"))
    phi = read_internal_scalar(os.path.join(case_dir, t,
                                            "packingFraction.grains"))
    c = MEDIUM
    I = c["I0"] * (TAN_THETA - c["mu_s"]) / (c["mu_s"] + c["dmu"]
                                             - TAN_THETA)
    phi_exact = PHI_MAX - PHI_G * I
    bulk = y < 18.0
    phi_err = np.max(np.abs(phi[bulk] - phi_exact)) / phi_exact
    medium = alpha[bulk] * PHI_MAX / phi[bulk]
    medium_err = np.max(np.abs(medium - 1))
    half = 0.5 * np.median(alpha[bulk])
    k = np.argmax(alpha < half)            # first cell above the surface
    # linear interpolation of the crossing between cells k-1 and k
    y_surf = y[k - 1] + (alpha[k - 1] - half) / (alpha[k - 1] - alpha[k]) \
        * (y[k] - y[k - 1])
    h_exact = H_GRAIN * PHI_MAX / phi_exact
    dy = H_DOMAIN / NY
    print("dilating chute: grain volume drift %.2e, balance with the "
          "atmosphere outflow %.2e; phi bulk error %.2e "
          "(phi_exact %.4f); medium fraction error %.2e; surface at %.3f "
          "(expected %.3f)" % (drift, balance, phi_err, phi_exact, medium_err,
                               y_surf, h_exact))
    assert balance <= 1e-8
    assert drift <= 1e-8
    log = open(os.path.join(case_dir, "log.granularInterFoam")).read()
    assert "grain mass created" not in log
    assert phi_err <= 0.01
    assert medium_err <= 0.02
    assert abs(y_surf - h_exact) <= 1.5 * dy


def test_paper_sign_compacts_and_is_stopped(case_dir):
    dil = dict(linear(PHI_G), divergenceSign="paper")
    make_open_chute(case_dir, dil, end=100.0)
    rc, log = run("granularInterFoam", case_dir, log="log.granularInterFoam",
                  check=False)
    assert rc != 0
    assert "Numerical trouble" in log and "alpha.grains" in log
    created = [float(x) for x in re.findall(
        r"divergenceSign paper: grain mass created (\S+) per unit time",
        log)]
    print("paper sign: stopped after %d steps; mass created, last: %.3g"
          % (len(created), created[-1]))
    assert len(created) > 10 and created[-1] < -0.1


def test_zero_phi_g_is_incompressible(case_dir):
    base = os.path.join(case_dir, "none")
    dil = os.path.join(case_dir, "phiG0")
    make_open_chute(base, {"type": "none"}, end=100.0)
    make_open_chute(dil, linear(0.0), end=100.0)
    for path in (base, dil):
        run("granularInterFoam", path, log="log.granularInterFoam")
    worst = 0.0
    for name, reader in (("U", read_internal_vector),
                         ("p_rgh", read_internal_scalar),
                         ("alpha.grains", read_internal_scalar)):
        a = reader(os.path.join(base, "100", name))
        b = reader(os.path.join(dil, "100", name))
        worst = max(worst, np.max(np.abs(a - b))
                    / max(np.max(np.abs(a)), 1e-300))
    print("phiG = 0 vs none: max relative difference %.3g" % worst)
    assert worst <= 1e-12
