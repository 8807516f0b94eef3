# SPDX-License-Identifier: GPL-3.0-or-later
"""The grain viscosity relaxed between outer iterations (fvSolution
relaxationFactors/fields nu1 W, viscosityRelaxation.H):
nu <- W nu(U, p) + (1 - W) nu_prev, for muI and nonlocalFluidity.

As OpenFOAM's field relaxation does, a step's last outer iteration takes
only nu1Final's factor (none: not relaxed).  The check is exact: with
nu1 0 and nu1Final 0 the viscosity never leaves the value of the
model's construction, so the outer-iteration monitor's eta change
(max |nu_k - nu_(k-1)|/max nu, printed for each step's last iteration)
is 0 at every step; without the entries the same steps change it (the
grains start to flow), and with nu1 0 alone the last iteration does.
The fast preset's two-orifice tutorial, 4 outer iterations per step,
t = 0 ... 0.1.  A factor outside [0, 1] is refused, not read as "not
relaxed".  Why a hopper needs it: docs/numerics.md "2026-12-21".
"""

import os
import re

import pytest

from foamcase import run
from silocase import edit, silo_case
from silofoam.sweep import set_relaxation


def relaxed_case(model, entries):
    """The fast two-orifice case to t = 0.1 with relaxationFactors fields
    entries ({name: factor}; none: no fields block)."""
    name = "_".join("%s%g" % kv for kv in sorted(entries.items()))
    case = silo_case("test_viscosity_relaxation",
                     "%s_%s" % (model, name or "free"),
                     preset="fast", model=model,
                     transport={"A": 0.5} if model != "muI" else None,
                     control={"endTime": 0.1, "writeInterval": 0.1})
    if entries:
        # a fields block (set_relaxation), its nu1 line then replaced
        set_relaxation(os.path.join(case, "system", "fvSolution"), 0.5)
        edit(case, "system/fvSolution", r"(?m)^(\s*)nu1\s+[^;]+;",
             "".join(r"\g<1>%s %r;\n" % kv for kv in entries.items()))
    return case


_RUNS = {}


def eta_changes(model, entries):
    """The last-iteration eta change of each step (relaxed_case); each
    run once per session."""
    key = (model, tuple(sorted(entries.items())))
    if key not in _RUNS:
        _, out = run("granularInterFoam", relaxed_case(model, entries),
                     log="log.granularInterFoam")
        _RUNS[key] = [float(v) for v in re.findall(r"eta change (\S+)",
                                                   out)]
    return _RUNS[key]


@pytest.mark.parametrize("model", ["muI", "nonlocalFluidity"])
def test_zero_relaxation_freezes_the_viscosity(model):
    free = eta_changes(model, {})
    frozen = eta_changes(model, {"nu1": 0, "nu1Final": 0})
    print("%s: last-iteration eta change over %d steps: max %.3e without "
          "relaxation, %.3e with nu1 0 and nu1Final 0"
          % (model, len(free), max(free), max(frozen)))
    assert len(frozen) == len(free) > 3
    assert max(free) > 1e-6
    assert max(frozen) == 0


@pytest.mark.parametrize("model", ["muI", "nonlocalFluidity"])
def test_final_iteration_is_not_relaxed(model):
    """With nu1 0 alone the viscosity is frozen on every outer iteration
    but a step's last, so only the last changes it: its eta change is
    that of the step's new velocity and pressure, not 0.  This reads the
    solver's final-iteration flag through the result, on any release
    (granularCompat::finalIteration; on v2312+ the flag moved, and a
    lookup in the old place compiles there and is always false: then
    the last iteration is frozen too and every change is 0)."""
    frozen_but_last = eta_changes(model, {"nu1": 0})
    free = eta_changes(model, {})
    print("%s: last-iteration eta change with nu1 0: max %.3e (without "
          "relaxation %.3e)" % (model, max(frozen_but_last), max(free)))
    assert len(frozen_but_last) == len(free) > 3
    # the first step compares with the monitor's start (1 in both); a
    # step the grains barely move in changes by round-off only
    later = frozen_but_last[1:]
    assert sum(c > 1e-6 for c in later) >= len(later) / 2, later


def test_relaxation_factor_out_of_range_is_refused():
    """nu1 1.5 (a typo for 0.15?) is not taken as 'not relaxed': the run
    stops at the first outer iteration, naming the entry, its value and
    the range, and writes no time."""
    case = relaxed_case("muI", {"nu1": 1.5})
    code, out = run("granularInterFoam", case, log="log.granularInterFoam",
                    check=False)
    assert code != 0
    assert "relaxationFactors/fields entry nu1 = 1.5" in out, out[-2000:]
    assert "must lie in [0, 1]" in out
    assert not os.path.exists(os.path.join(case, "0.1"))
