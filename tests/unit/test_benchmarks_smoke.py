"""Every benchmark still runs (issue P): each script in benchmarks/ has a
--smoke mode (the smallest mesh, a few steps, its own folder under
benchmarks/_work, nothing in docs/) and must finish it with exit 0 and
its usual result line.  A script added without a smoke mode, or broken by
a change to the tutorials, siloDict or the solver, fails here.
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
    "cost_extensions.sh": "all ",
    "cost_muI.py": "ratio granularInterFoam/interFoam:",
    "full_drain.sh": "full drain: PASS",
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


def smoke(script):
    path = os.path.join(BENCH, script)
    if script.endswith(".py"):
        cmd = [sys.executable, path]
        if script in ("accuracy_study.py", "accuracy_per_second.py"):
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


@pytest.mark.parametrize("script", SCRIPTS)
def test_smoke(script):
    docs = os.path.join(ROOT, "docs")
    before = {f: os.stat(os.path.join(docs, f)).st_mtime_ns
              for f in os.listdir(docs) if os.path.isfile(os.path.join(docs, f))}
    out = smoke(script)
    assert EXPECT[script] in out, out[-3000:]
    after = {f: os.stat(os.path.join(docs, f)).st_mtime_ns
             for f in os.listdir(docs) if os.path.isfile(os.path.join(docs, f))}
    assert before == after, "a smoke run wrote into docs/"
