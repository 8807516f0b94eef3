# SPDX-License-Identifier: GPL-3.0-or-later
"""A grain column at rest in a closed-bottom box, open to the air at the top.

The exact solution of the mu(I) model is u = 0 with lithostatic pressure
p = rho g (h - y).  With the viscosity cap the static grains are a fluid of
viscosity etaMax, so any residual motion must stay far below the velocity
scale of such a fluid driven by its whole weight, U_eta = rho g h^2/etaMax.

Checks after 20 time units:
- max |p - rho g (h - y)| <= 1 % of rho g h over the grain cells below the
  interface cell row;
- max |U| over the grain cells <= 1e-3 U_eta (the stated creep bound).

With interFoam's form of div(eta (grad U)^T) both fail (docs/numerics.md):
a spurious circulation |U| ~ 3e-4 carries 6 % of the weight on the walls.
The second test runs that form and checks the defect is still detected, so
the check itself can fail.

siloWallLoads on the same column (t = 20): the side walls of a column at
rest carry none of its weight, so the Janssen fit must give the
lithostatic column, K = 1 within 1 % and K mu_w below 0.005, with the
wall normal stress at the bottom within 1 % of rho g h.  With interFoam's
form the wall shear of the circulation shows as K mu_w > 0.005 or a
bottom stress more than 1 % below lithostatic.
"""


import os

import numpy as np
import pytest

from conftest import MEDIUM
from foamcase import block_box, read_internal_scalar, read_internal_vector
from foamcase import run, write_dict
from silofoam import walls
from solvercase import control, fill_fields, schemes, write_common
from verification.test_bagnold import latest_time

WIDTH, HEIGHT, FILL = 10.0, 30.0, 20.0
NX, NY = 10, 30
END = 20.0


def make_column(path, coeffs=None, granular=None, pimple_extra=None,
                end=END, fv_schemes=None):
    patches = {
        "walls": ("wall", ["xmin", "xmax", "ymin"], {}),
        "atmosphere": ("patch", ["ymax"], {}),
        "frontAndBack": ("empty", ["zmin", "zmax"], {}),
    }
    write_dict(os.path.join(path, "system", "blockMeshDict"),
               block_box(NX, NY, 1, WIDTH, HEIGHT, 1.0, patches))
    write_dict(os.path.join(path, "system", "controlDict"),
               control(end, 1e-3, end, 0.05))
    write_common(path, (0.0, -1.0, 0.0), coeffs=coeffs, granular=granular,
                 pimple_extra=pimple_extra, fv_schemes=fv_schemes)
    empty = {"type": "empty"}
    fill_fields(
        path, FILL, WIDTH,
        {"walls": {"type": "noSlip"},
         "atmosphere": {"type": "pressureInletOutletVelocity",
                        "value": "uniform (0 0 0)"},
         "frontAndBack": empty},
        {"walls": {"type": "fixedFluxPressure", "value": "uniform 0"},
         "atmosphere": {"type": "prghTotalPressure", "p0": "uniform 0",
                        "value": "uniform 0"},
         "frontAndBack": empty},
        {"walls": {"type": "zeroGradient"},
         "atmosphere": {"type": "inletOutlet", "inletValue": "uniform 0",
                        "value": "uniform 0"},
         "frontAndBack": empty})


def run_column(case_dir, granular=None, pimple_extra=None, fv_schemes=None):
    make_column(case_dir, granular=granular, pimple_extra=pimple_extra,
                fv_schemes=fv_schemes)
    run("granularInterFoam", case_dir, log="log.granularInterFoam")
    t = latest_time(case_dir)
    assert abs(float(t) - END) < 1e-6
    run("postProcess -func writeCellCentres -time %s" % t, case_dir,
        log="log.cellCentres")
    y = read_internal_vector(os.path.join(case_dir, t, "C"))[:, 1]
    U = read_internal_vector(os.path.join(case_dir, t, "U"))
    p = read_internal_scalar(os.path.join(case_dir, t, "p"))
    dy = HEIGHT / NY
    grain = y < FILL - dy
    perr = np.max(np.abs(p[grain] - (FILL - y[grain]))) / FILL
    Ueta = FILL ** 2 / MEDIUM["etaMax"]
    umax = np.max(np.linalg.norm(U[grain], axis=1))
    with open(os.path.join(case_dir, "result.txt"), "w") as f:
        f.write("max_p_err %.6g\numax %.6g\nU_eta %.6g\n"
                % (perr, umax, Ueta))
    print("column: max p error %.3g of rho g h; max |U| = %.3g = %.3g U_eta"
          % (perr, umax, umax / Ueta))
    return perr, umax, Ueta


def wall_loads(case_dir):
    res = walls.analyse(case_dir, skip=END)
    j = res["janssen"]
    print("column wall loads: K = %.4f, K mu_w = %.4g, bottom/lithostatic "
          "%.4f" % (j["K"], j["K_mu_w"],
                    res["sigma_n_over_lithostatic_at_bottom"]))
    return j, res["sigma_n_over_lithostatic_at_bottom"]


def test_column_at_rest(case_dir):
    perr, umax, Ueta = run_column(case_dir)
    assert perr <= 0.01
    assert umax <= 1e-3 * Ueta
    fit, bottom = wall_loads(case_dir)
    assert fit["K"] == pytest.approx(1.0, abs=0.01)
    assert abs(fit["K_mu_w"]) < 0.005
    assert bottom == pytest.approx(1.0, abs=0.01)


def test_column_interFoam_stress_form_is_caught(case_dir):
    perr, umax, Ueta = run_column(case_dir, fv_schemes=schemes(
        transpose={"type": "interFoam"}))
    assert perr > 0.01 or umax > 1e-3 * Ueta
    fit, bottom = wall_loads(case_dir)
    assert fit["K_mu_w"] > 0.005 or bottom < 0.99


def test_write_fields_option(case_dir):
    """writeFields true writes I, muI and etaCapped at write times; in the
    static column the grains far below the surface sit at the cap."""
    coeffs = dict(MEDIUM, writeFields="true")
    make_column(case_dir, coeffs=coeffs)
    run("granularInterFoam", case_dir, log="log.granularInterFoam")
    t = latest_time(case_dir)
    for name in ("I", "muI", "etaCapped"):
        assert os.path.exists(os.path.join(case_dir, t, name)), name
    capped = read_internal_scalar(os.path.join(case_dir, t, "etaCapped"))
    mu = read_internal_scalar(os.path.join(case_dir, t, "muI"))
    # bottom row (cells 0..NX-1): at rest, capped, mu close to mu_s
    assert np.all(capped[:NX] == 1)
    assert np.all(np.abs(mu[:NX] - MEDIUM["mu_s"]) < 1e-3)
