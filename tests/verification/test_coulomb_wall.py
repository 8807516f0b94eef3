# SPDX-License-Identifier: GPL-3.0-or-later
"""The coulombWall velocity condition: a layer of grains sliding on an
incline.

A layer of depth h = 10 d on a bed inclined at theta (tan theta = 0.5,
below mu_s = 0.62), periodic along the slope, air above and a no-slip
lid; gravity along the slope as the explicit body force (as
tests/verification/test_bagnold.py), the courant scheme's steps.  The bed
is a coulombWall.  With mu_w < tan theta the bed cannot hold the layer:
it slides with the bed stress at its bound mu_w p, so that the layer's
mean velocity grows at

    a = g (sin theta - mu_w cos theta)

whatever the layer does inside, once its shear profile has settled
(h^2/eta_max = 0.06 here).  With mu_w > tan theta the bed holds the
layer, as noSlip does.

etaMax 1800 and the presets' adjustable step (maxDeltaT 0.01, viscous
number up to 72).  fvSolution has no relaxationFactors: with the tests'
(and tutorials') `equations ".*" 1`, OpenFOAM's relax(1) ties the
tangential velocity of a slipping wall's cells to the previous outer
iterate with the weight of the wall-normal coefficient, eta_w |S_f|/delta,
and the rigid layer gets about half its acceleration in 4 outer
iterations (docs/numerics.md "2026-12-20: OpenFOAM's relax(1) pins slip
walls").

Checks:
* mu_w = 0.3: the mean grain velocity grows at a within 2 % over
  t = 2 ... 4 (a = 0.179 g; measured -0.03 %; at etaMax 180 with the
  pressure of the wall cell instead of the wall face's, +3.2 %), and the
  bed slips: its cell moves at more than half the mean speed (measured
  99 %);
* mu_w = 0.7: the velocities are those of noSlip to 1e-6 (measured
  identical), and below 1.05 times the surface speed of a layer held at
  the bed, sin(theta) h^2/(2 eta_max) (measured 1.0);
* a restart from t = 2 (it reads the value fraction and partialSlip's
  refValue back) ends as the run without it;
* bad entries (mu_w = 0, a misspelt keyword, relaxation 1.5, a nonzero
  refValue) stop the solver with the entry, the value and the allowed
  range named, before anything is written.
"""

import math
import os
import re

import numpy as np
import pytest

from conftest import MEDIUM
from foamcase import read_internal_vector, run
from verification.test_bagnold import make_incline_case

TAN = 0.5
H_GRAIN = 10.0
H_DOMAIN = 12.5
NY = 25
END = 4.0
MAX_DT = 0.01
ETA_MAX = MEDIUM["etaMax"]
COS, SIN = 1 / math.sqrt(1 + TAN ** 2), TAN / math.sqrt(1 + TAN ** 2)


def make_case(path, bed):
    make_incline_case(path, TAN, H_GRAIN, H_DOMAIN, NY, END, END / 2, MAX_DT,
                      bed, "harmonic", "courant")
    # no relax(1): it would tie the sliding bed cells to the previous
    # outer iterate (docs/numerics.md "2026-12-20")
    fv = os.path.join(path, "system", "fvSolution")
    with open(fv) as f:
        text = f.read()
    with open(fv, "w") as f:
        f.write(re.sub(r"(?ms)^relaxationFactors\s*\{.*?^\}\n?", "", text))


def coulomb(mu_w, extra=None):
    bed = {"type": "coulombWall", "mu_w": mu_w, "value": "uniform (0 0 0)"}
    bed.update(extra or {})
    return bed


def grain_velocity(path, t):
    U = read_internal_vector(os.path.join(path, "%g" % t, "U"))
    grains = (np.arange(NY) + 0.5) * H_DOMAIN / NY < H_GRAIN
    return U[grains, 0]


