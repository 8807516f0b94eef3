# SPDX-License-Identifier: GPL-3.0-or-later
"""The 30-degree conical hopper's flow rate follows the time step without
the full time-derivative flux correction, and not with it (cylinders and conical hoppers,
docs/numerics.md "2026-12-20"; at 45 degrees the correction only halves
the dependence, and with 32 cells, where the outer iterations do not
converge, it changes nothing).

Without the correction (ddtFluxCorrection none, as before 2026-12-20) the
face flux smooths the pressure by 1/A, about dt/rho where inertia
dominates the momentum diagonal, and the 30-degree hopper's steady flow
rate (D_s = 60 d, D = 9.375 d, 16 cells across the orifice, etaMaxCap
harmonic, 8 outer iterations, Q_hat over t = 8 ... 16) was 120.63, 91.91,
77.56, 97.26 and 58.80 with the largest step 0.025 ... 0.0015625.  With
the full correction (silomesh's hopper default) the same steps give
123.36, 114.92, 116.17, 118.88 and 121.32.

Those loops (8 outer iterations, the viscosity not relaxed) circle at 30
degrees (docs/numerics.md "2026-12-21"); this test keeps them, as its
references were measured so, and checks the flux correction only.

This test runs that hopper from rest to t = 4 with the largest step
0.0125 and 0.00625, with each correction, and compares Q_hat over
t = 3 ... 4: with full the two steps agree within 2 % (measured 112.86
and 113.68, 0.7 %); with none they differ by more than 8 % (measured
92.14 and 77.68, 16 %), so the test fails if the correction stops
working or if the pair could not tell them apart (162 s with two other
runs on the cores).
"""

import os

from foamcase import run
from silocase import edit
from silofoam import case as silofoam_case, presets
from verification.test_axisymmetric import fill_to, hopper_case


def flow_rate(case, dt, correction, start=3.0, end=4.0):
    """Q_hat over [start, end] of the 30-degree hopper run from rest to
    end with the largest step dt and ddtFluxCorrection correction."""
    from silofoam import flowrate
    hopper_case(case, 30)
    silofoam_case.set_preset(case, "fast")
    silofoam_case.set_entries(case, "fvSolution", {"PIMPLE": {
        "nOuterCorrectors": 8, "ddtFluxCorrection": correction}})
    silofoam_case.set_entries(case, "controlDict", {"maxDeltaT": dt})
    edit(case, "constant/transportProperties", r"(?m)^(\s*etaMax\s+[^;]+;)",
         r"\1\n        etaMaxCap   harmonic;")
    run("/usr/bin/python3 -m silofoam.silomesh . --mesh", case,
        log="log.silomesh")
    assert presets.case_numerics(case)["fvSolution"]["PIMPLE"][
        "ddtFluxCorrection"] == correction
    fill_to(case, end)
    run("granularInterFoam", case, log="log.granularInterFoam")
    res, _ = flowrate.analyse(case, ["outlet"], t_skip=start)
    assert res["mass_balance_rel_error"] < 1e-6
    return res["Q_hat"]


def test_full_flux_correction_takes_out_the_step_at_30_degrees(case_dir):
    q = {(c, dt): flow_rate(os.path.join(case_dir, "%s_%g" % (c, dt)), dt, c)
         for c in ("full", "none") for dt in (0.0125, 0.00625)}
    for c in ("full", "none"):
        print("30-degree hopper, n = 16, ddtFluxCorrection %s: Q_hat over "
              "t = 3 ... 4 = %.2f (dt 0.0125), %.2f (dt 0.00625)"
              % (c, q[c, 0.0125], q[c, 0.00625]))
    full = abs(q["full", 0.00625] / q["full", 0.0125] - 1)
    none = abs(q["none", 0.00625] / q["none", 0.0125] - 1)
    assert full < 0.02
    assert none > 0.08
