# SPDX-License-Identifier: GPL-3.0-or-later
"""A fast subset of the stability map (benchmarks/stability_map.py,
docs/stability.md), run through the map's own set-up on the coarse silo.

Survivors: the extremes of friction (mu_s, dmu) = (1.0, 0.7), nonlocal
A = 2, dilatancy phiG = 1, a 2-cell orifice, etaMax = 1e2 and a fixed time
step of maxDeltaT (0.05: viscous number 55, against the controller's 10),
each to t = 1 from rest.  Each must finish with exit 0, every alpha finite
and in [0, 1] to ALPHA_TOL at the end, and the mass balance closed to
1e-6.  Measured overshoots (2026-12-12): below 1e-7, except etaMax 1e2
(2.9e-6, Delta t 10 times larger) and the fixed step (3.4e-5).

Two fixed steps must instead be stopped by the guard, with a message that
names the field, the cell and its location and the time, and write no time
directory: the absurd Delta t = 5 (|U| beyond 10 free-fall speeds after
step 1; with the fast preset's courant scheme within the first step's
outer iterations) and, on the standard silo, Delta t = 0.05 (viscous
number about 100: the Courant number goes 0.25, 0.48, 4.1, 5.7, then
above 10 at step 13).  The rest of the map (17 cases on the standard silo
to t = 8, about 45 minutes serial) is a benchmark, not a test.
"""

import os
import re

import numpy as np
import pytest

from conftest import WORK, benchmark_module
from silofoam.foamfield import read_internal_scalar

stability_map = benchmark_module("stability_map")

END = 1.0
ALPHA_TOL = {"fixed_dt_0.05": 1e-4}     # default 1e-5


def case_path(name):
    return os.path.join(WORK, "test_stability_subset", name)


@pytest.mark.parametrize("name", ["friction_extreme", "A_2", "phiG_1",
                                  "W_2cells", "etaMax_1e2", "fixed_dt_0.05"])
def test_extreme_runs_stay_bounded(name):
    row = stability_map.run_case(name, "coarse", case=case_path(name),
                                 end=END)
    print(row)
    assert row["exit"] == 0, row.get("message")
    lo, hi = row["alpha_range"]
    tol = ALPHA_TOL.get(name, 1e-5)
    assert lo >= -tol and hi <= 1 + tol
    assert np.isfinite(row["Q_hat"]) and row["Q_hat"] >= -1e-6
    assert row["mass_balance"] < 1e-6
    alpha = read_internal_scalar(os.path.join(case_path(name), "%g" % END,
                                              "alpha.grains"))
    assert np.all(np.isfinite(alpha))


@pytest.mark.parametrize("name,preset,field", [
    ("fixed_dt_5", "coarse", "U"),            # |U| beyond free fall, step 1
    # the courant scheme: within the first step's outer iterations (before
    # the per-iteration check, a floating-point exception in the second)
    ("fixed_dt_5", "fast", "U"),
    ("fixed_dt_0.05", "standard", "phi"),     # Courant number, step 13
])
def test_unstable_fixed_step_is_stopped(name, preset, field):
    case = case_path(name + "_" + preset)
    row = stability_map.run_case(name, preset, case=case)
    print(row)
    assert row["exit"] != 0 and row["class"] == "diverged"
    assert row["steps"] <= 20
    assert re.search(r"field %s: " % field, row["message"])
    assert re.search(r"cell \d+ at \(\S+ \S+ \S+\)", row["message"])
    written = sorted(d for d in os.listdir(case)
                     if re.fullmatch(r"[0-9.e+-]+", d))
    assert written == ["0"], written
