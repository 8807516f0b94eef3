# SPDX-License-Identifier: GPL-3.0-or-later
"""benchmarks/paper_figures.py with a resolution pair: the error bars and
the tables from synthetic sweep results (nothing is run)."""

import json
import os

import pytest

from conftest import benchmark_module

figs = benchmark_module("paper_figures")


@pytest.fixture(autouse=True)
def own_results(tmp_path, monkeypatch):
    """Each test keeps its cases in its own results file, not in the
    committed benchmarks/results/paper_figures.json."""
    monkeypatch.setattr(figs, "RESULTS", str(tmp_path / "results.json"))
    monkeypatch.setattr(figs, "KINEMATIC_RESULTS",
                        str(tmp_path / "kinematic.json"))


def test_error_bar_is_first_order_richardson():
    # Q = Q0 - c/n exactly: the step from n = 40 to the limit is c/40
    q0, c = 62.0, 40.0
    step = figs.error_bar(q0 - c / 40, q0 - c / 16, 40, 16)
    assert step == pytest.approx(c / 40, rel=1e-12)
    with pytest.raises(ValueError, match="must exceed"):
        figs.error_bar(1.0, 2.0, 16, 40)


def test_orifice_cells_of_the_presets():
    assert figs.orifice_cells("accurate") == 40
    assert figs.orifice_cells("fast") == 16
    assert figs.orifice_cells("standard") == pytest.approx(8.0)


def _write(top, preset, folder, key, values, window=None, moving=()):
    """Synthetic flowRate.json files, fitted over the curve's window unless
    told otherwise, steady but for the values in moving."""
    window = window or figs.WINDOWS[folder]
    for v, q in values.items():
        case = os.path.join(top, preset, folder, "%s_%g" % (key, v))
        os.makedirs(case)
        with open(os.path.join(case, "flowRate.json"), "w") as f:
            json.dump({"Q_hat": q, "window": list(window),
                       "steady": v not in moving}, f)


def test_curve_windows():
    assert figs.WINDOWS["dip_medium"] == (8.0, 16.0)
    assert figs.WINDOWS["dip_medium_A0.5_flowing6"] == (10.0, 16.0)
    # wall friction starts up slowly at large L: run to 40, fit from 32
    assert figs.WINDOWS["dip_medium_F0.0333"] == (32.0, 40.0)
    assert figs.WINDOWS["dip_medium_t40"] == (32.0, 40.0)
    # F = 1/15 at fill 70 d: its interior is steady from t ~ 10, its ends
    # from t ~ 18, and L = 0 drains after t ~ 26
    F15 = "dip_medium_F0.0667_fill70_flowing6"
    assert "--fill-height 70 --flowing-start 6" in " ".join(
        figs.sweeps([F15])[F15])
    assert figs.WINDOWS[F15] == (18.0, 26.0)
    # the single orifice with friction: filled to 70 d, a flowing start
    for folder in ("beverloo_F0.0333_fill70_flowing6",
                   "beverloo_F0.0333_A0.5_fill70_flowing6"):
        assert "--fill-height 70 --flowing-start 6" in " ".join(
            figs.sweeps([folder])[folder])
        assert figs.WINDOWS[folder] == (10.0, 16.0)
    # and the curves they are compared with, over the same window
    assert figs.WINDOWS["beverloo_fill70"] == (10.0, 16.0)
    assert figs.WINDOWS["beverloo_A0.5_fill70_flowing6"] == (10.0, 16.0)


def test_a_case_fitted_over_another_window_is_refused(tmp_path,
                                                      monkeypatch):
    monkeypatch.setattr(figs, "SWEEPS", str(tmp_path))
    _write(str(tmp_path), "accurate", "dip_medium_F0.0333", "separation",
           {0.0: 98.0}, window=(8.0, 16.0))
    with pytest.raises(SystemExit) as err:
        figs.points(["dip_medium_F0.0333"], "accurate")
    assert ("fitted over t = 8 ... 16, but its curve asks for t = 32 ... 40"
            in str(err.value))
    # within a time step of the asked window it is accepted
    _write(str(tmp_path), "fast", "dip_medium_F0.0333", "separation",
           {0.0: 97.0}, window=(32.01, 40.0))
    assert figs.points(["dip_medium_F0.0333"], "fast") == {0.0: 97.0}


