# SPDX-License-Identifier: GPL-3.0-or-later
"""Every benchmark still runs: each script in benchmarks/ has a
--smoke mode (the smallest mesh, a few steps, its own folder under
benchmarks/_work, nothing in docs/ or benchmarks/results/) and must
finish it with exit 0 and its usual result line.  A script added without
a smoke mode, or broken by a change to the tutorials, siloDict or the
solver, fails here.
"""

import os
import subprocess
import sys

import pytest

from conftest import ROOT

BENCH = os.path.join(ROOT, "benchmarks")

#: script: a text its smoke run must print (its result line)
EXPECT = {
    "accuracy_study.py": "| 64 | 2.344 |",
    "accuracy_per_second.py": "| **graded n = 4, PISO** |",
    "converged_steps.py": "| courant32 | 32 | maxCo 0.25, maxDeltaT 0.025 |",
    "cost_extensions.sh": "all ",
    "cost_muI.py": "ratio granularInterFoam/interFoam:",
    "full_drain.sh": "full drain: PASS",
    "hele_shaw_schemes.sh": "smoke_hele_shaw_schemes (courant N = 32",
    "hopper_convergence.py": "| flat (blockMesh, expansion 1.3) | ",
    "hopper_time_step.sh": "smoke_hopper_time_step (hopper, dt 0.025, "
                           "norelax uncorrected cells12): wall",
    "outer_loop_convergence.py": "| 16, nu1 relaxed by 0.7 | ",
    "paper_figures.py": "| mu(I), medium friction | ",
    "parallel_speedup.sh": "speed-up",
    "silo_case.sh": "mass balance: max relative error",
    "stability_map.py": '"class": "diverged"',
}

SCRIPTS = sorted(f for f in os.listdir(BENCH)
                 if f.endswith((".py", ".sh")))


def test_every_benchmark_is_listed():
    assert SCRIPTS == sorted(EXPECT), \
        "benchmarks without a smoke check: %s" % (set(SCRIPTS) ^ set(EXPECT))
    with open(os.path.join(BENCH, "README.md")) as f:
        readme = f.read()
    missing = [s for s in SCRIPTS if "`%s`" % s not in readme]
    assert not missing, "benchmarks/README.md does not list %s" % missing


def smoke(script):
    path = os.path.join(BENCH, script)
    if script.endswith(".py"):
        cmd = [sys.executable, path]
        if script in ("accuracy_study.py", "accuracy_per_second.py",
                      "converged_steps.py", "hopper_convergence.py"):
            # run, then table
            out = ""
            for mode in ("run", "table"):
                r = subprocess.run(cmd + [mode, "--smoke"],
                                   capture_output=True, text=True,
                                   timeout=600)
                assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-3000:]
                out += r.stdout
            return out
        cmd += ["--smoke"]
    else:
        cmd = ["bash", path, "--smoke"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-3000:]
    return r.stdout


def _stamps():
    """Modification times of docs/ and benchmarks/results/ (tracked)."""
    stamps = {}
    for d in (os.path.join(ROOT, "docs"), os.path.join(BENCH, "results")):
        if os.path.isdir(d):
            stamps.update({os.path.join(d, f): os.stat(os.path.join(d, f))
                           .st_mtime_ns for f in os.listdir(d)
                           if os.path.isfile(os.path.join(d, f))})
    return stamps


@pytest.mark.parametrize("script", SCRIPTS)
def test_smoke(script):
    before = _stamps()
    out = smoke(script)
    assert EXPECT[script] in out, out[-3000:]
    assert before == _stamps(), \
        "a smoke run wrote into docs/ or benchmarks/results/"
