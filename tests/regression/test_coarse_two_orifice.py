# SPDX-License-Identifier: GPL-3.0-or-later
"""Regression and mass balance on a coarse two-orifice silo.

The twoOrifice tutorial at N = 64 (dx = 2.34 d, 4 cells across each
orifice), maxViscousNo 5, run to t = 5 from rest.  At this resolution the
silo sits on the creeping branch (docs/numerics.md), so the number is a
regression value, not a physical flow rate.

Reference: Q_hat = 4.821 over t in [1, 5], measured with this solver and
exactly these settings (maxViscousNo 5) on 2026-12-12, and again after
the alpha tolerance went from 1e-8 to 1e-12 (4.8207).  Tolerance 0.5 %
(it was 2 % until the reference was re-measured).
(With maxViscousNo 1 the same case gives 4.510: the creeping branch moves
7 % with the time step, docs/numerics.md.)  Mass balance: the grain volume plus the time integral of
the logged outlet grain flux equals the initial volume to 1e-6.
"""

import pytest

from foamcase import run
from silocase import silo_case
from silofoam import flowrate

Q_REF = 4.821
Q_TOL = 0.005


@pytest.fixture(scope="module")
def coarse_silo():
    case = silo_case("test_coarse_two_orifice", "case", cells=64,
                     control={"endTime": 5, "writeInterval": 5})
    run("granularInterFoam", case, log="log.granularInterFoam")
    res, _ = flowrate.analyse(case, ["outletLeft", "outletRight"],
                              t_skip=1.0)
    return res


def test_regression_flow_rate(coarse_silo):
    q = coarse_silo["Q_hat"]
    print("coarse two-orifice Q_hat = %.4f (reference %.3f)" % (q, Q_REF))
    assert abs(q - Q_REF) <= Q_TOL * Q_REF


def test_mass_balance(coarse_silo):
    assert coarse_silo["mass_balance_rel_error"] < 1e-6