def test_pair_tables_carry_the_steps(tmp_path, monkeypatch):
    monkeypatch.setattr(figs, "SWEEPS", str(tmp_path))
    _write(str(tmp_path), "accurate", "dip_medium", "separation",
           {0.0: 100.0, 18.75: 61.34}, moving=(0.0,))
    _write(str(tmp_path), "fast", "dip_medium", "separation",
           {0.0: 97.0, 18.75: 59.87})
    spec = figs.FIGURES["dip_friction"]
    md = figs.figure("dip_friction", spec, str(tmp_path), "accurate", "fast")
    row = [l for l in md if l.startswith("| medium |")][0]
    # (61.34 - 59.87) / (40/16 - 1) = 0.98; (100 - 97) / 1.5 = 2.00; the
    # case at L = 0 is not steady, so it is marked
    assert "| 100.00 +2.00 † | 61.34 +0.98 |" in row, row
    assert any(l.startswith("† not steady") for l in md)
    # at a preset the missing curve is run by --run at the preset and pair
    assert any(l.startswith(
        "Missing: `benchmarks/paper_figures.py --preset accurate "
        "--pair fast --run --only dip_low`; ") for l in md), md
    assert not any(l.startswith("Not yet run") for l in md)
    assert os.path.exists(str(tmp_path / "dip_friction.png"))
    # a figure without any sweep lists their commands
    md = figs.figure("beverloo", figs.FIGURES["beverloo"], str(tmp_path),
                     "accurate", "fast")
    assert md[2] == "No sweeps yet: `benchmarks/paper_figures.py --preset " \
        "accurate --pair fast --run --only beverloo`", md
    # at the standard preset: the sweep's own command
    md = figs.figure("beverloo", figs.FIGURES["beverloo"], str(tmp_path))
    assert md[2] == "No sweeps yet: `python3 -m silofoam.sweep beverloo`", md


def test_a_curve_with_some_points_lists_the_others(tmp_path, monkeypatch):
    monkeypatch.setattr(figs, "SWEEPS", str(tmp_path))
    _write(str(tmp_path), "accurate", "dip_medium", "separation",
           {0.0: 91.0, 9.375: 59.0, 18.75: 61.0})
    _write(str(tmp_path), "accurate", "dip_low", "separation",
           {9.375: 67.0})
    md = figs.figure("dip_friction", figs.FIGURES["dip_friction"],
                     str(tmp_path), "accurate")
    gap = [l for l in md if l.startswith("Not yet run: ")]
    assert gap == ["Not yet run: low at L/d = 0, 18.75 "
                   "(`benchmarks/paper_figures.py --preset accurate --run "
                   "--only dip_low --values 0,18.75`)"], gap


def test_figures_list_their_curves_windows(tmp_path, monkeypatch):
    """A figure whose curves are not all fitted over t = 8 ... 16 names
    each curve's window; one fitted over the default does not."""
    monkeypatch.setattr(figs, "SWEEPS", str(tmp_path))
    _write(str(tmp_path), "accurate", "dip_medium_t40", "separation",
           {0.0: 92.0, 9.375: 59.0})
    md = figs.figure("dip_wall_friction", figs.FIGURES["dip_wall_friction"],
                     str(tmp_path), "accurate")
    assert "Q̂ fitted over: F = 0 t = 32 … 40; F = 1/30 (paper 0.5) " \
        "t = 32 … 40; F = 1/15 (paper 1), flowing start, fill 70 d " \
        "t = 18 … 26." in md, md
    _write(str(tmp_path), "accurate", "beverloo", "orificeWidth",
           {9.375: 32.0})
    md = figs.figure("beverloo", figs.FIGURES["beverloo"], str(tmp_path),
                     "accurate")
    assert not any(l.startswith("Q̂ fitted over") for l in md), md


def test_pair_beverloo_fit_at_the_limits(tmp_path, monkeypatch):
    monkeypatch.setattr(figs, "SWEEPS", str(tmp_path))
    W = (7.03125, 9.375, 14.0625, 18.75)
    # accurate exactly on C (W - 0.5)^1.5 and fast 1.5 steps below it, so
    # the limits lie on C (W - 0.5)^1.5 + step: the fit moves k down
    acc = {w: 1.14 * (w - 0.5) ** 1.5 for w in W}
    fast = {w: q - 1.5 * 0.02 * q for w, q in acc.items()}
    _write(str(tmp_path), "accurate", "beverloo", "orificeWidth", acc)
    _write(str(tmp_path), "fast", "beverloo", "orificeWidth", fast)
    md = figs.figure("beverloo", figs.FIGURES["beverloo"], str(tmp_path),
                     "accurate", "fast")
    row = [l for l in md if l.startswith("| mu(I), medium friction |")][0]
    assert "C = 1.140 ± 0.000, k = 0.50 ± 0.00" in row, row
    # limits 1.02 x accurate: C 2 % larger, k unchanged
    assert "at the limits C = 1.163, k = 0.50" in row, row


