# SPDX-License-Identifier: GPL-3.0-or-later
"""The stability map's cases (benchmarks/stability_map.py) can be set up at
every preset (coarse, standard and the graded fast): every edit of a
tutorial dictionary matches exactly once, silomesh accepts the geometry,
and the extreme orifice widths are 2 cells and about 80 % of the silo
(the graded map: 2.34 d).  A tutorial change that breaks a map case
fails here instead of in a two-hour benchmark."""

import os
import re

import pytest

from conftest import WORK, benchmark_module

stability_map = benchmark_module("stability_map")


def entry(case, rel, key):
    with open(os.path.join(case, rel)) as f:
        return re.search(r"(?m)^\s*%s\s+([^;]+);" % key, f.read()).group(1)


# the map's presets (its --smoke silo is checked by test_benchmarks_smoke)
PRESET_CASES = [(preset, name)
                for preset in sorted(set(stability_map.PRESETS) - {"smoke"})
                for name in stability_map.map_cases(preset)]


@pytest.mark.parametrize("preset,name", PRESET_CASES)
def test_case_sets_up(name, preset):
    case = os.path.join(WORK, "test_stability_map", preset, name)
    stability_map.prepare_case(name, preset, case)
    cells = stability_map.PRESETS[preset][2]
    with open(os.path.join(case, "log.silomesh")) as f:
        summary = f.read()
    assert float(entry(case, "system/controlDict", "endTime")) == \
        stability_map.CASES[name][2]
    if cells is None:           # graded: 16 cells across each orifice
        assert "(16 cells)" in summary and "graded" in summary, summary
        if name == "W_2.34d":
            assert float(entry(case, "system/siloDict",
                               "orificeWidth")) == 2.34375
        return
    assert "%d x" % cells in summary
    if name.startswith("W_"):
        w = float(entry(case, "system/siloDict", "orificeWidth"))
        n = w / (stability_map.SILO_WIDTH / cells)
        assert n == pytest.approx(round(n), abs=1e-9)
        if name == "W_2cells":
            assert round(n) == 2
        else:
            assert 0.78 <= w / stability_map.SILO_WIDTH <= 0.81


def test_each_map_has_its_own_cases():
    """The uniform maps keep the cell-count and viscous-limit cases, the
    graded map replaces them with its own."""
    uniform = stability_map.map_cases("coarse")
    graded = stability_map.map_cases("fast")
    assert "W_2cells" in uniform and "viscousNo_100" in uniform
    assert "W_2.34d" not in uniform and "maxDeltaT_0.1" not in uniform
    assert "W_2.34d" in graded and "maxDeltaT_0.1" in graded
    assert "W_2cells" not in graded and "W_79pct" not in graded
    assert len(uniform) == len(graded) + 1 == 17
