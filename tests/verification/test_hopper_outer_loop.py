"""The conical hopper's outer loop with the harmonic eta cap (issue M,
docs/numerics.md "Session 17").

With the default cap, eta = min(mu p/|gammaDot|, etaMax), the flow rate of
the 30-degree hopper depends on the number of outer iterations per step,
and not monotonically: at the fast preset's 16 cells across the orifice,
Q_hat over t = 8 ... 16 is 94.70, 150.12 and 95.17 with 4, 8 and 16
(docs/hopper-table.md; not run here).  With etaMaxCap harmonic
(1/eta = |gammaDot|/(mu p) + 1/etaMax, smooth in |gammaDot|) 8 and 16
iterations give the same flow.  This test runs that pair from rest to
t = 8 and compares Q_hat over t = 6 ... 8: within 0.5 % (measured with
the tutorial's dictionaries: 120.84 and 120.83).  It fails if the
harmonic cap is lost, or if the loop stops converging by 8 iterations.
"""

import os

import pytest

from foamcase import run
from silocase import edit
from verification.test_axisymmetric import fill_to, hopper_case


def hopper_flow(case, outer):
    from silofoam import flowrate
    hopper_case(case, 30)
    edit(case, "system/siloDict", r"(?m)^preset\s+[^;]+;",
         "preset fast;\nnOuterCorrectors %d;" % outer)
    edit(case, "constant/transportProperties", r"(?m)^(\s*etaMax\s+[^;]+;)",
         r"\1\n        etaMaxCap   harmonic;")
    run("/usr/bin/python3 -m silofoam.silomesh . --mesh", case,
        log="log.silomesh")
    fill_to(case, 8)
    _, out = run("granularInterFoam", case, log="log.granularInterFoam")
    assert "Outer iterations: %d of %d" % (outer, outer) in out
    res, _ = flowrate.analyse(case, ["outlet"], t_skip=6)
    assert res["mass_balance_rel_error"] < 1e-6
    return res["Q_hat"]


def test_harmonic_cap_outer_loop_converges(case_dir):
    q = {n: hopper_flow(os.path.join(case_dir, "outer%d" % n), n)
         for n in (8, 16)}
    print("harmonic cap, 30-degree hopper, n = 16, Q_hat over t = 6 ... 8: "
          "%.3f (8 outer iterations), %.3f (16)" % (q[8], q[16]))
    assert q[16] == pytest.approx(q[8], rel=0.005)