def test_run_refuses_an_unknown_sweep():
    with pytest.raises(SystemExit) as err:
        figs.main(["--preset", "accurate", "--run", "--only", "nosuch"])
    assert "--only nosuch: no such sweep" in str(err.value)


def test_comparison_measures_what_it_has(tmp_path, monkeypatch):
    """Claims with sweeps at the preset are measured (with the pair's
    limits); the others fall back to the standard-preset text, marked."""
    monkeypatch.setattr(figs, "SWEEPS", str(tmp_path))
    acc = {0.0: 100.0, 4.6875: 55.0, 18.75: 61.0, 42.1875: 62.0}
    fast = {v: q - 1.5 for v, q in acc.items()}   # every step +1.0
    _write(str(tmp_path), "accurate", "dip_medium", "separation", acc)
    _write(str(tmp_path), "fast", "dip_medium", "separation", fast)
    _write(str(tmp_path), "accurate", "dip_low", "separation",
           {0.0: 100.0, 4.6875: 70.0, 18.75: 64.5, 42.1875: 65.0})
    path = str(tmp_path / "paper-comparison.md")
    lines = figs.comparison("accurate", "fast", path)
    assert open(path).read().splitlines() == lines
    dip = [l for l in lines if l.startswith("| The dip appears")][0]
    # low: a minimum 0.8 % below Q(42.19), less than DIP_DEPTH, so no
    # dip (as the paper says); medium: 55/62, a dip
    assert figs.DIP_DEPTH == 0.02
    assert "low: min Q̂(L)/Q̂(42.1875) = 0.992 at L = 18.75 d" in dip, dip
    assert "medium: min Q̂(L)/Q̂(42.1875) = 0.887 at L = 4.6875 d " \
        "(0.889 at the limits)" in dip, dip
    assert "| agree (2 of 3 frictions at this preset) |" in dip, dip
    # high friction's flowing start joins the row where it was measured;
    # from rest falls back to the standard text, and still counts as
    # not measured here; a flowing start without a dip disagrees
    _write(str(tmp_path), "accurate", "dip_high_flowing6", "separation",
           {0.0: 100.0, 4.6875: 61.0, 18.75: 61.5, 42.1875: 62.0})
    dip = [l for l in figs.comparison("accurate", "fast", path)
           if l.startswith("| The dip appears")][0]
    assert "; high, flowing start: min Q̂(L)/Q̂(42.1875) = 0.984 at " \
        "L = 4.6875 d;" in dip, dip
    assert "*standard: high creeps from rest" in dip, dip
    assert "| disagree (2 of 3 frictions at this preset) |" in dip, dip
    large = [l for l in lines if l.startswith("| The normalised")][0]
    assert "accurate: Q̂(42.1875)/Q̂(0) = 0.620 (0.624 at the limits)" \
        in large, large
    assert "| disagree |" in large
    bev = [l for l in lines if l.startswith("| Beverloo k")][0]
    assert "*standard: k = 1.85" in bev, bev


