# SPDX-License-Identifier: GPL-3.0-or-later
"""benchmarks/hopper_convergence.py: its Richardson fit, its table from a
results file, its sweep commands and its flat-bottomed reference case
(nothing is run)."""

import json
import os

import numpy as np
import pytest

from conftest import benchmark_module

hc = benchmark_module("hopper_convergence")


def test_fit_recovers_a_power_law():
    # Q = Q0 - c dx^p exactly at n = 24, 32, 40, 48
    q0, c, p = 180.0, 30.0, 1.3
    levels = [(n, q0 - c * (hc.ORIFICE / n) ** p) for n in (24, 32, 40, 48)]
    Q0, dQ0, order, _, fixed = hc.fit(levels)
    assert not fixed
    assert Q0 == pytest.approx(q0, rel=1e-6)
    assert order == pytest.approx(p, rel=1e-4)


def test_fit_falls_back_to_first_order():
    # not monotone: the free order is not determined, order 1 is used
    levels = [(24, 160.0), (32, 190.0), (40, 175.0), (48, 200.0)]
    Q0, _, order, _, fixed = hc.fit(levels)
    assert fixed and order == 1.0
    dx = [hc.ORIFICE / n for n, _ in levels]
    _, icept = np.polyfit(dx, [q for _, q in levels], 1)
    assert Q0 == pytest.approx(icept, rel=1e-9)


def _case(q, steady=True, wall=100.0):
    return {"Q_hat": q, "halves": [q, q], "steady": steady,
            "mass_balance": 1e-13, "wall_s": wall, "steps": 652,
            "outer_per_step": 8.0, "residual_U": 0.01,
            "residual_p_rgh": 1e-5, "eta_change": 0.2}


def table_of(results, tmp_path, monkeypatch):
    """The table hc.table() writes from these results."""
    path = tmp_path / "r.json"
    path.write_text(json.dumps(results))
    monkeypatch.setattr(hc, "RESULTS", str(path))
    monkeypatch.setattr(hc, "TABLE", str(tmp_path / "t.md"))
    assert hc.table() == 0
    return (tmp_path / "t.md").read_text()


def test_table_from_results(tmp_path, monkeypatch):
    q0, c = 200.0, 50.0
    results = {}
    for n in hc.GRID:
        results["n%d" % n] = {str(a): _case(q0 - a - c * hc.ORIFICE / n)
                              for a in hc.ANGLES}
    results["n40"]["60"]["steady"] = False
    results["n40_outer4"] = {"30": _case(0.75 * results["n40"]["30"]
                                         ["Q_hat"])}
    results["flat"] = {"n24": _case(190.0)}
    text = table_of(results, tmp_path, monkeypatch)
    # first order exactly: Q0 = 200 - angle, n = 48 is c dx/Q0 below it
    row = [l for l in text.splitlines() if l.startswith("| 30° | ")][0]
    assert "| 170.0 ± 0.0 |" in row
    assert "%+.1f %%" % (-100 * c * hc.ORIFICE / 48 / 170.0) in row
    assert " †" in [l for l in text.splitlines()
                    if l.startswith("| 60° | ")][0]
    assert "| 30° | min | 40 | 4 | " in text and "| -25.0 % |" in text
    # the flat row sits in the n = 24 column
    assert "| flat (blockMesh, expansion 1.3) |  | 190.00 |" in text


def test_table_without_results(tmp_path, monkeypatch):
    monkeypatch.setattr(hc, "RESULTS", str(tmp_path / "none.json"))
    assert hc.table() == 1


def test_sweep_commands_name_the_scheme():
    assert hc.sweep_argv("n40")[:3] == ["hopper", "--preset", "accurate"]
    assert "--orifice-cells" not in hc.sweep_argv("n40")
    argv = hc.sweep_argv("n48_outer16")
    assert argv[argv.index("--orifice-cells") + 1] == "48"
    assert argv[argv.index("--outer-iterations") + 1] == "16"
    assert argv[argv.index("--eta-max-cap") + 1] == "min"
    argv = hc.sweep_argv("harmonic_n40_outer16")
    assert argv[argv.index("--eta-max-cap") + 1] == "harmonic"
    # the loop every level was measured with, whatever the tutorial's
    argv = hc.sweep_argv("n40")
    assert argv[argv.index("--outer-iterations") + 1] == "8"
    assert argv[argv.index("--eta-relaxation") + 1] == "1"


