# SPDX-License-Identifier: GPL-3.0-or-later
"""The fast preset (courant scheme) on the two-orifice silo, and the
engineer's outputs on that real run.

The twoOrifice tutorial at preset fast (graded n = 16; SIMPLEC with 4
outer iterations, both-sides diffusion between bulk cells, harmonic face
viscosity, the zero transpose traction on walls, no time-derivative flux
correction, dt by maxCo 0.5 up to 0.025, U solved to relTol 0.01 in the
intermediate outer iterations), run to t = 5 from rest and written each
time unit.  Checks:
- Q_hat over t in [1, 5] within 0.5 % of the reference 45.26, measured
  with this solver and these settings on 2026-12-19 on 2026-12-19
  (45.25 with the 2026-12-15 scheme; a start-up window: a regression
  value, not the preset's flow rate, docs/accuracy.md);
- the grain mass balance closes to 1e-6;
- every step logs 4 outer iterations and the progress line reports each
  time unit with the same Q_hat as the grain volume (1 % over t = 4 ... 5);
- siloOrificeProfile: both orifices give the same Janda fit (the silo is
  mirror-symmetric; v0 to 1e-4, nu to a fifth of its standard error)
  and the profile's flux sum alpha v dx, averaged over the written
  times, is within 2 % of the logged outlet flux at the same times;
- siloWallLoads: the side-wall normal stress at the bottom lies between
  0.8 and 1.02 of lithostatic and the fit residual is below 10 %;
- siloSnapshot writes its three PNGs and the .foam file.
"""

import os
import re

import numpy as np
import pytest

from foamcase import run
from silocase import grain_volume_rate, progress_lines, silo_case
from silofoam import flowrate, orifice, snapshot, walls

Q_REF = 45.26
Q_TOL = 0.005


@pytest.fixture(scope="module")
def fast_silo():
    case = silo_case("test_fast_two_orifice", "case", preset="fast",
                     control={"endTime": 5, "writeInterval": 1})
    run("granularInterFoam", case, log="log.granularInterFoam")
    res, _ = flowrate.analyse(case, ["outletLeft", "outletRight"],
                              t_skip=1.0)
    return case, res


def test_regression_flow_rate(fast_silo):
    q = fast_silo[1]["Q_hat"]
    print("fast two-orifice Q_hat = %.4f (reference %.3f)" % (q, Q_REF))
    assert abs(q - Q_REF) <= Q_TOL * Q_REF


def test_mass_balance(fast_silo):
    assert fast_silo[1]["mass_balance_rel_error"] < 1e-6


def test_outer_iterations_and_progress_line(fast_silo):
    case, _ = fast_silo
    log = open(os.path.join(case, "log.granularInterFoam")).read()
    steps = len(re.findall(r"(?m)^Time = ", log))
    outer = re.findall(r"(?m)^Outer iterations: (\d+) of 4", log)
    assert len(outer) == steps and set(outer) == {"4"}
    progress = progress_lines(case, 5)
    assert [round(p[0]) for p in progress] == [1, 2, 3, 4, 5]
    assert all(p[1] == 4 for p in progress)
    # the last interval's Q_hat against the logged grain volume
    _, _, q, t0, t1 = progress[-1]
    assert q == pytest.approx(grain_volume_rate(case, t0, t1), rel=0.01)


def test_orifice_profile(fast_silo):
    case, _ = fast_silo
    res = orifice.analyse(case, skip=3.0)
    left, right = (res["orifices"][k] for k in ("outletLeft", "outletRight"))
    # mirror symmetry, to what the iterative solves leave (2026-12-19,
    # U to relTol 0.01 in the intermediate outer iterations: v0 4e-6
    # apart; the exponent nu, the weakly determined parameter, 2.5e-4
    # apart, 0.02 of its fit's standard error; relTol 0.1 gave 3e-5 and
    # 4e-4)
    assert left["janda"]["v0"] == pytest.approx(right["janda"]["v0"],
                                                rel=1e-4)
    assert abs(left["janda"]["nu"] - right["janda"]["nu"]) \
        <= 0.2 * left["janda"]["nu_stderr"]
    # flux of the averaged profile against the logged outlet fluxes
    flux = 0.0
    for o in (left, right):
        dx = o["width"] / len(o["x"])
        flux += np.sum(np.array(o["alpha"]) * np.array(o["v"])) * dx
    logged = 0.0
    for name in ("outletLeft", "outletRight"):
        s = flowrate.read_series(case, name + "Flux")
        logged += np.mean([np.interp(t, s[:, 0], s[:, 1])
                           for t in res["times"]])
    print("orifice profile flux %.4f, logged %.4f; Janda v0 %.3f nu %.3f"
          % (flux, logged, left["janda"]["v0"], left["janda"]["nu"]))
    assert flux == pytest.approx(logged, rel=0.02)


def test_wall_loads(fast_silo):
    case, _ = fast_silo
    res = walls.analyse(case, skip=3.0)
    bottom = res["sigma_n_over_lithostatic_at_bottom"]
    print("wall loads: bottom/lithostatic %.3f, K mu_w %.3g, residual %.3g"
          % (bottom, res["janssen"]["K_mu_w"],
             res["janssen"]["rms_rel_residual"]))
    assert 0.8 < bottom < 1.02
    assert res["janssen"]["rms_rel_residual"] < 0.1


def test_snapshot(fast_silo):
    case, _ = fast_silo
    assert snapshot.main([case]) == 0
    for name in ("speed", "inertialNumber", "stagnant"):
        assert os.path.getsize(os.path.join(
            case, "snapshot_%s.png" % name)) > 5000
    assert os.path.exists(os.path.join(case, "case.foam"))