def test_extension_claims_measured(tmp_path, monkeypatch):
    """Rows 3-5 (wall friction, dilatancy, nonlocal) from synthetic sweeps
    with known ratios: each verdict follows the numbers, and flips when
    they do."""
    monkeypatch.setattr(figs, "SWEEPS", str(tmp_path))
    top = str(tmp_path)
    base = {0.0: 100.0, 4.6875: 60.0, 9.375: 58.0, 42.1875: 64.0}
    _write(top, "accurate", "dip_medium", "separation", base)
    # wall friction is compared with the base over its own window
    _write(top, "accurate", "dip_medium_t40", "separation", base)
    # F: a deeper dip (50/58 < 58/64) and the same large-L ratio
    _write(top, "accurate", "dip_medium_F0.0333", "separation",
           {0.0: 80.0, 4.6875: 44.0, 9.375: 45.0, 42.1875: 51.2})
    # phi_g: -20 % at 9.375, -10 % at 42.19 (outside "about")
    _write(top, "accurate", "dip_medium_phiG0.2", "separation",
           {9.375: 46.4, 42.1875: 57.6})
    # A = 0.5: about half at every L (-45.9 ... -50 %), a shallower dip
    # (0.98 against 0.906)
    _write(top, "accurate", "dip_medium_A0.5_flowing6", "separation",
           {4.6875: 31.36, 9.375: 31.36, 42.1875: 32.0})
    # A = 1: a deeper dip (18/24); A = 0.25 lacks a point, so it is left out
    _write(top, "accurate", "dip_medium_A1_flowing6", "separation",
           {4.6875: 20.0, 9.375: 18.0, 42.1875: 24.0}, moving=(42.1875,))
    _write(top, "accurate", "dip_medium_A0.25_flowing6", "separation",
           {9.375: 40.0, 42.1875: 44.0})
    got = figs.claim_wall_friction("accurate", None)
    assert "F = 1/30: min Q̂(L)/Q̂(42.1875) = 0.859 at L = 4.6875 d, " \
        "against 0.906 at 9.375 d without" in got[0], got[0]
    assert "Q̂(42.1875)/Q̂(0) = 0.640 against 0.640" in got[0]
    assert "F = 1/30 against F = 0: −20.0 % at L = 0 d, −26.7 % at " \
        "L = 4.6875 d, −22.4 % at L = 9.375 d, −20.0 % at L = 42.1875 d" \
        in got[0], got[0]
    assert got[1] == "agree"
    text, verdict, _ = figs.claim_dilatancy("accurate", None)
    assert text == ("φ_g = 0.2 against φ_g = 0: −20.0 % at L = 9.375 d, "
                    "−10.0 % at L = 42.1875 d"), text
    assert verdict == "disagree"
    text, verdict, _ = figs.claim_nonlocal("accurate", None)
    assert "−47.7 % at L = 4.6875 d" in text and "−50.0 % at L = 42.1875 d" \
        in text, text
    assert "min Q̂(L)/Q̂(42.1875) over L = 4.6875, 9.375 d: 0.980 against " \
        "0.906 for μ(I)" in text, text
    assert text.endswith("; the same along A: 0 0.906, 0.5 0.980, "
                         "1 0.750 (not steady: A = 1 at L = 42.1875 d)"), \
        text
    assert verdict == "agree on the factor, agree on the dip (shallower)"
    # F with a shallower dip and a different large-L value: both disagree
    import shutil
    shutil.rmtree(os.path.join(top, "accurate", "dip_medium_F0.0333"))
    _write(top, "accurate", "dip_medium_F0.0333", "separation",
           {0.0: 50.0, 4.6875: 62.0, 9.375: 63.0, 42.1875: 64.0})
    assert figs.claim_wall_friction("accurate", None)[1] == \
        "disagree on the dip, disagree on the large-L value"
    lines = figs.comparison("accurate", None, str(tmp_path / "c.md"))
    row = [l for l in lines if l.startswith("| Dilatancy")][0]
    assert "| accurate: φ_g = 0.2 against φ_g = 0: −20.0 %" in row, row


