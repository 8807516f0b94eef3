"""The stability map's cases (benchmarks/stability_map.py) can be set up at
both presets: every edit of a tutorial dictionary matches exactly once,
silomesh accepts the geometry, and the extreme orifice widths are 2 cells
and about 80 % of the silo.  A tutorial change that breaks a map case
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
@pytest.mark.parametrize("preset", sorted(set(stability_map.PRESETS)
                                          - {"smoke"}))
@pytest.mark.parametrize("name", list(stability_map.CASES))
def test_case_sets_up(name, preset):
    case = os.path.join(WORK, "test_stability_map", preset, name)
    stability_map.prepare_case(name, preset, case)
    cells = stability_map.PRESETS[preset][2]
    with open(os.path.join(case, "log.silomesh")) as f:
        summary = f.read()
    assert "%d x" % cells in summary
    assert float(entry(case, "system/controlDict", "endTime")) == \
        stability_map.CASES[name][2]
    if name.startswith("W_"):
        w = float(entry(case, "system/siloDict", "orificeWidth"))
        n = w / (stability_map.SILO_WIDTH / cells)
        assert n == pytest.approx(round(n), abs=1e-9)
        if name == "W_2cells":
            assert round(n) == 2
        else:
            assert 0.78 <= w / stability_map.SILO_WIDTH <= 0.81
