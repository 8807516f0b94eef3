# SPDX-License-Identifier: GPL-3.0-or-later
"""siloConverge: the grid estimate of any case.

Richardson's three-level limit recovers an exact Q0 - c h^p at any level
ratios; levels that are not monotone, or whose differences grow, are
reported as outside the asymptotic range.  On a real (short) case the
tool runs its levels, reuses them when asked again, writes
gridEstimate.json whose numbers follow from the levels' own flow rates,
and siloFlowRate reports it as the case's discretisation error until one
of the case's dictionaries changes."""

import json
import os
import shutil

import pytest

from silofoam import richardson


@pytest.mark.parametrize("p", [0.8, 1.0, 1.85, 2.5])
def test_three_levels_recover_an_exact_limit(p):
    h = [9.375 / 16, 9.375 / 24, 9.375 / 32]
    q = [34.2 - 8.0 * x ** p for x in h]
    est = richardson.estimate(h, q)
    assert est["asymptotic"]
    assert est["order"] == pytest.approx(p, rel=1e-6)
    assert est["Q0"] == pytest.approx(34.2, rel=1e-9)
    lo, hi = est["band"]
    assert lo - 1e-9 <= 34.2 <= hi + 1e-9


@pytest.mark.parametrize("q,why", [
    ([31.09, 31.79, 31.77], "the levels are not monotone"),
    ([31.09, 31.385, 31.769], "the differences do not shrink"),
    ([16.6331, 15.9974, 15.6013], "observed order 0.37 outside [0.5, 4]"),
])
def test_levels_outside_the_asymptotic_range(q, why):
    h = [9.375 / 16, 9.375 / 24, 9.375 / 32]
    if why.startswith("observed"):
        h = [9.375 / 8, 9.375 / 12, 9.375 / 16]
    est = richardson.estimate(h, q)
    assert not est["asymptotic"] and est["order"] is None
    assert why in est["note"], est["note"]
    # the band holds the finest level and its first- and second-order
    # limits, and the levels' spread where they are not monotone
    lo, hi = est["band"]
    assert lo <= q[-1] <= hi
    for p in (1.0, 2.0):
        assert lo - 1e-9 <= richardson.limit(h, q, p) <= hi + 1e-9
    if why == "the levels are not monotone":
        assert lo <= min(q) and hi >= max(q)


def test_two_levels_and_bad_levels():
    est = richardson.estimate([1.0, 0.5], [10.0, 11.0])
    # order 1: 12; order 2: 11 + 1/3; the band also holds the finest level
    assert est["Q0"] == pytest.approx(12.0)
    assert est["band"][0] == pytest.approx(11.0)
    assert est["band"][1] == pytest.approx(12.0)
    with pytest.raises(ValueError):
        richardson.estimate([0.5, 1.0], [11.0, 10.0])  # coarse to fine


def test_silo_converge_on_a_short_case(tmp_path):
    """The single orifice at the fast preset and etaMax 600, t = 0 ... 2,
    levels 8, 12 and 16 cells across the orifice, fit t >= 1: three runs
    (about 15 s),
    reused on a second call; the estimate follows from the levels' flow
    rates; siloFlowRate quotes it, and calls it stale once a dictionary
    changes; a uniform mesh is refused."""
    from conftest import ROOT
    from foamcase import run
    from silofoam import case as silofoam_case, converge, discretisation
    case = str(tmp_path / "silo")
    shutil.copytree(os.path.join(ROOT, "tutorials", "silo",
                                 "singleOrifice"), case)
    silofoam_case.set_preset(case, "fast")
    silofoam_case.set_entries(case, "controlDict", {"endTime": 2})
    from silofoam.sweep import _edit      # a cap no preset was measured at
    _edit(os.path.join(case, "constant", "transportProperties"), "etaMax",
          "600")
    assert discretisation.measured_error(case)["relative"] is None
    cmd = "siloConverge . --levels 8,12,16 --skip 1 --jobs 2"
    _, out = run(cmd, case, log="log.siloConverge")
    assert out.count(" done (") == 3, out
    with open(os.path.join(case, converge.RESULT)) as f:
        est = json.load(f)
    q = []
    for n in (8, 12, 16):
        with open(os.path.join(case, "gridLevels", "n%d" % n,
                               "flowRate.json")) as f:
            fr = json.load(f)
        assert fr["window"][0] == pytest.approx(1.0, abs=0.05)
        q.append(fr["Q_hat"])
    again = richardson.estimate([9.375 / n for n in (8, 12, 16)], q)
    assert est["Q0"] == pytest.approx(again["Q0"], rel=1e-12)
    assert est["note"].startswith(again["note"])
    assert [r["Q_hat"] for r in est["levels"]] == q
    assert est["relative"] == pytest.approx(q[-1] / est["Q0"] - 1)
    # asked again: nothing runs
    _, out = run(cmd, case)
    assert " done (" not in out and "grid limit Q0" in out
    err = discretisation.measured_error(case)
    assert err["relative"] == pytest.approx(est["relative"])
    assert "siloConverge" in discretisation.describe(err)
    # a changed dictionary: the estimate no longer applies
    silofoam_case.set_entries(case, "controlDict", {"endTime": 3})
    err = discretisation.measured_error(case)
    assert err["relative"] is None and "siloConverge CASE" in err["note"]
    # a uniform mesh has no orifice cells to refine
    uniform = str(tmp_path / "uniform")
    shutil.copytree(os.path.join(ROOT, "tutorials", "silo",
                                 "singleOrifice"), uniform)
    silofoam_case.set_preset(uniform, "standard")
    code, out = run("siloConverge .", uniform, check=False)
    assert code == 1 and "this case is uniform (cellsAcross)" in out


def test_levels_on_different_branches_and_unsteady_ones():
    """The nonlocal single orifice from rest at the fast preset
    (2026-12-25): 1.45 (blocked) at 16 cells, 26.6 and 28.1 (flowing, not
    steady) at 24 and 32: no grid series, and said so."""
    from silofoam import converge
    rows = [dict(orificeCells=n, dx=9.375 / n, Q_hat=q, steady=s)
            for n, q, s in ((16, 1.4476, True), (24, 26.6149, False),
                            (32, 28.1266, False))]
    est = converge.level_estimate(rows)
    assert not est["asymptotic"]
    assert "different flow branches (Q_hat 1.45 ... 28.1)" in est["note"]
    assert est["note"].endswith("not steady at n = 24, 32")
    rows = [dict(r, Q_hat=q, steady=True) for r, q in
            zip(rows, (54.2586, 55.7521, 56.4383))]
    est = converge.level_estimate(rows)
    assert est["asymptotic"] and est["note"] == "observed order 1.24"