def test_dilatancy_along_phi_g(tmp_path, monkeypatch):
    """With L = 0 in the curves, the dilatancy row adds the paper's two
    claims along φ_g over the separations the φ_g's share: a dip at every
    φ_g, and Q̂(L)/Q̂(0) dipping deeper as φ_g grows. A φ_g without L = 0
    is left out; each verdict turns with its numbers."""
    import shutil
    monkeypatch.setattr(figs, "SWEEPS", str(tmp_path))
    top = str(tmp_path)
    _write(top, "accurate", "dip_medium", "separation",
           {0.0: 100.0, 4.6875: 60.0, 9.375: 58.0, 42.1875: 64.0})
    # 0.2: -20 % at L = 0, -10 % … -10.3 % elsewhere; dip 52/57.6 = 0.903,
    # normalised 52/80 = 0.650
    _write(top, "accurate", "dip_medium_phiG0.2", "separation",
           {0.0: 80.0, 4.6875: 54.0, 9.375: 52.0, 42.1875: 57.6},
           moving=(4.6875,))
    # 0.4: normalised 40/60 = 0.667, shallower than 0.2's
    _write(top, "accurate", "dip_medium_phiG0.4", "separation",
           {0.0: 60.0, 4.6875: 41.0, 9.375: 40.0, 42.1875: 45.0})
    # 0.1 has no L = 0: left out
    _write(top, "accurate", "dip_medium_phiG0.1", "separation",
           {4.6875: 59.0, 9.375: 57.0, 42.1875: 63.0})
    text, verdict, _ = figs.claim_dilatancy("accurate", None)
    assert text.startswith("φ_g = 0.2 against φ_g = 0: −20.0 % at L = 0 d, "
                           "−10.0 % at L = 4.6875 d"), text
    assert "; over L = 0, 4.6875, 9.375, 42.1875 d: against φ_g = 0 " \
        "0.2 −20.0 … −10.0 %, 0.4 −40.0 … −29.7 %; min Q̂(L)/Q̂(42.1875) " \
        "along φ_g: 0 0.906 at 9.375 d, 0.2 0.903 at 9.375 d, 0.4 0.889 " \
        "at 9.375 d; min Q̂(L)/Q̂(0): 0 0.580, 0.2 0.650, 0.4 0.667 " \
        "(not steady: φ_g = 0.2 at L = 4.6875 d)" in text, text
    assert verdict == "disagree on the factor, agree on the dip (at every " \
        "φ_g), disagree on the normalised dip (not deeper at each step)"

    def rewrite(phi, qs):
        shutil.rmtree(os.path.join(top, "accurate", "dip_medium_phiG" + phi))
        _write(top, "accurate", "dip_medium_phiG" + phi, "separation", qs)
    # deeper at each step: normalised 0.55 at 0.2, 0.50 at 0.4
    rewrite("0.2", {0.0: 100.0, 4.6875: 58.0, 9.375: 55.0, 42.1875: 62.0})
    rewrite("0.4", {0.0: 100.0, 4.6875: 52.0, 9.375: 50.0, 42.1875: 60.0})
    text, verdict, _ = figs.claim_dilatancy("accurate", None)
    assert "min Q̂(L)/Q̂(0): 0 0.580, 0.2 0.550, 0.4 0.500" in text, text
    assert "not steady" not in text
    assert verdict == "disagree on the factor, agree on the dip (at every " \
        "φ_g), agree on the normalised dip (deeper as φ_g grows)"
    # no dip at 0.4: its minimum 61/61.5 is within DIP_DEPTH of Q̂(42.19)
    rewrite("0.4", {0.0: 100.0, 4.6875: 62.0, 9.375: 61.0, 42.1875: 61.5})
    text, verdict, _ = figs.claim_dilatancy("accurate", None)
    assert "0.4 0.992 at 9.375 d;" in text, text
    assert verdict == "disagree on the factor, disagree on the dip (none " \
        "at φ_g = 0.4), disagree on the normalised dip (not deeper at " \
        "each step)"


def test_wall_friction_claim_along_F(tmp_path, monkeypatch):
    """The second wall-friction curve (F = 1/15, fewer separations) is
    compared with F = 0 and F = 1/30 over the separations it has; the
    verdict needs the dip to deepen at each step of F."""
    import shutil
    monkeypatch.setattr(figs, "SWEEPS", str(tmp_path))
    top = str(tmp_path)
    _write(top, "accurate", "dip_medium_t40", "separation",
           {0.0: 100.0, 4.6875: 60.0, 9.375: 58.0, 18.75: 61.0,
            42.1875: 64.0})
    _write(top, "accurate", "dip_medium_F0.0333", "separation",
           {0.0: 110.0, 4.6875: 62.0, 9.375: 60.0, 18.75: 64.0,
            42.1875: 70.0})
    # over 9.375 and 18.75: 0.906 (F = 0), 0.857 (1/30), 0.800 (1/15)
    _write(top, "accurate", "dip_medium_F0.0667_fill70_flowing6",
           "separation",
           {0.0: 120.0, 9.375: 60.0, 18.75: 66.0, 42.1875: 75.0},
           moving=(42.1875,))
    text, verdict, _ = figs.claim_wall_friction("accurate", None)
    # a point whose window's halves disagree is named
    assert "0.625 against 0.640 (not steady at L = 42.1875 d); F = 1/30 " \
        "against" in text, text
    assert text.count("not steady") == 1, text
    assert "F = 1/30: min Q̂(L)/Q̂(42.1875) = 0.857 at L = 9.375 d, " \
        "against 0.906 at 9.375 d without;" in text, text
    assert "F = 1/15: min Q̂(L)/Q̂(42.1875) over L = 0, 9.375, 18.75, " \
        "42.1875 d = 0.800 at L = 9.375 d, against 0.906 at 9.375 d " \
        "without and 0.857 at 9.375 d with F = 1/30; Q̂(42.1875)/Q̂(0) = " \
        "0.625 against 0.640" in text, text
    assert "F = 1/15 against F = 0: +20.0 % at L = 0 d, +3.4 % at " \
        "L = 9.375 d, +8.2 % at L = 18.75 d, +17.2 % at L = 42.1875 d" \
        in text, text
    assert verdict == "agree"
    # F = 1/15 deeper than F = 0 but shallower than F = 1/30: disagree
    shutil.rmtree(os.path.join(top, "accurate",
                               "dip_medium_F0.0667_fill70_flowing6"))
    _write(top, "accurate", "dip_medium_F0.0667_fill70_flowing6",
           "separation",
           {0.0: 120.0, 9.375: 66.0, 18.75: 68.0, 42.1875: 75.0})
    assert figs.claim_wall_friction("accurate", None)[1] == \
        "disagree on the dip, agree on the large-L value"


