# SPDX-License-Identifier: GPL-3.0-or-later
"""Hele-Shaw wall friction on a sliding block of grains.

A fully periodic box of grains (no gravity) at a uniform imposed pressure
p = P_REF (pRefValue) moves with U0 along x.  The only force is the wall
friction F p per unit volume, so the block decelerates at a = F p / rho and
stops at t_stop = U0 rho/(F p):

    u(t) = max(U0 - a t, 0).

The paper's explicit update (Eq. hele-shaw: u -= F p dt u/|u|, set to zero
when the update exceeds the velocity) is integrated here in Python as the
reference of the explicit scheme.

Checks (small time step, t_stop/4000):
* max |u - u_exact| <= 1 % of U0, and the same against the explicit update;
* the stopping time (first |u| < 1e-3 U0) within 1 % of t_stop;
* after it the block stays at rest: 0 <= u <= 1e-6 U0, no reversal.
With a huge time step (t_stop/4) the implicit sink still never reverses
the flow: u is non-negative and non-increasing and is at rest (< 1e-3 U0)
by 2 t_stop (the lagged 1/|u| makes the implicit block stop late when
a dt is not small against u: measured 0.27 U0 left at t_stop, 3e-4 U0 at
2 t_stop).
Both run with the viscous-limit scheme's coupling (PISO) and with the
courant scheme's (SIMPLEC, 4 outer iterations, etc/caseDicts/schemes), whose
outer iterations re-evaluate the lagged 1/|u|: measured, the error at
t_stop/4000 falls from 1.6e-3 to 7.5e-5 U0, and at t_stop/4 the block
has 1e-4 U0 left at 1.25 t_stop, against 0.14 U0 with PISO.
With one PISO step per deltaT the solver warns that a Hele-Shaw flow
rate then depends on the time scheme; with the outer iterations it does
not.
"""

import glob
import os

import numpy as np
import pytest

from foamcase import block_box, run, write_dict, write_field
from solvercase import control, write_common
from verification.test_bagnold import COURANT_SCHEMES, COURANT_PIMPLE

F = 0.5
P_REF = 100.0
RHO = 1.0
U0 = 1.0
A = F * P_REF / RHO
T_STOP = U0 * RHO / (F * P_REF)


def make_block(path, dt, end, friction=None, scheme="viscousLimit"):
    patches = {
        "left": ("cyclic", ["xmin"], {"neighbourPatch": "right"}),
        "right": ("cyclic", ["xmax"], {"neighbourPatch": "left"}),
        "bottom": ("cyclic", ["ymin"], {"neighbourPatch": "top"}),
        "top": ("cyclic", ["ymax"], {"neighbourPatch": "bottom"}),
        "frontAndBack": ("empty", ["zmin", "zmax"], {}),
    }
    write_dict(os.path.join(path, "system", "blockMeshDict"),
               block_box(2, 2, 1, 2.0, 2.0, 1.0, patches))
    ctrl = control(end, dt, end, dt, adjust=False)
    ctrl["functions"] = (
        "{ Uavg { type volFieldValue; libs (\"libfieldFunctionObjects.so\");"
        " fields (U); operation volAverage; regionType all; writeFields "
        "false; log false; writeControl timeStep; writeInterval 1; } }")
    write_dict(os.path.join(path, "system", "controlDict"), ctrl)
    granular = {"wallFriction": friction or {"type": "HeleShaw", "F": F}}
    pimple = {"pRefPoint": "(0.5 0.5 0.5)", "pRefValue": P_REF}
    fv_schemes = None
    if scheme == "courant":
        fv_schemes = COURANT_SCHEMES
        pimple.update(COURANT_PIMPLE)
    write_common(path, (0.0, 0.0, 0.0), granular=granular,
                 pimple_extra=pimple, fv_schemes=fv_schemes)
    bc = {n: {"type": "cyclic"} for n in ("left", "right", "bottom", "top")}
    bc["frontAndBack"] = {"type": "empty"}
    write_field(os.path.join(path, "0", "U"), "volVectorField",
                "[0 1 -1 0 0 0 0]", "uniform (%r 0 0)" % U0, bc)
    write_field(os.path.join(path, "0", "p_rgh"), "volScalarField",
                "[1 -1 -2 0 0 0 0]", "uniform %r" % P_REF, bc)
    write_field(os.path.join(path, "0", "alpha.grains"), "volScalarField",
                "[0 0 0 0 0 0 0]", "uniform 1", bc)
    run("blockMesh", path, log="log.blockMesh")


