# SPDX-License-Identifier: GPL-3.0-or-later
"""nonlocalFluidity with A = 0 is the local mu(I) model, to round-off.

The coarse two-orifice silo (N = 64) runs to t = 1 once with muI and once
with nonlocalFluidity A = 0 (which skips the fluidity solve).  U, p_rgh and
alpha at t = 1, written with 17 digits, must agree to 1e-12 relative (the
measured difference is 0: the same viscosity is computed by the same
code), and the A = 0 run must not solve for the fluidity.
"""

import os

import numpy as np

from foamcase import read_internal_scalar, read_internal_vector, run
from silocase import silo_case


def silo(name, model):
    case = silo_case("test_nonlocal_identity", name, cells=64,
                     control={"endTime": 1, "writeInterval": 1,
                              "writeFormat": "ascii", "writePrecision": 17},
                     model=model, transport={"A": 0})
    _, out = run("granularInterFoam", case, log="log.granularInterFoam")
    return case, out


def test_A_zero_is_muI():
    local, _ = silo("muI", "muI")
    nonlocal_, out = silo("nonlocalA0", "nonlocalFluidity")
    assert "A = 0: local mu(I), no fluidity solve" in out
    assert "Solving for fluidity" not in out
    worst = 0.0
    for name, reader in (("U", read_internal_vector),
                         ("p_rgh", read_internal_scalar),
                         ("alpha.grains", read_internal_scalar)):
        a = reader(os.path.join(local, "1", name))
        b = reader(os.path.join(nonlocal_, "1", name))
        diff = np.max(np.abs(a - b)) / max(np.max(np.abs(a)), 1e-300)
        print("A = 0 vs muI: max relative difference of %s = %.3g"
              % (name, diff))
        worst = max(worst, diff)
    assert worst <= 1e-12