def test_beverloo_extensions_claim(tmp_path, monkeypatch):
    """Fig. beverloo_additions's row: each extension against μ(I), the
    combined ones against nonlocal alone, their k, and the paper's four
    statements, each verdict turning with its numbers."""
    import shutil
    monkeypatch.setattr(figs, "SWEEPS", str(tmp_path))
    top = str(tmp_path)
    W = (4.6875, 9.375, 14.0625, 18.75)

    def curve(folder, q, moving=()):
        shutil.rmtree(os.path.join(top, "accurate", folder),
                      ignore_errors=True)
        _write(top, "accurate", folder, "orificeWidth",
               {w: q(w) for w in W}, moving=moving)

    def mu(w):
        return 1.15 * (w - 0.2) ** 1.5

    def nonlocal_(w):
        return 0.9 * mu(w)
    curve("beverloo", mu)
    assert figs.claim_beverloo_extensions("accurate", None) is None
    # the wall-friction curves' bases, at their fill of 70 d: without
    # friction the same here
    curve("beverloo_fill70", mu)
    curve("beverloo_A0.5_fill70_flowing6", nonlocal_)
    curve("beverloo_A0.5_flowing6", nonlocal_)
    curve("beverloo_phiG0.2", lambda w: 0.95 * mu(w), moving=(18.75,))
    # friction: k = -0.5 d, +8.1 % at the narrowest W, -8.1 % at the widest
    curve("beverloo_F0.0333_fill70_flowing6", lambda w: (w + 0.5) ** 1.5)
    curve("beverloo_phiG0.2_A0.5_flowing6", lambda w: 0.97 * nonlocal_(w))
    curve("beverloo_F0.0333_A0.5_fill70_flowing6",
          lambda w: 0.99 * nonlocal_(w))
    text, verdict, _ = figs.claim_beverloo_extensions("accurate", None)
    assert text.startswith(
        "against μ(I) (with nonlocal: against nonlocal alone; with wall "
        "friction: without it at the same fill) at W = 4.6875, 9.375, "
        "14.0625, 18.75 d: nonlocal −10.0 … −10.0 %; dilatancy −5.0 … "
        "−5.0 %; wall friction −8.1 … +8.1 %; "), text
    assert "; k = μ(I) 0.20 d, μ(I) filled to 70 d 0.20 d, nonlocal filled " \
        "to 70 d 0.20 d, nonlocal 0.20 d, dilatancy 0.20 d, wall friction " \
        "−0.50 d," in text, text
    assert text.endswith("(not steady: dilatancy at W = 18.75 d)"), text
    F = figs._relative(["beverloo_F0.0333_fill70_flowing6"],
                       ["beverloo_fill70"], "accurate", None)
    mean_F = sum(r for r, _ in F.values()) / len(F) - 1
    assert verdict == (
        "agree on the decrease (nonlocal and dilatancy), agree on nonlocal "
        "the stronger (mean −10.0 against −5.0 %), agree on wall friction "
        "at small W (+8.1 % at W = 4.6875 d), agree on wall friction at "
        "large W (−8.1 % at W = 18.75 d), agree on wall friction on k "
        "(−0.50 against 0.20 d), "
        "agree on dilatancy with nonlocal (mean −3.0 against −5.0 % "
        "without), " + ("agree" if mean_F < -0.01 else "disagree")
        + " on wall friction with nonlocal (mean −1.0 against "
        + figs._signed(100 * mean_F) + " % without)"), verdict
    # each statement turns: dilatancy raises Q̂ at one width and is the
    # stronger; friction lowers Q̂ at the narrowest W, raises it at the
    # widest, with k = 1 d (against μ(I) at its own fill, 5 % faster than
    # at 140 d); with nonlocal, dilatancy lowers it more than without
    curve("beverloo_phiG0.2", lambda w: (1.02 if w == 9.375 else 0.8)
          * mu(w))
    curve("beverloo_fill70", lambda w: 1.05 * mu(w))
    curve("beverloo_F0.0333_fill70_flowing6",
          lambda w: 1.35 * (w - 1.0) ** 1.5)
    curve("beverloo_phiG0.2_A0.5_flowing6", lambda w: 0.7 * nonlocal_(w))
    text, verdict, _ = figs.claim_beverloo_extensions("accurate", None)
    assert "not steady" not in text
    assert verdict == (
        "disagree on the decrease (nonlocal and dilatancy), disagree on "
        "nonlocal the stronger (mean −10.0 against −14.5 %), disagree on "
        "wall friction at small W (−16.7 % at W = 4.6875 d), disagree on "
        "wall friction at large W (+4.6 % at W = 18.75 d), disagree on wall "
        "friction on k (1.00 against 0.20 d), disagree on dilatancy with "
        "nonlocal (mean −30.0 against "
        "−14.5 % without), agree on wall friction with nonlocal (mean −1.0 "
        "against −3.1 % without)"), verdict


