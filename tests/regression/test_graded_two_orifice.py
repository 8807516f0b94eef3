# SPDX-License-Identifier: GPL-3.0-or-later
"""Regression and mass balance on the graded two-orifice silo.

The twoOrifice tutorial at the graded8 preset (8 cells of 1.17 d across
each orifice, graded to 3.125 d in the bulk: 4 704 cells), run to t = 5
from rest.  Checks:
- the orifice edges lie on cell faces: each outlet has 8 faces whose
  extent in x is exactly the orifice [a, b] of the geometry;
- Q_hat over t in [1, 5] within 0.5 % of the reference 36.88, measured
  with this solver and these settings on 2026-12-15.  The window lies in
  the start-up transient (halves 30.1 and 42.4; the preset's steady value,
  t >= 8, is 47.49), so it is a regression value, not a flow rate;
- the grain mass balance closes to 1e-6.
"""

import os

import pytest

from foamcase import run
from silocase import silo_case
from silofoam import flowrate, silodict

Q_REF = 36.88
Q_TOL = 0.005


@pytest.fixture(scope="module")
def graded_silo():
    case = silo_case("test_graded_two_orifice", "case", preset="graded8",
                     control={"endTime": 5, "writeInterval": 5})
    run("granularInterFoam", case, log="log.granularInterFoam")
    res, _ = flowrate.analyse(case, ["outletLeft", "outletRight"],
                              t_skip=1.0)
    return case, res


def test_orifice_edges_on_faces(graded_silo):
    case, _ = graded_silo
    geo = silodict.read_silo_dict(case)
    pts = open(os.path.join(case, "constant", "polyMesh", "boundary")).read()
    for name, a, b in geo.openings:
        i = pts.index(name)
        assert int(pts[i:].split("nFaces")[1].split(";")[0]) == 8
    faces = geo.x_faces()
    for _, a, b in geo.openings:
        inside = [x for x in faces if a - 1e-9 <= x <= b + 1e-9]
        assert len(inside) == 9                  # 8 cells, edges included
        assert inside[0] == pytest.approx(a, abs=1e-9)
        assert inside[-1] == pytest.approx(b, abs=1e-9)


def test_regression_flow_rate(graded_silo):
    q = graded_silo[1]["Q_hat"]
    print("graded two-orifice Q_hat = %.4f (reference %.3f)" % (q, Q_REF))
    assert abs(q - Q_REF) <= Q_TOL * Q_REF


def test_mass_balance(graded_silo):
    assert graded_silo[1]["mass_balance_rel_error"] < 1e-6