def test_flat_reference_case(tmp_path):
    """The flat cylinder has the hoppers' size and outer iterations."""
    from silofoam import foamdict, silodict, silomesh
    case = str(tmp_path / "flat")
    hc.make_flat(case, 24)
    g = silodict.read_silo_dict(case)
    assert g.hopper is None and g.graded["expansionRatio"] == 1.3
    from silofoam import presets
    assert presets.scheme(presets.check(case, None)) == "courant"
    silomesh.write_mesh_dicts(case)
    silo = foamdict.read(os.path.join(case, "system", "siloDict"))
    assert (silo["siloWidth"], silo["siloHeight"], silo["fillHeight"],
            silo["orificeWidth"]) == (60, 200, 180, 9.375)
    pimple = foamdict.read(os.path.join(case, "system",
                                        "fvSolution"))["PIMPLE"]
    assert pimple["nOuterCorrectors"] == 8


def test_flat_reference_case_with_the_harmonic_cap(tmp_path):
    from silofoam import foamdict
    case = str(tmp_path / "flat")
    hc.make_flat(case, 24, "harmonic")
    tp = foamdict.read(os.path.join(case, "constant", "transportProperties"))
    assert tp["grains"]["muICoeffs"]["etaMaxCap"] == "harmonic"
    assert tp["grains"]["muICoeffs"]["etaMax"] == 1800


def test_time_step_levels_and_table(tmp_path, monkeypatch):
    """Every level passes its largest step to the sweep (the tutorial it
    copies has its own); the flat check writes maxDeltaT; the table
    compares each with the same cap and cells at the presets' step."""
    from silofoam import foamdict
    argv = hc.sweep_argv("harmonic_n16_dt0.00625")
    assert argv[argv.index("--max-delta-t") + 1] == "0.00625"
    assert argv[argv.index("--orifice-cells") + 1] == "16"
    argv = hc.sweep_argv("harmonic_n16")
    assert argv[argv.index("--max-delta-t") + 1] == "0.025"
    case = str(tmp_path / "flat")
    hc.make_flat(case, 24, "harmonic", 0.0125)
    assert foamdict.read(os.path.join(case, "system",
                                      "controlDict"))["maxDeltaT"] == 0.0125
    assert hc.flat_name("harmonic", 24, 0.0125) == "harmonic_n24_dt0.0125"
    assert ("harmonic", 24, 0.0125) in hc.flat_cases("harmonic")
    results = {"harmonic_n16": {"30": _case(120.0)},
               "harmonic_n16_dt0.0125": {"30": _case(90.0)},
               "flat": {"harmonic_n24": _case(165.0),
                        "harmonic_n24_dt0.0125": _case(165.0 * 0.998)}}
    text = table_of(results, tmp_path, monkeypatch)
    assert "| 30° | harmonic | 16 | 0.0125 | 90.00 | -25.0 % |" in text, text
    assert "| flat | harmonic | 24 | 0.0125 | 164.67 | -0.2 % |" in text


def test_flux_correction_levels_and_table(tmp_path, monkeypatch):
    """The levels measured before 2026-12-20 pass ddtFluxCorrection none (how they
    were measured), the 2026-12-20 pass full; the full table gives each
    angle at its (n, dt) levels with the change with the step and the
    cells."""
    argv = hc.sweep_argv("harmonic_n16_dt0.00625")
    assert argv[argv.index("--ddt-flux-correction") + 1] == "none"
    argv = hc.sweep_argv("full_harmonic_n32_dt0.0125")
    assert argv[argv.index("--ddt-flux-correction") + 1] == "full"
    assert argv[argv.index("--max-delta-t") + 1] == "0.0125"
    assert argv[argv.index("--orifice-cells") + 1] == "32"
    assert [hc.full_name(n, dt) for n, dt in hc.FULL] == [
        "full_harmonic_n16", "full_harmonic_n16_dt0.00625",
        "full_harmonic_n32", "full_harmonic_n32_dt0.0125"]
    results = {"harmonic_n16": {"30": _case(50.0)},
               "full_harmonic_n16": {"30": _case(120.0)},
               "full_harmonic_n16_dt0.00625": {"30": _case(114.0)},
               "full_harmonic_n32": {"30": _case(150.0)},
               "full_harmonic_n32_dt0.0125": {"30": _case(153.0)}}
    text = table_of(results, tmp_path, monkeypatch)
    assert "| 30° | 120.00 | 114.00 | 150.00 | 153.00 | -5.0 % | +2.0 % | " \
        "+25.0 % | 0.200 … 0.200 |" in text, text
    # the full levels stay out of the tables without the correction
    assert text.count("| 30° | harmonic | 16 |") == 0