def test_results_file_keeps_the_cases(tmp_path, monkeypatch):
    """store_results keeps what run/ has; without run/ the same points,
    flags and windows come from the file; a case in run/ wins."""
    import shutil
    monkeypatch.setattr(figs, "SWEEPS", str(tmp_path / "sweeps"))
    top = str(tmp_path / "sweeps")
    _write(top, "accurate", "dip_medium", "separation",
           {0.0: 100.0, 18.75: 61.34}, moving=(0.0,))
    _write(top, "fast", "dip_medium", "separation", {0.0: 97.0, 18.75: 59.87})
    assert figs.store_results(["accurate", "fast"]) == 4
    kept = json.load(open(figs.RESULTS))
    assert kept["accurate"]["dip_medium"]["separation_18.75"] == {
        "Q_hat": 61.34, "window": [8.0, 16.0], "steady": True,
        "mass_balance": None, "source": "run"}
    shutil.rmtree(top)
    assert figs.store_results(["accurate"]) == 0      # nothing to add
    assert figs.points(["dip_medium"], "accurate") == {0.0: 100.0,
                                                       18.75: 61.34}
    assert figs.unsteady(["dip_medium"], "accurate") == {0.0}
    _, bar = figs.measured(["dip_medium"], "accurate", "fast")
    assert bar[18.75] == pytest.approx((61.34 - 59.87) / 1.5)
    # a rerun case in run/ replaces the kept one, in reading and in store
    _write(top, "accurate", "dip_medium", "separation", {18.75: 62.0})
    assert figs.points(["dip_medium"], "accurate")[18.75] == 62.0
    figs.store_results(["accurate"])
    shutil.rmtree(top)
    assert figs.points(["dip_medium"], "accurate")[18.75] == 62.0
    # a kept case fitted over another window is refused, named by file
    kept = json.load(open(figs.RESULTS))
    kept["accurate"]["dip_medium"]["separation_18.75"]["window"] = [4, 16]
    json.dump(kept, open(figs.RESULTS, "w"))
    with pytest.raises(SystemExit) as err:
        figs.points(["dip_medium"], "accurate")
    assert "results.json: accurate/dip_medium/separation_18.75: fitted " \
        "over t = 4 ... 16" in str(err.value), str(err.value)


def test_fewer_points_do_not_overwrite_the_figures(tmp_path, monkeypatch):
    """A checkout without the sweeps behind a figures README (the standard
    preset's are not in the results file) refuses to rewrite it; with as
    many points it writes."""
    import shutil
    top = tmp_path / "sweeps"
    monkeypatch.setattr(figs, "SWEEPS", str(top))
    out = tmp_path / "figures"
    # the standard preset's sweeps: run/sweeps/<folder>
    _write(str(top), "", "dip_medium", "separation", {0.0: 91.0, 9.375: 59.0})
    assert figs.main(["--out", str(out)]) == 0
    readme = out / "README.md"
    # dip_medium is drawn in three figures: 2 points each
    assert figs.table_points(str(readme)) == 6
    before = readme.read_text()
    shutil.rmtree(str(top / "dip_medium"))
    _write(str(top), "", "dip_medium", "separation", {0.0: 91.0})
    with pytest.raises(SystemExit) as err:
        figs.main(["--out", str(out)])
    assert "shows 6 measured points, but the sweeps found give 3: " \
        "nothing written" in str(err.value)
    assert readme.read_text() == before
    # as many points (another value): written
    shutil.rmtree(str(top / "dip_medium"))
    _write(str(top), "", "dip_medium", "separation", {0.0: 91.0, 18.75: 61.0})
    assert figs.main(["--out", str(out)]) == 0
    assert "| 91.00 | 61.00 |" in readme.read_text()


