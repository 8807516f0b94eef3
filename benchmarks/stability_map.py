# SPDX-License-Identifier: GPL-3.0-or-later
"""Stability map of granularInterFoam at the extremes (docs/stability.md).

One axis at a time from the two-orifice silo of a preset (coarse N = 96,
standard N = 128, or fast: graded, 16 cells across each orifice, the
courant scheme; medium friction, etaMax 1800, t = 0 ... END from rest):
friction beyond high, Hele-Shaw F up to 2/15 per d (the paper's 2) and
beyond, nonlocal A up to 2, phiG up to 1, orifice width from 2 cells to
about 80 % of the silo, etaMax from 1e2 to 1e5, time steps beyond the
controller's limits, and combinations.  Each run is classified:

  steady flow      finished, Q_hat >= 15 % of the base case
  creeping         finished, 1 % <= Q_hat < 15 % of the base case (the
                   capped-viscosity branch), fields bounded
  arrested/jammed  finished, Q_hat < 1 % of the base case, fields bounded
  diverged         stopped by the solution guard (non-zero exit); the
                   row gives the step it stopped at and the guard's
                   message (field, cell, position, time)

    /usr/bin/python3 benchmarks/stability_map.py [--preset standard|fast]
        [--jobs 2] [--only NAME,...] [--table]
    /usr/bin/python3 benchmarks/stability_map.py --smoke

writes benchmarks/_work/stability[_standard]/<name>/ (each with row.json,
so that separate processes may run different cases) and
docs/stability-table[-standard].md.  --smoke runs the base case and the
absurd fixed step (stopped by the guard) on a 32-cell silo, the base to
t = 0.1 (the table in its work
folder, not docs/): a check that the map still runs, in seconds.
"""

import argparse
import concurrent.futures as cf
import json
import os
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "python"))

from silofoam import case as silocase, flowrate  # noqa: E402
from silofoam.foamfield import read_internal_scalar  # noqa: E402

#: preset: (work folder, table, cells across the silo; None: graded)
PRESETS = {
    "coarse": ("stability", "stability-table.md", 96),
    "standard": ("stability_standard", "stability-table-standard.md", 128),
    "fast": ("stability_fast", "stability-table-fast.md", None),
    "smoke": ("smoke_stability", None, 32),
}
SILO_WIDTH = 150.0      # the tutorials' siloWidth in d

# name: (axis, tutorial, end time, edits)
#   edits: list of (file, regex, replacement)
FRICTION = lambda ms, dm: [("constant/transportProperties",  # noqa: E731
                            r"(?m)^(\s+mu_s\s+)[^;]+;", r"\g<1>%r;" % ms),
                           ("constant/transportProperties",
                            r"(?m)^(\s+dmu\s+)[^;]+;", r"\g<1>%r;" % dm)]
WALL = lambda F: [("constant/granularProperties",  # noqa: E731
                   r"(?ms)^(wallFriction\s*\{\s*)type\s+none;",
                   r"\g<1>type HeleShaw; F %r;" % F)]
NONLOCAL = lambda A: [("constant/transportProperties",  # noqa: E731
                       r"transportModel\s+muI;",
                       "transportModel nonlocalFluidity;"),
                      ("constant/transportProperties",
                       r"(?m)^(\s+A\s+)[^;]+;", r"\g<1>%r;" % A)]
DILATANCY = lambda g: [("constant/granularProperties",  # noqa: E731
                        r"(?ms)^(dilatancy\s*\{\s*)type\s+none;",
                        r"\g<1>type linear; phiMax 0.6; phiMin 0.2; "
                        "phiG %r; relaxation 5;" % g)]
WIDTH = lambda w: [("system/siloDict",  # noqa: E731
                    r"(?m)^(orificeWidth\s+)[^;]+;", r"\g<1>%r;" % w)]
