# SPDX-License-Identifier: GPL-3.0-or-later
"""A case changes one numerical entry of its preset in its own dictionary.

The preset's numerics reach the solver through system/presetSchemes,
presetSolution and presetSolvers, which the case's fvSchemes and
fvSolution include; an entry the case gives after the #include wins (a
sub-dictionary given again merges, OpenFOAM's default input mode), and
silomesh, which rewrites the preset's files, leaves the case's own
dictionaries alone (docs/user-guide.md "Where each numerical choice
lives")."""

import os
import re

from foamcase import run
from silocase import silo_case


def test_an_entry_after_the_include_wins():
    case = silo_case("test_case_overrides", "singleOrifice_fast",
                     tutorial="singleOrifice", preset="fast",
                     control={"endTime": 0.05, "writeInterval": 0.05})
    with open(os.path.join(case, "system", "fvSchemes"), "a") as f:
        f.write("\nviscousTranspose { stabilisation 0.5; }\n")
    with open(os.path.join(case, "system", "fvSolution"), "a") as f:
        f.write("\nPIMPLE { nOuterCorrectors 6; }\n")
    # the preset's files rewritten: the case's own entries stay
    run("/usr/bin/python3 -m silofoam.silomesh .", case, log="log.silomesh")
    _, out = run("granularInterFoam", case, log="log.granularInterFoam")
    assert "stabilisation 0.5" in out
    # the rest of the preset's model is kept
    assert "wallTraction zero" in out and "stabilisationFaces bulk" in out
    assert "up to 6 outer iterations per step" in out
    assert re.search(r"(?m)^Outer iterations: \d+ of 6,", out)
    assert "ddtFluxCorrection none" in out
    # the preset's measured error no longer applies, and siloFlowRate says so
    from silofoam import discretisation
    err = discretisation.measured_error(case)
    assert err["relative"] is None
    assert "viscousTranspose stabilisation = 0.5" in err["note"], err["note"]
