# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad input of the size class and fit windows, refused before anything is
written or allocated at scale.

Mesh size: silomesh works out the cell count and the smallest cell of the
mesh a siloDict asks for before it builds a list of faces or points, and
refuses more than maxCells (default 2e6) or a cell below minCellSize
(default 0.01 d).  Every mesh path is covered: planar uniform and graded,
the axisymmetric wedge uniform and graded, and the conical hopper meshed
structured and by gmsh.  Each refusal must come within 5 s, with a peak
memory under 200 MB (measured on silomesh's own process), name the entries
and the count, say how to raise the limit and leave the case's files as
they were.  (Before the guard, 'orificeCells 10000000;' had blockMesh take
10.9 GB within a minute, and silomesh itself 480 MB.)

Fit windows: siloFlowRate, siloWallLoads and siloOrificeProfile refuse a
window that starts before t = 0 or after the last sample, or ends before
it starts, and write nothing.
"""

import os
import re
import shutil
import subprocess
import sys

import pytest

from conftest import ROOT
from silofoam import case as silofoam_case
from unit.test_flowrate import synthetic, write_logs

SILOMESH = [sys.executable, "-m", "silofoam.silomesh"]
#: runs argv, then prints its exit code, wall time (s) and peak resident
#: memory (kB): the wrapper's only child is the command
MEASURE = """
import resource, subprocess, sys, time
t0 = time.time()
rc = subprocess.call(sys.argv[1:])
print("measured: rc %d wall %.3f maxrss %d" % (rc, time.time() - t0,
      resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss))
"""
MAX_SECONDS, MAX_RSS_KB = 5.0, 200 * 1024


def tutorial_case(case_dir, tutorial, replace):
    """A silo tutorial's system and constant in case_dir, with siloDict
    lines starting with each key of replace changed to its value."""
    src = os.path.join(ROOT, "tutorials", "silo", tutorial)
    for d in ("system", "constant"):
        shutil.copytree(os.path.join(src, d), os.path.join(case_dir, d))
    path = os.path.join(case_dir, "system", "siloDict")
    lines = open(path).read().splitlines()
    for key, value in replace.items():
        hits = [i for i, l in enumerate(lines) if l.split()[:1] == [key]]
        if hits:
            lines[hits[0]] = value
        else:
            lines.append(value)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    # the numerics of the preset the lines name go with them
    preset = re.search(r"\bpreset (\w+);", replace.get("preset", ""))
    if preset:
        silofoam_case.set_numerics(case_dir, preset.group(1))


def listing(case):
    out = {}
    for top, _, files in os.walk(case):
        for name in files:
            p = os.path.join(top, name)
            st = os.stat(p)
            out[os.path.relpath(p, case)] = (st.st_size, st.st_mtime_ns)
    return out


def silomesh(case, *options):
    """(exit code, wall s, peak kB, stderr + stdout) of silomesh on case."""
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "python"))
    p = subprocess.run([sys.executable, "-c", MEASURE] + SILOMESH
                       + [case] + list(options), env=env, cwd=case,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, timeout=120)
    last = p.stdout.strip().splitlines()[-1].split()
    assert last[0] == "measured:", p.stdout
    return int(last[2]), float(last[4]), int(last[6]), p.stdout


# (label, tutorial, siloDict lines replaced, texts of the message)
HUGE = "orificeCells 10000000;"
MESH_CASES = [
    ("planar_graded_preset", "twoOrifice",
     {"preset": "preset fast; " + HUGE},
     ["more than maxCells 2e+06", "orificeCells 10000000", "preset fast",
      "x", "'maxCells", "--max-cells"]),
    ("planar_uniform_1e9", "twoOrifice", {"preset": "cellsAcross 1e9;"},
     ["1e+18 cells (1000000000 x 1000000000)", "cellsAcross 1000000000",
      "more than maxCells 2e+06"]),
    ("planar_graded_explicit", "singleOrifice",
     {"preset": "orificeCells 1000000; bulkCellSize 3.125; "
                "refinementMargin 9.375; expansionRatio 1.15;"},
     ["more than maxCells", "orificeCells 1000000, bulkCellSize 3.125"]),
    ("axisymmetric_graded", "cylinder", {"preset": "preset fast; " + HUGE},
     ["more than maxCells", "orificeCells 10000000"]),
    ("axisymmetric_uniform", "cylinder",
     {"preset": "cellsAcross 2000000;"},
     ["more than maxCells", "cellsAcross 2000000"]),
    ("hopper_structured", "conicalHopper",
     {"preset": "preset fast; " + HUGE},
     ["more than maxCells", "orificeCells 10000000"]),
    ("hopper_gmsh", "conicalHopper",
     {"preset": "preset fast; " + HUGE, "hopperMesh": "hopperMesh gmsh;"},
     ["more than maxCells", "orificeCells 10000000"]),
    ("smallest_cell", "twoOrifice",
     {"preset": "preset fast; orificeCells 2000;",
      "maxCells": "maxCells 1e8;"},
     ["smallest cell would be 0.00469 d", "minCellSize 0.01 d",
      "'minCellSize 0.004;'", "--min-cell-size"]),
    ("limit_in_siloDict", "twoOrifice",
     {"preset": "preset fast;", "maxCells": "maxCells 1000;"},
     ["more than maxCells 1000 (set in the siloDict)"]),
    ("bad_maxCells", "twoOrifice", {"maxCells": "maxCells 0;"},
     ["'maxCells' = 0", "[1, inf)"]),
    ("bad_minCellSize", "twoOrifice", {"minCellSize": "minCellSize -1;"},
     ["'minCellSize' = -1", "(0, inf)"]),
    ("word_maxCells", "twoOrifice", {"maxCells": "maxCells many;"},
     ["'maxCells' = 'many'"]),
]


@pytest.mark.parametrize("label,tutorial,replace,texts", MESH_CASES,
                         ids=[c[0] for c in MESH_CASES])
def test_mesh_guard(case_dir, label, tutorial, replace, texts):
    tutorial_case(case_dir, tutorial, replace)
    before = listing(case_dir)
    rc, wall, rss, out = silomesh(case_dir)
    assert rc == 1, out
    for text in texts:
        assert text in out, "message lacks %r:\n%s" % (text, out)
    assert "Nothing was written" in out or "maxCells' =" in out \
        or "minCellSize' =" in out
    assert listing(case_dir) == before, "silomesh wrote files"
    assert wall < MAX_SECONDS and rss < MAX_RSS_KB, (wall, rss)


def test_limits_can_be_raised(case_dir):
    """The command line's limit beats the siloDict's; with both limits
    raised the fine mesh is written."""
    tutorial_case(case_dir, "twoOrifice",
                  {"preset": "preset fast; orificeCells 1000;",
                   "maxCells": "maxCells 1000;"})
    rc, _, _, out = silomesh(case_dir, "--min-cell-size", "0.009")
    assert rc == 1 and "maxCells 1000 (set in the siloDict)" in out, out
    rc, _, _, out = silomesh(case_dir, "--min-cell-size", "0.009",
                             "--max-cells", "1e8")
    assert rc == 0, out
    assert os.path.isfile(os.path.join(case_dir, "system", "blockMeshDict"))
    rc, _, _, out = silomesh(case_dir, "--max-cells", "lots")
    assert rc == 2 and "--max-cells needs a number" in out, out


def test_guard_counts_the_mesh_blockMesh_builds(case_dir):
    """The count the guard checks is the count blockMesh makes: a limit
    one cell below the fast preset's mesh refuses it, the count itself
    passes."""
    from silofoam import silomesh as sm
    tutorial_case(case_dir, "singleOrifice", {"preset": "preset fast;"})
    n = sm.read_silo_dict(case_dir).n_cells()
    rc, _, _, out = silomesh(case_dir, "--max-cells", str(n - 1))
    assert rc == 1 and "would have %d cells" % n in out, out
    rc, _, _, out = silomesh(case_dir, "--max-cells", str(n))
    assert rc == 0, out


# --- fit windows ---------------------------------------------------------

@pytest.mark.parametrize("options,texts", [
    (["--skip", "-5"], ["window start (--skip) -5 is before t = 0",
                        "[0, 40]"]),
    (["--skip", "50"], ["window start (--skip) 50 is after the last "
                        "logged sample, t = 40"]),
    (["--skip", "10", "--end", "5"], ["window end (--end) 5.0 is not after "
                                      "its start 10"]),
])
def test_flow_rate_window(case_dir, options, texts):
    from silofoam import flowrate
    t, V, rate = synthetic()
    write_logs(case_dir, t, V, {"outlet": rate})
    before = listing(case_dir)
    import contextlib
    import io
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        rc = flowrate.main([case_dir] + options)
    assert rc == 1
    for text in texts:
        assert text in err.getvalue(), err.getvalue()
    assert listing(case_dir) == before


@pytest.mark.parametrize("tool", ["walls", "orifice"])
@pytest.mark.parametrize("options,text", [
    (["--skip", "-5"], "window start (--skip) -5 is before t = 0"),
    (["--skip", "3"], "window start (--skip) 3 is after the last written "
                      "time, t = 2"),
])
def test_profile_tools_window(case_dir, tool, options, text):
    """siloWallLoads and siloOrificeProfile refuse the window before they
    copy anything (the case's written times are 1 and 2)."""
    import contextlib
    import importlib
    import io
    t, V, rate = synthetic()
    write_logs(case_dir, t, V, {"outlet": rate})
    for name in ("1", "2"):
        os.makedirs(os.path.join(case_dir, name))
    before = listing(case_dir)
    module = importlib.import_module("silofoam." + tool)
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        rc = module.main([case_dir] + options)
    assert rc == 1
    assert text in err.getvalue(), err.getvalue()
    assert listing(case_dir) == before
    assert sorted(os.listdir(case_dir)) == ["1", "2", "constant",
                                            "postProcessing"]
