#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Error against wall time for uniform and graded silo meshes.

    benchmarks/accuracy_per_second.py run   [--only NAME,...] [--orifices 1|2]
    benchmarks/accuracy_per_second.py table
    benchmarks/accuracy_per_second.py run|table --smoke

run: every configuration of CONFIGS that has no result yet, serial,
from an empty case: silomesh, blockMesh, setFields, granularInterFoam and
siloFlowRate, all inside the timed wall time (benchmarks/_work/
accuracy_per_second/<silo>/<name>).  Each result is kept in
benchmarks/results/accuracy_per_second.json (tracked, with the day
that measured it), so the table is rebuilt without rerunning; delete an
entry there to measure it again.
table: collects Q_hat, wall time, steps and cells, the error against the
grid limit Q0 of python/silofoam/discretisation.py (Richardson over the
uniform levels and the graded 16-cell level, docs/accuracy.md), marks the
points on the front (no other point both faster and more accurate), and
writes docs/accuracy-per-second.md and docs/accuracy-per-second.png.

Configurations: the uniform presets (coarse, standard; fine with
--only fine), the graded meshes with the viscous-limited PISO scheme
(linear face viscosity), the graded meshes with the converged scheme at a
fixed dt (SIMPLEC, 4 outer iterations, both-sides diffusion, harmonic face
viscosity; presets converged8 and converged16), and with the courant
scheme (the same with the zero wall traction of the transpose term, no
time-derivative flux correction and dt by maxCo up to 0.025; presets
fast, courant32 and courant48; accurate is 40 orifice cells with 8
outer iterations; docs/numerics.md "2026-12-15" to "2026-12-19").
Studies, run only with --only (docs/accuracy.md "The families' limits",
docs/numerics.md "2026-12-19"): linear16 … linear48 (the uniform presets'
linear face viscosity on graded meshes), accurate20/30/60 (accurate's
scheme at other orifice cells), accurate60_outer16 and the maxDeltaT 0.01
checks at 32 cells; their entries that differ from the preset's are
appended to its files after silomesh.

--smoke: one graded case of 4 orifice cells to t = 1 (fit over
t >= 0.5) in benchmarks/_work/smoke_accuracy_per_second, table there.
Wall times depend on the machine's load: run it on an idle machine.
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "python"))
from silofoam import case as silocase  # noqa: E402

WORK = os.path.join(ROOT, "benchmarks", "_work", "accuracy_per_second")
RESULTS = os.path.join(ROOT, "benchmarks", "results",
                       "accuracy_per_second.json")
OUT = os.path.join(ROOT, "docs")
END, SKIP = 16.0, 8.0
#: the day a new result is recorded under (the table shows it: wall times
#: measured on different days had different machine loads); the kept rows
#: name the commit of their batch beside the date
MEASURED_ON = time.strftime("%Y-%m-%d")

GRADED = "bulkCellSize 3.125;\nrefinementMargin 9.375;\nexpansionRatio 1.15;\n"

#: name: (siloDict resolution lines, label[, numerics]); the numerics are
#: the preset's, or with explicit graded entries the scheme's
#: (silofoam.case.set_scheme: viscousLimit unless numerics has 'scheme'),
#: with numerics' other entries {file: {entry: value}} set over them
COURANT, CONVERGED = {"scheme": "courant"}, {"scheme": "converged"}
CONFIGS = {
    "coarse": ("preset coarse;\n", "uniform N = 96 (preset coarse)"),
    "standard": ("preset standard;\n", "uniform N = 128 (preset standard)"),
    "fine": ("preset fine;\n", "uniform N = 192 (preset fine)"),
    "graded8": ("preset graded8;\n", "graded n = 8, PISO (graded8)"),
    "graded12": ("orificeCells 12;\n" + GRADED, "graded n = 12, PISO"),
    "graded16": ("preset graded16;\n", "graded n = 16, PISO (graded16)"),
    "converged8": ("preset converged8;\n",
                   "converged n = 8, dt 0.0125 (preset converged8)"),
    "converged12": ("orificeCells 12;\n" + GRADED,
                    "converged n = 12, dt 0.0125", CONVERGED),
    "converged16": ("preset converged16;\n",
                    "converged n = 16, dt 0.0075 (preset converged16)"),
    "fast": ("preset fast;\n", "courant n = 16 (preset fast)"),
    "courant24": ("orificeCells 24;\n" + GRADED, "courant n = 24", COURANT),
    "courant32": ("preset courant32;\n", "courant n = 32 (preset courant32)"),
    "courant48": ("preset courant48;\n", "courant n = 48 (preset courant48)"),
    "accurate": ("preset accurate;\n",
                 "courant n = 40, 8 outer iterations (preset accurate)"),
}
#: the accurate preset's scheme (8 outer iterations) at other orifice
#: resolutions: its own Richardson series with accurate's 40 cells
for _n in (20, 30, 60):
    CONFIGS["accurate%d" % _n] = (
        "preset accurate;\norificeCells %d;\n" % _n,
        "courant n = %d, 8 outer iterations" % _n)
