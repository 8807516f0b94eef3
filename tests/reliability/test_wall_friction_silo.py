# SPDX-License-Identifier: GPL-3.0-or-later
"""Hele-Shaw wall friction on the coarse two-orifice silo: stable at and
beyond the strength where the paper's explicit update became unstable.

The twoOrifice tutorial at the coarse preset (N = 96) runs to t = 5 with
F = 1/15 per d (the paper's F = 1, mu_w = 0.25; docs/units.md) and with an
extreme F = 1 per d (the paper's F = 15).  Each run must finish without the
solution guard stopping it, keep alpha in [0, 1] to 1e-6, close the mass
balance to 1e-6, and flow less than the frictionless silo over t = 2 ... 5,
measured in the same test.  The frictionless coarse silo gives Q_hat ~ 30
over this early window; the extreme F arrests it almost entirely.
"""

import os

import numpy as np
import pytest

from foamcase import read_internal_scalar, run
from silocase import silo_case
from silofoam import flowrate

END = 5.0


def silo(name, F):
    case = silo_case("test_wall_friction_silo", name, preset="coarse",
                     control={"endTime": END, "writeFormat": "ascii"},
                     friction=F)
    run("granularInterFoam", case, log="log.granularInterFoam")
    res, _ = flowrate.analyse(case, ["outletLeft", "outletRight"],
                              t_skip=2.0)
    alpha = read_internal_scalar(os.path.join(case, "%g" % END,
                                              "alpha.grains"))
    return res, alpha


@pytest.fixture(scope="module")
def frictionless():
    return silo("F0", 0.0)


@pytest.mark.parametrize("F", [1 / 15, 1.0], ids=["paperF1", "extremeF15"])
def test_wall_friction_silo_is_stable(frictionless, F):
    res, alpha = silo("F%g" % F, F)
    q0 = frictionless[0]["Q_hat"]
    q = res["Q_hat"]
    print("coarse silo t = 2..5: Q_hat(F = %.4g) = %.3f, frictionless %.3f"
          % (F, q, q0))
    assert np.all(np.isfinite(alpha))
    assert alpha.min() >= -1e-6 and alpha.max() <= 1 + 1e-6
    assert res["mass_balance_rel_error"] < 1e-6
    assert -0.01 * q0 <= q < q0