WIDTH_CELLS = lambda n: lambda N: WIDTH(n * SILO_WIDTH / N)  # noqa: E731
ETA = lambda e: [("constant/transportProperties",  # noqa: E731
                  r"(?m)^(\s+etaMax\s+)[^;]+;", r"\g<1>%r;" % e)]
#: a controlDict entry over the preset's (silofoam.case.set_entries)
CONTROL = lambda k, v: [("system/controlDict", None, {k: v})]  # noqa: E731
FIXED_DT = lambda dt: [("system/controlDict",  # noqa: E731
                        r"(?m)^adjustTimeStep\s+yes;", "adjustTimeStep no;"),
                       ("system/controlDict", r"(?m)^deltaT\s+[^;]+;",
                        "deltaT %r;" % dt)]

CASES = {
    "base": ("base", "twoOrifice", 8, []),
    # (friction_low/high, F_paper0.5, A_0.5 and phiG_0.4 are the dip
    # sweeps' standard runs; the map keeps the extremes)
    "friction_extreme": ("friction (mu_s, dmu)", "twoOrifice", 8,
                         FRICTION(1.0, 0.7)),
    "F_paper2": ("wall friction F [1/d]", "twoOrifice", 8, WALL(2 / 15)),
    "F_1": ("wall friction F [1/d]", "twoOrifice", 8, WALL(1.0)),
    "A_2": ("nonlocal A", "twoOrifice", 8, NONLOCAL(2.0)),
    "phiG_1": ("dilatancy phiG", "twoOrifice", 8, DILATANCY(1.0)),
    "W_2cells": ("orifice width (single)", "singleOrifice", 8,
                 WIDTH_CELLS(2)),
    # 76 of 96 or 102 of 128 cells: 79 % and 80 % of the silo
    "W_79pct": ("orifice width (single)", "singleOrifice", 4,
                lambda N: WIDTH_CELLS(2 * round(0.4 * N))(N)),
    "etaMax_1e2": ("etaMax", "twoOrifice", 8, ETA(1e2)),
    "etaMax_1e5": ("etaMax", "twoOrifice", 0.5, ETA(1e5)),
    "viscousNo_100": ("time step", "twoOrifice", 8,
                      CONTROL("maxViscousNo", 100)),
    "maxCo_5": ("time step", "twoOrifice", 8,
                CONTROL("maxCo", 5) + CONTROL("maxAlphaCo", 5)),
    # beyond the controller: a fixed step of maxDeltaT (about 20 times the
    # viscous limit at N = 128), and an absurd one the guard must stop
    "fixed_dt_0.05": ("time step (fixed)", "twoOrifice", 8, FIXED_DT(0.05)),
    "fixed_dt_5": ("time step (fixed)", "twoOrifice", 500, FIXED_DT(5.0)),
    "all_three": ("combination", "twoOrifice", 8,
                  WALL(1 / 30) + DILATANCY(0.2) + NONLOCAL(0.5)),
    "friction_extreme_F_paper2": ("combination", "twoOrifice", 8,
                                  FRICTION(1.0, 0.7) + WALL(2 / 15)),
    "A_2_phiG_1": ("combination", "twoOrifice", 8,
                   NONLOCAL(2.0) + DILATANCY(1.0)),
    # the graded preset's own versions of the cases above that need a
    # uniform mesh or the viscous-number limit: the narrow opening as the
    # standard map's (2.34 d, 16 cells of 0.15 d), and 4 times the
    # courant scheme's dt cap (the free-surface limit, docs/numerics.md
    # "2026-12-15"); the 80 % opening needs orifice cells larger than the
    # bulk cells, which silomesh refuses
    "W_2.34d": ("orifice width (single)", "singleOrifice", 8,
                WIDTH(2.34375)),
    "maxDeltaT_0.1": ("time step", "twoOrifice", 8,
                      CONTROL("maxDeltaT", 0.1)),
}
#: the cases of a uniform-mesh map only, and of a graded one only
UNIFORM_ONLY = ("W_2cells", "W_79pct", "viscousNo_100")
GRADED_ONLY = ("W_2.34d", "maxDeltaT_0.1")