def test_relaxed_levels_and_table(tmp_path, monkeypatch):
    """the 2026-12-21 levels relax the viscosity between 32 outer
    iterations (15° by 0.2; 30° also with 64); the relaxed flat cylinder
    writes the same loop; the table gives each angle, factor and count
    per n, the change per refinement and the limit from the two finest
    levels, and marks an unconverged loop ‡ without extrapolating it."""
    from silofoam import foamdict, silomesh
    argv = hc.relaxed_argv("relaxed_n48")
    assert argv[argv.index("--eta-relaxation") + 1] == "0.3"
    assert argv[argv.index("--outer-iterations") + 1] == "32"
    assert argv[argv.index("--orifice-cells") + 1] == "48"
    assert argv[argv.index("--ddt-flux-correction") + 1] == "full"
    assert argv[argv.index("--eta-max-cap") + 1] == "harmonic"
    assert argv[argv.index("--values") + 1] == "30,45,60"
    argv = hc.relaxed_argv("relaxed_n48_outer64")
    assert argv[argv.index("--outer-iterations") + 1] == "64"
    assert argv[argv.index("--values") + 1] == "30"
    argv = hc.relaxed_argv("relaxed0.2_n32")
    assert argv[argv.index("--eta-relaxation") + 1] == "0.2"
    assert argv[argv.index("--values") + 1] == "15"
    case = str(tmp_path / "flat")
    hc.make_flat(case, 16, "harmonic", None, 32, 0.3)
    silomesh.write_mesh_dicts(case)
    fv = foamdict.read(os.path.join(case, "system", "fvSolution"))
    assert fv["relaxationFactors"]["fields"]["nu1"] == 0.3
    assert fv["PIMPLE"]["nOuterCorrectors"] == 32
    # Q = 240 - 320/n: first order exactly, so the pair n = 32, 48 gives
    # 240 with order 1 and 233.33 + 3.33/1.25 = 236 with order 2
    q = {n: 240.0 - 320.0 / n for n in (16, 32, 48)}

    def converged(v):
        return dict(_case(v), eta_change=1e-3)
    results = {"relaxed_n16": {"30": converged(q[16]), "45": _case(100.0)},
               "relaxed_n32": {"30": converged(q[32]), "45": _case(110.0)},
               "relaxed_n48": {"30": converged(q[48]), "45": _case(120.0)},
               "relaxed0.2_n16": {"15": _case(250.0)},
               "relaxed_n32_outer64": {"30": converged(231.0)},
               "flat": {"relaxed_n16": _case(157.0)}}
    text = table_of(results, tmp_path, monkeypatch)
    row = [l for l in text.splitlines() if l.startswith("| 30° | 0.3 | 32 |")]
    assert row == ["| 30° | 0.3 | 32 | 220.00 | 230.00 | 233.33 | +4.5 % | "
                   "+1.4 % | 236.0 … 240.0 | 1.0e-03 … 1.0e-03 |"], text
    # an unconverged loop (eta change 0.2) is marked and not extrapolated
    assert "| 45° | 0.3 | 32 | 100.00 ‡ | 110.00 ‡ | 120.00 ‡ | +10.0 % | " \
        "+9.1 % |  | 2.0e-01 … 2.0e-01 |" in text, text
    assert "| 15° | 0.2 | 32 | 250.00 ‡ |  |  |  |  |  | 2.0e-01 … 2.0e-01 |" \
        in text
    assert "| flat (blockMesh, expansion 1.3) | 0.3 | 32 | 157.00 ‡ |" in text
    # the loop's check with 64 iterations: its own row
    assert "| 30° | 0.3 | 64 |  | 231.00 |  |" in text, text
    # the relaxed table comes first
    assert text.index("## The relaxed loop") < text.index(
        "## The outer loop")
