# SPDX-License-Identifier: GPL-3.0-or-later
"""The structured conical-hopper grid (python/silofoam/conemesh.py).

Checks the outline against the exact hopper, the orifice faces, positive
convex cells, orthogonal square cells on the arcs about the apex, the
lip cell's non-orthogonality against the fan grid's theta, and the msh2
writer's element counts.  No OpenFOAM needed.
"""

import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..",
                                "python"))
from silofoam.conemesh import cone_grid, hopper_msh  # noqa: E402

RO, R, H = 9.375 / 2, 30.0, 200.0


def cells(rows):
    """Corner arrays (nj-1, n, 4, 2) of the quadrilaterals, counter-
    clockwise in (r, y)."""
    P = np.array(rows)
    return np.stack([P[:-1, :-1], P[:-1, 1:], P[1:, 1:], P[1:, :-1]], axis=2)


def corner_sines(q):
    """sin of each corner angle (negative where the cell folds)."""
    u = np.roll(q, -1, axis=2) - q
    v = np.roll(q, 1, axis=2) - q
    cross = u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]
    return cross / (np.linalg.norm(u, axis=-1) * np.linalg.norm(v, axis=-1))


def non_orthogonality(rows):
    """{(j, i, 'row' | 'col'): degrees} of the internal faces: the angle
    between the face normal and the line joining the two cell centres."""
    q = cells(rows)
    C = q.mean(axis=2)
    P = np.array(rows)
    out = {}

    def angle(e, d):
        nrm = np.array([e[1], -e[0]])
        c = abs(nrm @ d) / np.linalg.norm(nrm) / np.linalg.norm(d)
        return math.degrees(math.acos(min(1.0, c)))

    for j in range(C.shape[0]):
        for i in range(C.shape[1] - 1):
            out[j, i, "col"] = angle(P[j + 1, i + 1] - P[j, i + 1],
                                     C[j, i + 1] - C[j, i])
    for j in range(C.shape[0] - 1):
        for i in range(C.shape[1]):
            out[j, i, "row"] = angle(P[j + 1, i + 1] - P[j + 1, i],
                                     C[j + 1, i] - C[j, i])
    return out


@pytest.mark.parametrize("angle", [15, 30, 45, 60])
@pytest.mark.parametrize("n", [4, 20])
def test_outline_is_the_hopper(angle, n):
    rows, m = cone_grid(RO, R, H, angle, n)
    cone = (R - RO) / math.tan(math.radians(angle))
    # the orifice row: y = 0, n equal faces, its edge at R_o
    assert all(y == 0 for _, y in rows[0])
    np.testing.assert_allclose([r for r, _ in rows[0]],
                               np.linspace(0, RO, n + 1), atol=1e-12)
    for row in rows:
        assert row[0][0] == pytest.approx(0, abs=1e-12)      # the axis
    for row in rows[:m + 1]:                                  # cone wall
        r, y = row[-1]
        assert r == pytest.approx(RO + y * math.tan(math.radians(angle)),
                                  abs=1e-9)
    assert rows[m][-1] == pytest.approx((R, cone))
    for row in rows[m:]:                                      # side wall
        assert row[-1][0] == pytest.approx(R, abs=1e-12)
    assert all(y == pytest.approx(H) for _, y in rows[-1])    # the top


@pytest.mark.parametrize("angle", [15, 30, 45, 60])
@pytest.mark.parametrize("n", [4, 8, 20])
def test_cells_convex_and_orthogonal_on_the_arcs(angle, n):
    rows, m = cone_grid(RO, R, H, angle, n)
    q = cells(rows)
    # every corner convex; the least is the lip's 180 - theta or the
    # junction of cone and side wall
    assert corner_sines(q).min() > 0.45
    no = non_orthogonality(rows)
    ramp = int(math.ceil(n / 3.0)) + 1
    arcs = [a for (j, i, _), a in no.items() if ramp <= j < m - 1]
    assert max(arcs) < 1.0          # the spherical grid about the apex
    # square: the cells on the arcs have sides within 5 % of each other
    side = np.linalg.norm(np.roll(q, -1, axis=2) - q, axis=-1)
    arc_cells = side[ramp:m - 1]
    ratio = arc_cells.max(axis=-1) / arc_cells.min(axis=-1)
    assert ratio.max() < 1.05 + 1.5 * math.radians(angle) / n


@pytest.mark.parametrize("angle", [30, 45, 60])
def test_lip_shares_its_skew(angle):
    """The lip corner is 180 - theta degrees: a grid whose rows stay flat
    to the wall (the fan of silomesh's first version) puts all of theta
    into the lip cell's faces; the ramp to the arcs shares it (measured:
    60 degrees, n = 20: 28.3 against 58.7)."""
    n = 20
    rows, m = cone_grid(RO, R, H, angle, n)
    no = non_orthogonality(rows)
    lip = max(a for (j, i, _), a in no.items() if j <= 2)
    assert lip < 0.55 * angle


def test_refusals():
    with pytest.raises(ValueError, match="0 < Ro < R"):
        cone_grid(R, RO, H, 30, 8)
    with pytest.raises(ValueError, match="not below the top"):
        cone_grid(RO, R, 10.0, 30, 8)


def test_msh_counts():
    n = 4
    rows, _ = cone_grid(RO, R, H, 30, n)
    nj = len(rows)
    text = hopper_msh(rows, "")
    lines = text.splitlines()
    nodes = int(lines[lines.index("$Nodes") + 1])
    assert nodes == 2 * nj * (n + 1)
    i = lines.index("$Elements")
    elems = [line.split() for line in lines[i + 2:i + 2 + int(lines[i + 1])]]
    by = {}
    for e in elems:
        by.setdefault((e[1], e[3]), 0)
        by[e[1], e[3]] += 1
    cellsN = (nj - 1) * n
    assert by["5", "7"] == cellsN                      # hexahedra
    assert by["3", "1"] == by["3", "2"] == cellsN      # front, back
    assert by["3", "3"] == by["3", "5"] == n           # outlet, atmosphere
    assert by["3", "4"] == by["3", "6"] == nj - 1      # walls, axis
    assert '2 3 "outlet"' in text and '3 7 "section"' in text
