# SPDX-License-Identifier: GPL-3.0-or-later
"""nonlocalFluidity: the g equation against its 1-D analytic solution.

A channel between no-slip walls at y = +-h (periodic in x) under uniform
shear gammaDot and uniform pressure p (granularRheometer imposes both), so
that g_loc = gammaDot/mu(I) and xi are uniform.  With g = 0 on the walls

    g - xi^2 g'' = g_loc   gives   g = g_loc (1 - cosh(y/xi)/cosh(h/xi)).

A sets xi through the paper's law (xi = A d sqrt((mu_s + dmu - mu)/(dmu
(mu - mu_s))), computed here independently); xiMax is far above it.

Checks: RMS(g - g_exact) <= 1 % of g_loc at xi/h = 0.1, 0.5, 2 on 100
cells across, and the observed order of the RMS error between 10, 20, 40
and 80 cells (xi/h = 0.5) is 2 within 0.2.

The other wall conditions (wallFluidity zeroGradient, local) have the
uniform solution g = g_loc in this channel, where g = 0 on the walls
takes most of it away (the cosh profile at xi/h = 2 lowers the mean
by 92 %): each must give g = g_loc within 1e-5 (the precision of the
written field), and a restart field file
with the other wall type is refused with the entry named.
"""

import math
import os

import numpy as np
import pytest

from conftest import MEDIUM
from foamcase import block_box, read_internal_scalar, run, write_dict
from silocase import edit
from unit.test_rheometer import make_rheometer_case

H = 10.0
GAMMA = 1.0
P = 10.0
RHO = 1.0


def local_state(c=MEDIUM):
    I = GAMMA * c["d"] / math.sqrt(P / RHO)
    mu = c["mu_s"] + c["dmu"] * I / (c["I0"] + I)
    xi_per_A = c["d"] * math.sqrt((c["mu_s"] + c["dmu"] - mu)
                                  / (c["dmu"] * (mu - c["mu_s"])))
    return GAMMA / mu, xi_per_A


def solve_channel(path, ny, xi, wall_fluidity=None):
    g_loc, xi_per_A = local_state()
    coeffs = dict(MEDIUM, A=xi / xi_per_A, xiMax=1e3)
    if wall_fluidity is not None:
        coeffs["wallFluidity"] = wall_fluidity
    make_rheometer_case(path, coeffs=coeffs, rho=RHO,
                        model="nonlocalFluidity")
    patches = {
        "left": ("cyclic", ["xmin"], {"neighbourPatch": "right"}),
        "right": ("cyclic", ["xmax"], {"neighbourPatch": "left"}),
        "walls": ("wall", ["ymin", "ymax"], {}),
        "frontAndBack": ("empty", ["zmin", "zmax"], {}),
    }
    # y from 0 to 2h: the channel centre is at y = h
    write_dict(os.path.join(path, "system", "blockMeshDict"),
               block_box(1, ny, 1, 1.0, 2 * H, 1.0, patches))
    write_dict(os.path.join(path, "system", "rheometerDict"),
               {"phase": "grains", "points": "((%r %r))" % (GAMMA, P),
                "write": "true"})
    write_dict(os.path.join(path, "system", "fvSolution"), {"solvers": {
        '"fluidity.*"': {"solver": "PBiCGStab", "preconditioner": "DILU",
                         "tolerance": 1e-13, "relTol": 0}}})
    run("blockMesh", path, log="log.blockMesh")
    run("granularRheometer", path, log="log.granularRheometer")
    g = read_internal_scalar(os.path.join(path, "0", "fluidity.grains"))
    if wall_fluidity in ("zeroGradient", "local"):
        exact = np.full(ny, g_loc)
    else:
        y = -H + (np.arange(ny) + 0.5) * 2 * H / ny      # from the centre
        exact = g_loc * (1 - np.cosh(y / xi) / np.cosh(H / xi))
    return math.sqrt(np.mean((g - exact) ** 2)) / g_loc


@pytest.mark.parametrize("ratio", [0.1, 0.5, 2.0])
def test_fluidity_channel(case_dir, ratio):
    err = solve_channel(case_dir, 100, ratio * H)
    print("xi/h = %g: RMS(g - g_exact)/g_loc = %.2e" % (ratio, err))
    assert err <= 0.01


def test_fluidity_second_order(case_dir):
    errs = []
    for ny in (10, 20, 40, 80):
        errs.append(solve_channel(os.path.join(case_dir, str(ny)), ny,
                                  0.5 * H))
    orders = [math.log(errs[i] / errs[i + 1], 2) for i in range(3)]
    print("RMS errors", ["%.3e" % e for e in errs], "orders",
          ["%.2f" % o for o in orders])
    assert abs(orders[-1] - 2) <= 0.2


@pytest.mark.parametrize("wall", ["zeroGradient", "local"])
def test_fluidity_channel_wall_conditions(case_dir, wall):
    err = solve_channel(case_dir, 100, 2.0 * H, wall_fluidity=wall)
    print("wallFluidity %s: RMS(g - g_loc)/g_loc = %.2e" % (wall, err))
    assert err <= 1e-5     # the field file has 5 significant digits
    # the same channel with g = 0 on the walls is far from g_loc: the
    # check above can tell the conditions apart
    zero = solve_channel(os.path.join(case_dir, "zero"), 100, 2.0 * H,
                         wall_fluidity="zero")
    assert zero <= 0.01
    g = read_internal_scalar(os.path.join(case_dir, "zero", "0",
                                          "fluidity.grains"))
    assert np.mean(g) <= 0.5 * local_state()[0]


def test_fluidity_wall_type_must_match_field_file(case_dir):
    """A g file written with g = 0 walls (fixedValue) is refused when
    wallFluidity says zeroGradient: the file would silently win."""
    solve_channel(case_dir, 20, 0.5 * H, wall_fluidity="zero")
    edit(case_dir, "constant/transportProperties", r"wallFluidity\s+zero;",
         "wallFluidity zeroGradient;")
    code, out = run("granularRheometer", case_dir, log="log.again",
                    check=False)
    assert code != 0
    for t in ("wallFluidity", "zeroGradient", "fixedValue", "walls"):
        assert t in out, t