def map_cases(preset):
    """The names of the cases of PRESET's map, in the order of CASES."""
    skip = GRADED_ONLY if PRESETS[preset][2] else UNIFORM_ONLY
    return [n for n in CASES if n not in skip]


def edit(case, rel, pattern, repl):
    path = os.path.join(case, rel)
    with open(path) as f:
        s = f.read()
    s2, n = re.subn(pattern, repl, s)
    if n != 1:
        raise RuntimeError("%s: %r matched %d times" % (path, pattern, n))
    with open(path, "w") as f:
        f.write(s2)


def prepare_case(name, preset, case, end=None):
    """Copy the tutorial of case NAME to CASE at PRESET, apply its edits and
    write the mesh dictionaries (silomesh); the edits must each match once.
    END replaces the map's end time."""
    axis, tutorial, map_end, edits = CASES[name]
    end = map_end if end is None else end
    cells = PRESETS[preset][2]
    if callable(edits):
        edits = edits(cells)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "tutorials", "silo", tutorial), case)
    if preset == "smoke":
        edit(case, "system/siloDict", r"(?m)^preset\s+\w+;",
             "cellsAcross %d;" % cells)
        silocase.set_scheme(case, "viscousLimit")
    else:
        silocase.set_preset(case, preset)
    edit(case, "system/controlDict", r"(?m)^endTime\s+[^;]+;",
         "endTime %r;" % end)
    edit(case, "system/controlDict", r"(?m)^writeFormat\s+\w+;",
         "writeFormat ascii;")        # last_alpha_range reads ascii
    for rel, pat, rep in edits:         # geometry first: silomesh reads it
        if rel == "system/siloDict":
            edit(case, rel, pat, rep)
    subprocess.run(". %s/etc/bashrc; cd %s; /usr/bin/python3 -m "
                   "silofoam.silomesh . > log.silomesh 2>&1" % (ROOT, case),
                   shell=True, executable="/bin/bash", check=True)
    for rel, pat, rep in edits:
        if rel != "system/siloDict" and pat is None:
            silocase.set_entries(case, os.path.basename(rel), rep)
        elif rel != "system/siloDict":
            edit(case, rel, pat, rep)


def last_alpha_range(case):
    """(min, max) of alpha.grains at the latest written time."""
    times = [d for d in os.listdir(case)
             if re.fullmatch(r"[0-9.e+-]+", d) and d != "0"]
    if not times:
        return None
    last = max(times, key=float)
    a = read_internal_scalar(os.path.join(case, last, "alpha.grains"))
    return float(a.min()), float(a.max())


def run_case(name, preset, case=None, end=None):
    """Set up, run and measure case NAME at PRESET (in CASE, to END: the
    map's folder and end time unless given); returns its row."""
    axis, tutorial, map_end, _ = CASES[name]
    end = map_end if end is None else end
    if case is None:
        case = os.path.join(ROOT, "benchmarks", "_work", PRESETS[preset][0],
                            name)
    prepare_case(name, preset, case, end)
    sh = ". %s/etc/bashrc; cd %s; " % (ROOT, case)
    subprocess.run(sh + "blockMesh > log.blockMesh 2>&1 && rm -rf 0 && "
                   "cp -r 0.orig 0 && setFields > log.setFields 2>&1",
                   shell=True, executable="/bin/bash", check=True)
    t0 = time.time()
    proc = subprocess.run(sh + "granularInterFoam > log.granularInterFoam "
                          "2>&1", shell=True, executable="/bin/bash")
    wall = time.time() - t0
    log = open(os.path.join(case, "log.granularInterFoam")).read()
    steps = len(re.findall(r"(?m)^Time = ", log))
    row = {"name": name, "axis": axis, "end": end, "exit": proc.returncode,
           "steps": steps, "wall_s": round(wall, 1)}
    m = re.search(r"Numerical trouble at time (\S+) \(time index (\d+)\):"
                  r"\n\s*(.*)\n\s*(.*)", log)
    if proc.returncode:
        row["class"] = "diverged" if m else "failed"
        row["message"] = ("t = %s (step %s): %s, %s"
                          % (m.group(1), m.group(2), m.group(3).strip(),
                             m.group(4).strip()) if m else log[-300:])
    else:
        outlets = (["outletLeft", "outletRight"] if tutorial == "twoOrifice"
                   else ["outlet"])
        res, _ = flowrate.analyse(case, outlets, t_skip=min(2.0, end / 2))
        row.update(Q_hat=round(res["Q_hat"], 3), steady=res["steady"],
                   mass_balance=res["mass_balance_rel_error"],
                   alpha_range=last_alpha_range(case))
    with open(os.path.join(case, "row.json"), "w") as f:
        json.dump(row, f, indent=1)
    return row