def _kinematic_fit(B, peaks):
    """A silofoam.kinematic result with B(y) and peak ratios at
    KINEMATIC_HEIGHTS."""
    return {"time": "36", "B": 5.0, "Q": 30.0, "case": "run/x",
            "heights": [
        {"height": h, "B_height": b, "peak_ratio": r}
        for h, b, r in zip(figs.KINEMATIC_HEIGHTS, B, peaks)]}


def test_kinematic_claim_from_the_kept_fits(tmp_path, monkeypatch):
    """The kinematic row is measured where the preset's fits are kept:
    flatter μ(I) profiles from 60 d up agree with the paper; a profile
    sharper than the model's there disagrees; none kept: the standard
    text."""
    path = str(tmp_path / "c.md")
    row = [l for l in figs.comparison("accurate", None, path)
           if l.startswith("| The kinematic")][0]
    assert "| *standard, t = 15: global B = 4.85 d" in row, row
    fits = {"accurate": {
        "one orifice": _kinematic_fit([1.0, 4.0, 8.0, 9.0, 8.0, 7.0],
                                      [1.9, 1.1, 0.8, 0.75, 0.8, 0.85]),
        "two orifices": _kinematic_fit([2.0, 4.0, 7.0, 8.0, 8.0, 8.0],
                                       [1.6, 1.0, 1.0, 0.83, 0.81, 0.8])}}
    json.dump(fits, open(figs.KINEMATIC_RESULTS, "w"))
    text, verdict, note = figs.claim_kinematic("accurate", None)
    assert text == (
        "one orifice, t = 36: global B = 5.00 d; B(y) 1.00 d at 10 d … "
        "9.00 d at most; peak velocity μ(I)/kinematic 0.75–0.85 from 60 d "
        "up; two orifices, t = 36: global B = 5.00 d; B(y) 2.00 d at 10 d "
        "… 8.00 d at most; peak velocity μ(I)/kinematic 0.80–0.83 from "
        "60 d up"), text
    assert verdict == "agree"
    assert "a factor of 4.0–9.0 between 10 and 100 d" in note, note
    row = [l for l in figs.comparison("accurate", None, path)
           if l.startswith("| The kinematic")][0]
    assert "| accurate: one orifice, t = 36" in row, row
    # the figures README lists the fits, in no table the guard counts
    md = figs.kinematic_section("accurate")
    assert "- one orifice (`run/x`, t = 36): global B = 5.00 d, Q = 30.00 " \
        "per orifice (area flux); at y = 10, 20, 40, 60, 80, 100 d: " \
        "B(y) = 1.00, 4.00, 8.00, 9.00, 8.00, 7.00 d, peak velocity " \
        "μ(I)/model = 1.90, 1.10, 0.80, 0.75, 0.80, 0.85." in md, md
    readme = tmp_path / "README.md"
    readme.write_text("\n".join(md))
    assert figs.table_points(str(readme)) == 0
    assert figs.kinematic_section("fast") == []
    fits["accurate"]["two orifices"]["heights"][4]["peak_ratio"] = 1.05
    json.dump(fits, open(figs.KINEMATIC_RESULTS, "w"))
    assert figs.claim_kinematic("accurate", None)[1] == "disagree"
    assert figs.claim_kinematic("fast", None) is None


def test_nonlocal_series_over_the_shared_separations(tmp_path, monkeypatch):
    """Where A = 0.5 has more separations than the other A's, the depth
    along A is taken over the ones they share (named), not dropped."""
    monkeypatch.setattr(figs, "SWEEPS", str(tmp_path))
    top = str(tmp_path)
    _write(top, "accurate", "dip_medium", "separation",
           {2.34375: 65.0, 4.6875: 60.0, 18.75: 61.0, 42.1875: 64.0})
    _write(top, "accurate", "dip_medium_A0.5_flowing6", "separation",
           {2.34375: 63.0, 4.6875: 60.0, 18.75: 59.0, 42.1875: 62.0})
    for folder, q in (("dip_medium_A0.25_flowing6", 61.0),
                      ("dip_medium_A1_flowing6", 58.0)):
        _write(top, "accurate", folder, "separation",
               {2.34375: 64.0, 4.6875: q, 42.1875: 64.0})
    text = figs.claim_nonlocal("accurate", None)[0]
    # A = 0.5 over its own points: min 59/62 at 18.75 d
    assert "over L = 2.34375, 4.6875, 18.75 d: 0.952 against 0.938" in text
    # along A over 2.34 and 4.69 d: 60/64, 61/64, 60/62, 58/64
    assert text.endswith("; the same along A (over L = 2.34375, 4.6875 "
                         "d): 0 0.938, 0.25 0.953, 0.5 0.968, 1 0.906"), text