def velocity_history(path):
    f = glob.glob(os.path.join(path, "postProcessing", "Uavg", "*",
                               "volFieldValue.dat"))[0]
    rows = []
    for line in open(f):
        if line.startswith("#") or not line.strip():
            continue
        t, rest = line.split(None, 1)
        rows.append([float(t)] + [float(x) for x in
                                  rest.replace("(", " ").replace(")", " ")
                                  .split()])
    a = np.array(rows)
    return a[:, 0], a[:, 1], a[:, 2]


def explicit_update(dt, n):
    """The paper's explicit Hele-Shaw update, u after each of n steps."""
    u, out = U0, []
    for _ in range(n):
        du = F * P_REF / RHO * dt
        u = 0.0 if du >= abs(u) else u - du * np.sign(u)
        out.append(u)
    return np.array(out)


@pytest.mark.parametrize("scheme", ["viscousLimit", "courant"])
def test_sliding_block_stops_linearly(case_dir, scheme):
    dt = T_STOP / 4000
    make_block(case_dir, dt, 1.5 * T_STOP, scheme=scheme)
    run("granularInterFoam", case_dir, log="log.granularInterFoam")
    t, ux, uy = velocity_history(case_dir)
    exact = np.clip(U0 - A * t, 0, None)
    err = np.max(np.abs(ux - exact)) / U0
    expl = explicit_update(dt, len(t))
    err_expl = np.max(np.abs(ux - expl)) / U0
    t_stop = t[np.argmax(np.abs(ux) < 1e-3 * U0)]
    after = ux[t > 1.05 * T_STOP]
    print("sliding block: max|u - u_exact|/U0 = %.2e, vs explicit %.2e, "
          "t_stop = %.6g (exact %.6g, error %.3f %%), max|u| after %.2e"
          % (err, err_expl, t_stop, T_STOP,
             100 * abs(t_stop - T_STOP) / T_STOP, np.abs(after).max()))
    assert err <= 0.01
    assert err_expl <= 0.01
    assert abs(t_stop - T_STOP) <= 0.01 * T_STOP
    assert after.min() >= 0 and after.max() <= 1e-6 * U0
    assert np.abs(uy).max() <= 1e-9
    # one PISO step per deltaT with the sink: the solver warns
    # (docs/numerics.md "2026-12-20"); converged steps: it does not
    log = open(os.path.join(case_dir, "log.granularInterFoam")).read()
    warned = "Hele-Shaw wall friction with PIMPLE nOuterCorrectors 1" in log
    assert warned == (scheme == "viscousLimit"), log[-3000:]


@pytest.mark.parametrize("scheme", ["viscousLimit", "courant"])
def test_huge_time_step_never_reverses(case_dir, scheme):
    dt = T_STOP / 4
    make_block(case_dir, dt, 3 * T_STOP, scheme=scheme)
    run("granularInterFoam", case_dir, log="log.granularInterFoam")
    t, ux, _ = velocity_history(case_dir)
    print("dt = t_stop/4: u =", " ".join("%.3g" % u for u in ux))
    assert ux.min() >= 0
    assert np.all(np.diff(ux) <= 1e-12)
    assert np.all(ux[t >= 2 * T_STOP - 1e-12] < 1e-3 * U0)