def classify(rows):
    base = next((r for r in rows if r["name"] == "base"), None)
    q0 = base.get("Q_hat") if base else None
    for r in rows:
        if r.get("class") in ("diverged", "failed"):
            continue
        if q0 and r["Q_hat"] < 0.01 * q0:
            r["class"] = "arrested/jammed"
        elif q0 and r["Q_hat"] < 0.15 * q0:
            r["class"] = "creeping (bounded, Q < 15 % of base)"
        else:
            r["class"] = "steady flow" if r["steady"] else "flow (unsteady)"
    return rows


def note(r):
    """The last column: the guard's message, or the mass balance and the
    final range of alpha."""
    if "message" in r:
        return r["message"].replace("|", "\\|")     # a table cell
    s = "mass balance %.1e" % r.get("mass_balance", float("nan"))
    if r.get("alpha_range"):
        s += ", α in [%.2g, %.6g]" % tuple(r["alpha_range"])
    return s


def write_table(rows, path):
    with open(path, "w") as f:
        f.write("| case | axis | t_end | class | Q̂ (t ≥ 2) | steps | "
                "wall s | note |\n|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            f.write("| %s | %s | %g | %s | %s | %d | %.0f | %s |\n"
                    % (r["name"], r["axis"], r["end"], r["class"],
                       "%.3f" % r["Q_hat"] if "Q_hat" in r else "—",
                       r["steps"], r["wall_s"], note(r)))


def stored_rows(work):
    """The rows of the cases that have finished, in the order of CASES."""
    rows = []
    for name in CASES:
        path = os.path.join(work, name, "row.json")
        if os.path.exists(path):
            with open(path) as f:
                rows.append(json.load(f))
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--preset", choices=sorted(set(PRESETS) - {"smoke"}),
                    default="coarse")
    ap.add_argument("--smoke", action="store_true")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--only", default=None)
    ap.add_argument("--table", action="store_true",
                    help="only rewrite the table from the stored rows")
    a = ap.parse_args(argv)
    ends = {}               # end time per case; the map's by default
    if a.smoke:             # the guard stops fixed_dt_5 at its first step
        a.preset, a.only, ends = "smoke", "base,fixed_dt_5", {"base": 0.1}
    names = a.only.split(",") if a.only else map_cases(a.preset)
    unknown = [n for n in names if n not in CASES]
    if unknown:
        ap.error("unknown case(s) %s; known: %s"
                 % (", ".join(unknown), ", ".join(CASES)))
    work_name, table, _ = PRESETS[a.preset]
    work = os.path.join(ROOT, "benchmarks", "_work", work_name)
    if a.smoke:
        shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work, exist_ok=True)
    table = os.path.join(work, "stability-table.md") if table is None \
        else os.path.join(ROOT, "docs", table)

    def finish():
        write_table(classify(stored_rows(work)), table)

    if a.table:
        finish()
        return 0
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        for r in pool.map(lambda n: run_case(n, a.preset, end=ends.get(n)),
                          names):
            print(json.dumps(r), flush=True)
            finish()          # the table is kept up to date as cases finish
    return 0


if __name__ == "__main__":
    sys.exit(main())