#: 60 cells with 16 outer iterations: is the 60-cell level's drop the
#: fixed outer-iteration count's?
CONFIGS["accurate60_outer16"] = (
    CONFIGS["accurate60"][0], "courant n = 60, 16 outer iterations",
    {"fvSolution": {"PIMPLE": {"nOuterCorrectors": 16}}})
#: the uniform family's discretisation on graded meshes: the courant
#: scheme with the linear face viscosity of the uniform presets, at
#: orifice resolutions no uniform mesh reaches (orifice-resolving meshes:
#: why the two families' Q0 differ)
LINEAR = dict(COURANT, fvSchemes={"interpolationSchemes":
                                  {"interpolate(muEff)": "linear"}})
for _n in (16, 24, 32, 48):
    CONFIGS["linear%d" % _n] = (
        "orificeCells %d;\n" % _n + GRADED,
        "linear face viscosity, courant n = %d" % _n, LINEAR)
#: n = 32 at about the step that maxCo 0.5 sets at n = 48 (1259 steps
#: against 652): the step's share of the 32 -> 48 increments
DT32 = {"controlDict": {"maxDeltaT": 0.01}}
CONFIGS["linear32_dt0.01"] = (
    CONFIGS["linear32"][0], "linear face viscosity, courant n = 32, "
    "maxDeltaT 0.01", dict(LINEAR, **DT32))
CONFIGS["courant32_dt0.01"] = ("preset courant32;\n",
                               "courant n = 32, maxDeltaT 0.01", DT32)
def _numerics(name):
    return CONFIGS[name][2] if len(CONFIGS[name]) > 2 else {}


#: run by default: not fine (half an hour: --only fine) and not the
#: studies above (--only linear16,...)
DEFAULT = [k for k in CONFIGS if k != "fine"
           and not set(_numerics(k)) - {"scheme"}
           and not re.match(r"accurate\d", k)]
SILOS = {2: "twoOrifice", 1: "singleOrifice"}


def sub_once(path, pattern, repl):
    """Replace the single match of pattern (multi-line) in the file."""
    with open(path) as f:
        text = f.read()
    new, n = re.subn(pattern, repl, text, flags=re.M)
    if n != 1:
        raise RuntimeError("%s: %r matched %d times" % (path, pattern, n))
    with open(path, "w") as f:
        f.write(new)


def prepare(case, orifices, resolution, numerics, end, uniform=False):
    """The tutorial with the given siloDict resolution lines (instead of
    its preset) and numerics (CONFIGS; uniform: the mesh is cellsAcross),
    run to end and written there only."""
    shutil.rmtree(case, ignore_errors=True)
    src = os.path.join(ROOT, "tutorials", "silo", SILOS[orifices])
    for d in ("system", "constant", "0.orig"):
        shutil.copytree(os.path.join(src, d), os.path.join(case, d))
    preset = re.match(r"preset (\w+);", resolution)
    if preset:
        silocase.set_preset(case, preset.group(1))
    else:
        silocase.set_scheme(case, numerics.get("scheme", "viscousLimit"),
                            uniform=uniform)
    sub_once(os.path.join(case, "system", "siloDict"), r"^preset\s+\w+;",
             resolution.rstrip("\n"))
    for file, entries in numerics.items():
        if file != "scheme":
            silocase.set_entries(case, file, entries)
    ctrl = os.path.join(case, "system", "controlDict")
    sub_once(ctrl, r"^endTime\s+\S+;", "endTime %g;" % end)
    sub_once(ctrl, r"^writeInterval\s+\S+;", "writeInterval %g;" % end)


