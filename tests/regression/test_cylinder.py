# SPDX-License-Identifier: GPL-3.0-or-later
"""The cylindrical silo at the converged8 preset (the fast preset
until 2026-12-15), on its wedge.

The cylinder tutorial (D_s = 150 d, fill 280 d, a circular orifice
D = 9.375 d, 5-degree wedge, graded n = 8, the converged scheme), run to
t = 5 from rest and written each time unit.  Checks:
- Q_hat of the whole cylinder over t in [1, 5] within 0.5 % of the
  reference 126.83, measured with this solver and these settings on
  2026-12-15 (a start-up window: a regression value; the steady flow rate
  of the tutorial, t = 8 ... 16, is 132.14);
- the grain mass balance closes to 1e-6;
- the solver's progress line reports the whole cylinder's Q_hat: the
  wedge's grain volume rate times pi/sin(angle/2), within 1 % over
  t = 4 ... 5 (the same factor as siloFlowRate's);
- siloSnapshot writes its pictures; siloWallLoads and siloOrificeProfile
  (planar fits) refuse the case with its geometry named.
"""

import math
import os

import pytest

from foamcase import run
from silocase import grain_volume_rate, progress_lines, silo_case
from silofoam import flowrate, orifice, silogeometry, snapshot, walls

Q_REF = 126.83
Q_TOL = 0.005


@pytest.fixture(scope="module")
def cylinder():
    case = silo_case("test_cylinder", "case", tutorial="cylinder",
                     control={"endTime": 5, "writeInterval": 1})
    run("granularInterFoam", case, log="log.granularInterFoam")
    res, _ = flowrate.analyse(case, ["outlet"], t_skip=1.0)
    return case, res


def test_regression_flow_rate(cylinder):
    q = cylinder[1]["Q_hat"]
    print("cylinder Q_hat = %.4f (reference %.3f)" % (q, Q_REF))
    assert cylinder[1]["geometry"] == "axisymmetric"
    assert abs(q - Q_REF) <= Q_TOL * Q_REF


def test_mass_balance(cylinder):
    assert cylinder[1]["mass_balance_rel_error"] < 1e-6


def test_progress_line_is_the_whole_cylinder(cylinder):
    case, _ = cylinder
    progress = progress_lines(case, 5)
    assert [round(p[0]) for p in progress] == [1, 2, 3, 4, 5]
    _, _, q, t0, t1 = progress[-1]
    factor = math.pi / math.sin(math.radians(silogeometry.WEDGE_ANGLE / 2))
    assert q == pytest.approx(factor * grain_volume_rate(case, t0, t1),
                              rel=0.01)


def test_outputs(cylinder):
    case, _ = cylinder
    assert snapshot.main([case]) == 0
    for name in ("speed", "inertialNumber", "stagnant"):
        assert os.path.getsize(os.path.join(
            case, "snapshot_%s.png" % name)) > 5000
    for tool in (walls, orifice):
        with pytest.raises(ValueError, match="geometry axisymmetric"):
            tool.analyse(case, skip=3.0)