def test_layer_slides_at_the_coulomb_acceleration(case_dir):
    mu_w = 0.3
    make_case(case_dir, coulomb(mu_w))
    run("granularInterFoam", case_dir, log="log.granularInterFoam")
    a = SIN - mu_w * COS
    u2, u4 = grain_velocity(case_dir, 2.0), grain_velocity(case_dir, END)
    rate = (u4.mean() - u2.mean()) / (END - 2.0)
    print("mu_w %g: d(mean u)/dt over t = 2 ... 4 = %.4f, a = %.4f (%+.2f "
          "%%); bed cell %.4f of the mean %.4f at t = 4" % (
              mu_w, rate, a, 100 * (rate / a - 1), u4[0], u4.mean()))
    assert rate == pytest.approx(a, rel=0.02)
    assert u4[0] > 0.5 * u4.mean()


def test_restart_continues_exactly(case_dir):
    """A restart from t = 2 reads back what the condition wrote (its
    value fraction, and partialSlip's zero refValue) and ends at t = 4 as
    the run without the restart."""
    whole = os.path.join(case_dir, "whole")
    restart = os.path.join(case_dir, "restart")
    make_case(whole, coulomb(0.3))
    make_case(restart, coulomb(0.3))
    run("granularInterFoam", whole, log="log.granularInterFoam")
    control = os.path.join(restart, "system", "controlDict")
    with open(control) as f:
        text = f.read()
    with open(control, "w") as f:
        f.write(re.sub(r"(?m)^endTime\s+[^;]+;", "endTime 2;", text))
    run("granularInterFoam", restart, log="log.granularInterFoam.1")
    with open(control, "w") as f:
        f.write(text)
    run("granularInterFoam", restart, log="log.granularInterFoam.2")
    uw, ur = grain_velocity(whole, END), grain_velocity(restart, END)
    print("restart: max |u_whole - u_restart| = %.1e of %.3f"
          % (np.abs(uw - ur).max(), uw.mean()))
    assert np.abs(uw - ur).max() < 1e-9 * uw.mean() + 1e-12


def test_below_the_bound_it_is_noslip(case_dir):
    stuck = os.path.join(case_dir, "coulomb")
    noslip = os.path.join(case_dir, "noSlip")
    make_case(stuck, coulomb(0.7))
    make_case(noslip, {"type": "noSlip"})
    for case in (stuck, noslip):
        run("granularInterFoam", case, log="log.granularInterFoam")
    us, un = grain_velocity(stuck, END), grain_velocity(noslip, END)
    print("mu_w 0.7: max u %.3e, noSlip %.3e, max difference %.1e"
          % (us.max(), un.max(), np.abs(us - un).max()))
    # the bed holds: the layer only shears, sin(theta) h^2 / (2 eta_max)
    # at the surface at most
    creep = SIN * H_GRAIN ** 2 / (2 * ETA_MAX)
    assert un.max() < 1.05 * creep
    assert np.abs(us - un).max() < 1e-6


@pytest.mark.parametrize("entries, texts", [
    ({"mu_w": 0}, ["mu_w", "(0, 1e+15]"]),
    ({"mu": 0.3}, ["mu"]),
    ({"relaxation": 1.5}, ["relaxation", "1.5", "(0, 1]"]),
    ({"refValue": "uniform (1 0 0)"}, ["refValue", "does not move"]),
])
def test_bad_entries_refused(case_dir, entries, texts):
    bed = coulomb(0.3)
    bed.update(entries)
    if "mu" in entries:
        del bed["mu_w"]
        bed["mu_w"] = 0.3
    make_case(case_dir, bed)
    code, out = run("granularInterFoam", case_dir,
                    log="log.granularInterFoam", check=False)
    assert code != 0
    assert "FOAM FATAL IO ERROR" in out
    for t in texts:
        assert t in out, (t, out[-1500:])
    assert not any(re.match(r"^[1-9][\d.]*$", d)
                   for d in os.listdir(case_dir)), "wrote a time folder"