def run_logged(cmd, case, log):
    """Run cmd in case with its output in case/log; raise if it fails."""
    with open(os.path.join(case, log), "w") as f:
        r = subprocess.run(cmd, cwd=case, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode:
        raise RuntimeError("%s failed in %s (see %s)"
                           % (" ".join(cmd), case, log))


def run_case(case, orifices, name):
    prepare(case, orifices, CONFIGS[name][0], _numerics(name), END)
    start = time.monotonic()
    run_logged([sys.executable, "-m", "silofoam.silomesh", "."], case,
         "log.silomesh")
    run_logged(["blockMesh"], case, "log.blockMesh")
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    run_logged(["setFields"], case, "log.setFields")
    run_logged(["granularInterFoam"], case, "log.granularInterFoam")
    run_logged(["siloFlowRate", ".", "--skip", "%g" % SKIP], case,
         "log.siloFlowRate")
    wall = time.monotonic() - start
    with open(os.path.join(case, "flowRate.json")) as f:
        fr = json.load(f)
    log = open(os.path.join(case, "log.granularInterFoam")).read()
    cells = int(re.search(r"nCells: (\d+)",
                          open(os.path.join(case, "log.blockMesh")).read())
                .group(1))
    result = {"name": name, "orifices": orifices, "Q_hat": fr["Q_hat"],
              "measured": MEASURED_ON,
              "steady": fr["steady"], "wall_s": round(wall, 1),
              "steps": len(re.findall(r"(?m)^Time = ", log)),
              "cells": cells}
    results = load()
    results["%s/%s" % (SILOS[orifices], name)] = result
    os.makedirs(os.path.dirname(RESULTS), exist_ok=True)
    with open(RESULTS, "w") as f:
        json.dump(results, f, indent=1, sort_keys=True)
        f.write("\n")
    return result


def load():
    """The kept results, by '<silo>/<name>'."""
    if not os.path.isfile(RESULTS):
        return {}
    with open(RESULTS) as f:
        return json.load(f)


def run(args):
    if args.smoke and os.path.isfile(RESULTS):  # a smoke run keeps nothing
        os.remove(RESULTS)
    names = args.only.split(",") if args.only else DEFAULT
    for n in names:
        if n not in CONFIGS:
            print("unknown configuration %r; allowed: %s"
                  % (n, ", ".join(CONFIGS)), file=sys.stderr)
            return 2
    for orifices in args.orifices:
        for name in names:
            case = os.path.join(WORK, SILOS[orifices], name)
            if "%s/%s" % (SILOS[orifices], name) in load():
                print("kept %s/%s" % (SILOS[orifices], name))
                continue
            r = run_case(case, orifices, name)
            print("%s/%s: Q_hat %.3f, %.0f s, %d steps, %d cells"
                  % (SILOS[orifices], name, r["Q_hat"], r["wall_s"],
                     r["steps"], r["cells"]), flush=True)
    return 0


def collect():
    kept = load()
    return [kept["%s/%s" % (silo, name)] for silo in SILOS.values()
            for name in CONFIGS if "%s/%s" % (silo, name) in kept]


def front(rows):
    """Names of the rows no other row beats in both error and wall time."""
    best = set()
    for r in rows:
        if not any(o["wall_s"] <= r["wall_s"] and o["error"] < r["error"]
                   or o["wall_s"] < r["wall_s"] and o["error"] <= r["error"]
                   for o in rows if o is not r):
            best.add(r["name"])
    return best


def table(args):
    from silofoam import discretisation as disc
    q0 = {2: (disc.Q0_TWO, disc.DQ0_TWO), 1: (disc.Q0_ONE, disc.DQ0_ONE)}
    rows = collect()
    lines = ["<!-- generated by benchmarks/accuracy_per_second.py table -->",
             "", "# Error against wall time", "",
             "Serial, t = 0 … %g from rest, Q̂ over t ≥ %g; wall time from "
             "the empty case to the number (mesh, fill, run, fit). Error "
             "against the grid limit Q₀ (docs/accuracy.md). **Bold**: on "
             "the front (no other point is both faster and more accurate). "
             "Measured: the day (and the commit of the batch) that measured "
             "the row; the machine's load differed between batches (about "
             "1.4× in the fast preset's time), so compare wall times within "
             "a batch."
             % (END, SKIP), ""]
    summary = {}
    for orifices, silo in SILOS.items():
        mine = [r for r in rows if r["orifices"] == orifices]
        if not mine:
            continue
        Q0, dQ0 = q0[orifices]
        for r in mine:
            r["error"] = abs(r["Q_hat"] / Q0 - 1)
        best = front(mine)
        lines += ["## %s (Q₀ = %.1f ± %.1f)" % (silo, Q0, dQ0), "",
                  "| configuration | cells | steps | Q̂ | error | wall s "
                  "| measured |", "|---|---|---|---|---|---|---|"]
        for r in sorted(mine, key=lambda r: r["wall_s"]):
            label = CONFIGS[r["name"]][1]
            if r["name"] in best:
                label = "**%s**" % label
            lines.append("| %s | %d | %d | %.2f | %.1f %% | %.0f | %s |"
                         % (label, r["cells"], r["steps"], r["Q_hat"],
                            100 * r["error"], r["wall_s"],
                            r.get("measured", "")))
        lines.append("")
        summary[silo] = mine
    with open(os.path.join(OUT, "accuracy-per-second.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))
    if summary:
        plot(summary)
    return 0


def plot(summary):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for silo, mine in summary.items():
        for family, marker in (("uniform", "s"), ("graded", "o"),
                               ("converged", "^"), ("courant", "D"),
                               ("linear", "v")):
            pts = [r for r in mine
                   if CONFIGS[r["name"]][1].startswith(family)]
            if pts:
                ax.loglog([r["wall_s"] for r in pts],
                          [100 * r["error"] for r in pts], marker,
                          label="%s, %s" % (silo, family))
                for r in pts:
                    ax.annotate(r["name"], (r["wall_s"], 100 * r["error"]),
                                fontsize=6)
    for target, t in ((5, 95), (2, 900)):
        ax.plot([t], [target], "k*")
    ax.set_xlabel("wall time [s], serial")
    ax.set_ylabel(r"$|\hat Q - Q_0|/Q_0$ [%]")
    ax.set_title("stars: the orifice-resolving mesh targets (5 % in 95 s, 2 % in 15 min)",
                 fontsize=8)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "accuracy-per-second.png"), dpi=90)


def smoke():
    """A tiny graded case of its own (--smoke)."""
    global WORK, OUT, END, SKIP, RESULTS
    WORK = os.path.join(ROOT, "benchmarks", "_work",
                        "smoke_accuracy_per_second")
    OUT = WORK
    RESULTS = os.path.join(WORK, "results.json")
    os.makedirs(OUT, exist_ok=True)
    END, SKIP = 1.0, 0.5
    CONFIGS.clear()
    CONFIGS["graded4"] = ("orificeCells 4;\n" + GRADED, "graded n = 4, PISO")
    CONFIGS["converged4"] = ("orificeCells 4;\n" + GRADED,
                             "converged n = 4", CONVERGED)
    DEFAULT[:] = ["graded4", "converged4"]


def main(argv=None):
    ap = argparse.ArgumentParser(prog="accuracy_per_second.py")
    ap.add_argument("mode", choices=("run", "table"))
    ap.add_argument("--only", default=None,
                    help="comma-separated configurations (default: all "
                    "but fine)")
    ap.add_argument("--orifices", type=int, choices=(1, 2), default=None,
                    help="one silo only (default: both)")
    ap.add_argument("--smoke", action="store_true",
                    help="one tiny case in benchmarks/_work (see above)")
    a = ap.parse_args(argv)
    a.orifices = [a.orifices] if a.orifices else [2, 1]
    if a.smoke:
        smoke()
        a.orifices = [2]
    return run(a) if a.mode == "run" else table(a)


if __name__ == "__main__":
    sys.exit(main() or 0)
