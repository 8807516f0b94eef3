# SPDX-License-Identifier: GPL-3.0-or-later
"""A case changes one numerical entry of its preset in its own dictionary.

The preset's numerics are the dictionaries etc/caseDicts/presets/<name>/,
which the case's controlDict, fvSolution and fvSchemes include at their
top; an entry the case gives below the #include wins (a sub-dictionary
given again merges, OpenFOAM's default input mode), and silomesh writes
the mesh only, so the case's own dictionaries stay as the user left them
(docs/user-guide.md "Where each numerical choice lives")."""

import os
import re

from foamcase import run
from silocase import silo_case


def test_an_entry_below_the_include_wins():
    case = silo_case("test_case_overrides", "singleOrifice_fast",
                     tutorial="singleOrifice", preset="fast",
                     control={"endTime": 0.05, "writeInterval": 0.05})
    # as a user would: one entry in the case's own PIMPLE block, and a
    # viscousTranspose entry at the end of fvSchemes
    path = os.path.join(case, "system", "fvSolution")
    with open(path) as f:
        text = f.read()
    text, n = re.subn(r"(?m)^PIMPLE\n\{\n",
                      "PIMPLE\n{\n    nOuterCorrectors 6;\n", text)
    assert n == 1
    with open(path, "w") as f:
        f.write(text)
    with open(os.path.join(case, "system", "fvSchemes"), "a") as f:
        f.write("\nviscousTranspose { stabilisation 0.5; }\n")
    before = {name: open(os.path.join(case, "system", name)).read()
              for name in ("controlDict", "fvSolution", "fvSchemes")}
    run("/usr/bin/python3 -m silofoam.silomesh .", case, log="log.silomesh")
    for name, text in before.items():
        assert open(os.path.join(case, "system", name)).read() == text, name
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
    assert "PIMPLE/nOuterCorrectors = 6, not the preset's 4" in err["note"], \
        err["note"]


def test_the_case_api_switches_preset_and_sets_an_entry():
    """silofoam.case --preset switches the siloDict's mesh and the three
    includes together; --set appends an entry that wins; a siloDict whose
    preset differs from the included one is refused by silomesh, naming
    the line to write, and nothing is meshed."""
    from silofoam import presets
    case = silo_case("test_case_overrides", "api", tutorial="singleOrifice",
                     preset="fast")
    assert presets.included(case) == dict.fromkeys(presets.FILES, "fast")
    run("/usr/bin/python3 -m silofoam.case . --preset courant32", case)
    assert presets.included(case) == dict.fromkeys(presets.FILES,
                                                   "courant32")
    run("/usr/bin/python3 -m silofoam.case . --set controlDict maxDeltaT "
        "0.0125", case)
    assert presets.case_numerics(case)["controlDict"]["maxDeltaT"] == 0.0125
    assert presets.changed(case, "courant32") == [
        ("controlDict", "maxDeltaT", 0.0125, 0.025)]
    silo = os.path.join(case, "system", "siloDict")
    with open(silo) as f:
        text = f.read()
    with open(silo, "w") as f:
        f.write(re.sub(r"(?m)^preset\s+\w+;", "preset accurate;", text))
    os.remove(os.path.join(case, "system", "blockMeshDict"))
    code, out = run("/usr/bin/python3 -m silofoam.silomesh .", case,
                    check=False)
    assert code == 1
    assert ("system/siloDict has 'preset accurate;' but system/controlDict "
            "includes preset 'courant32'") in out
    assert presets.include_line("accurate", "controlDict") in out
    assert not os.path.exists(os.path.join(case, "system", "blockMeshDict"))
