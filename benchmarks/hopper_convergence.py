#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The conical hopper's half-angle sweep against its cells, its outer
iterations and the eta cap.

    benchmarks/hopper_convergence.py run   [--only LEVEL,...] [--jobs 2]
    benchmarks/hopper_convergence.py table

LEVELS: the half-angle sweep (15, 30, 45, 60 degrees; D_s = 60 d,
H = 200 d, fill 180 d, D = 9.375 d, medium friction, noSlip walls, t = 0
... 16 from rest, Q_hat over t >= 8) at the accurate preset's scheme
(courant, 8 outer iterations per step) with n = 16 ... 48 cells across the
orifice, for each muI etaMaxCap (min, the default, and harmonic), plus
checks of the outer loop: 16 iterations (min at n = 48, harmonic at
n = 40), and the 4 iterations of the fast / courant32 / courant48 presets
at n = 40 (min), which put the hopper on another state (docs/numerics.md
"2026-12-20"), and of the time step: the largest step 0.025 divided by
2, 4 and 8 (harmonic at n = 16), by 2 at n = 32 and with
min at n = 16, which moves the hopper's flow rate by tens of per cent
("2026-12-20").  RELAXED: the 2026-12-21 series with the viscosity relaxed
between 32 outer iterations (the conicalHopper tutorial's loop since
2026-12-21), n = 16, 32, 48; 15 degrees relaxed by 0.2 (which silomesh
asks below 30 degrees), and 64-iteration checks at 30 and 15 degrees.
FLAT: the flat-bottomed cylinder of the same size (a
blockMesh wedge, the graded entries with expansion ratio 1.3, as the
presets' margins do not fit D_s = 60 d), which a 60-degree hopper should
approach.

run: every missing case, under run/sweeps/hopper_convergence/<level>, by
silofoam.sweep (hoppers) or built here (flat), --jobs at a time; each
finished case's numbers (Q_hat, window halves, mass balance, solver wall
time, outer iterations per step and the mean last-iteration residuals of
its last 300 steps) are merged into benchmarks/results/
hopper_convergence.json, which is committed: `table` needs no cases.
table: docs/hopper-table.md from that file, with a Richardson fit
(Q = Q0 - c dx^p, least squares; order 1 where the free order is not
determined) over the 8-iteration levels n >= 24.

--smoke: the 30-degree hopper at n = 8, 12, 16 and the flat cylinder at
n = 8, to t = 1 (fit t >= 0.5), in benchmarks/_work/
smoke_hopper_convergence with its own results file and table: checks
that the study still runs, in seconds.

Wall times are measured with two runs sharing the 2 cores.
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

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "python"))
sys.path.insert(0, os.path.join(ROOT, "benchmarks"))
from accuracy_study import first_order, richardson, well_posed  # noqa: E402
from silofoam import case as silocase, sweep  # noqa: E402
from silofoam.silodict import GRADED_PRESET  # noqa: E402

WORK = os.path.join(ROOT, "run", "sweeps", "hopper_convergence")
RESULTS = os.path.join(ROOT, "benchmarks", "results",
                       "hopper_convergence.json")
TABLE = os.path.join(ROOT, "docs", "hopper-table.md")
ANGLES = (15, 30, 45, 60)
ORIFICE = 9.375
#: the 8-iteration grid series (the accurate preset's scheme)
GRID = (16, 24, 32, 40, 48)
#: the muI etaMaxCap of each series: min (the default) and harmonic
CAPS = ("min", "harmonic")
#: the flat cylinder's levels (8 outer iterations) of each cap
FLAT = (24, 32, 40)
#: the flat cylinder's time-step check: (cap, n, largest dt)
FLAT_DT = (("harmonic", 24, 0.0125),)
#: the Richardson fit's levels
FIT_FROM = 24
#: the runs' end and the start of the fit window
END_TIME, SKIP = 16.0, 8.0
#: the presets' largest time step (accurate's maxDeltaT)
DT = 0.025
#: name: (cells across the orifice, outer iterations, etaMaxCap, largest
#: time step, what it checks, ddtFluxCorrection)
LEVELS = {}
#: the full flux correction's levels (2026-12-20): (n, largest dt)
FULL = ((16, DT), (16, 0.00625), (32, DT), (32, 0.0125))
#: the relaxed loop's levels (2026-12-21): name -> (n, outer iterations,
#: the viscosity's relaxation factor, half-angles); harmonic cap, the full
#: flux correction, the presets' step
RELAXED = {}
#: the flat cylinder's relaxed levels: (n, relaxation factor), and their
#: outer iterations
FLAT_RELAXED = ((16, 0.3), (32, 0.3), (48, 0.3))
FLAT_RELAXED_OUTER = 32


def relaxed_name(n, factor, outer=32):
    """The level (and flat case) name of the loop relaxed by factor."""
    return "relaxed%s_n%d%s" % ("" if factor == 0.3 else "%g" % factor, n,
                                "" if outer == 32 else "_outer%d" % outer)


def _relaxed_levels():
    RELAXED.clear()
    for n, angles in ((16, ANGLES), (32, ANGLES), (48, (30, 45, 60))):
        RELAXED[relaxed_name(n, 0.3)] = (n, 32, 0.3, angles)
    for n in (16, 32, 48):
        RELAXED[relaxed_name(n, 0.2)] = (n, 32, 0.2, (15,))
    # the loop's check: 64 iterations
    for n in (16, 32, 48):
        RELAXED[relaxed_name(n, 0.3, 64)] = (n, 64, 0.3, (30,))
    RELAXED[relaxed_name(16, 0.2, 64)] = (16, 64, 0.2, (15,))


def _levels():
    """The study's levels: the grid series measured before 2026-12-20 of each cap
    and their checks, all without the time-derivative flux correction
    (none), and the 2026-12-20 series with the full one, silomesh's hopper
    default."""
    LEVELS.clear()
    for cap in CAPS:
        prefix = "" if cap == "min" else cap + "_"
        LEVELS.update((prefix + "n%d" % n, (n, 8, cap, DT, "grid series",
                                            "none"))
                      for n in GRID)
    LEVELS["n48_outer16"] = (48, 16, "min", DT, "outer iterations: 16",
                             "none")
    LEVELS["n40_outer4"] = (40, 4, "min", DT, "outer iterations: 4 (the "
                            "fast, courant32 and courant48 presets' count)",
                            "none")
    LEVELS["harmonic_n40_outer16"] = (40, 16, "harmonic", DT,
                                      "outer iterations: 16", "none")
    # the time step (2026-12-20): the same cases with dt halved
    for cap, n, dt in (("harmonic", 16, 0.0125), ("harmonic", 16, 0.00625),
                       ("harmonic", 16, 0.003125), ("harmonic", 32, 0.0125),
                       ("min", 16, 0.0125)):
        LEVELS[grid_name(cap, n) + "_dt%g" % dt] = (n, 8, cap, dt,
                                                     "time step: %g" % dt,
                                                     "none")
    for n, dt in FULL:
        LEVELS[full_name(n, dt)] = (n, 8, "harmonic", dt, "full flux "
                                    "correction", "full")


def full_name(n, dt):
    """The level name of the full flux correction at n cells and dt."""
    return "full_" + grid_name("harmonic", n) + (
        "" if dt == DT else "_dt%g" % dt)


def grid_name(cap, n):
    """The level (and flat case) name of cap's grid series at n cells."""
    return ("" if cap == "min" else cap + "_") + "n%d" % n


_levels()
_relaxed_levels()


def level_dir(name):
    return os.path.join(WORK, name)


def flat_name(cap, n, dt=None):
    """The flat case's name: its grid level, with _dt<dt> for a smaller
    largest step."""
    return grid_name(cap, n) + ("" if dt in (None, DT) else "_dt%g" % dt)


def flat_case(cap, n, dt=None):
    return os.path.join(WORK, "flat", flat_name(cap, n, dt))


def relaxed_argv(name):
    """silofoam.sweep's arguments of a relaxed level."""
    n, outer, factor, angles = RELAXED[name]
    return ["hopper", "--preset", "accurate", "--end-time", repr(END_TIME),
            "--skip", repr(SKIP), "--dir", level_dir(name), "--values",
            ",".join(str(a) for a in angles), "--orifice-cells", str(n),
            "--outer-iterations", str(outer), "--eta-relaxation",
            repr(factor), "--max-delta-t", repr(DT),
            "--ddt-flux-correction", "full", "--eta-max-cap", "harmonic"]


def relaxed_flat_case(n, factor):
    """The relaxed flat case with n cells, relaxed by factor."""
    return os.path.join(WORK, "flat", relaxed_name(n, factor))


def flat_cases(cap):
    """(cap, n, dt) of the flat cases run with flat_<cap>."""
    return [(cap, n, DT) for n in FLAT] + [c for c in FLAT_DT
                                           if c[0] == cap]


def sweep_argv(name):
    n, outer, cap, dt, _, ddt = LEVELS[name]
    argv = ["hopper", "--preset", "accurate", "--end-time", repr(END_TIME),
            "--skip", repr(SKIP), "--dir", level_dir(name), "--values",
            ",".join(str(a) for a in ANGLES)]
    if n != 40:
        argv += ["--orifice-cells", str(n)]
    # always given, so that each level's numbers do not change with the
    # conicalHopper tutorial the sweep copies (its step was 0.003125 in
    # 2026-12-20; its correction is silomesh's hopper default; since
    # 2026-12-21 it relaxes the viscosity by 0.3 with 32 outer iterations,
    # and these levels were measured without that relaxation)
    argv += ["--outer-iterations", str(outer), "--eta-relaxation", "1",
             "--max-delta-t", repr(dt), "--ddt-flux-correction", ddt]
    return argv + ["--eta-max-cap", cap]


#: the flat cylinder's cell growth away from the orifice: faster than the
#: presets' to fit D_s = 60 d
FLAT_EXPANSION = 1.3


def flat_mesh_entries(n):
    """siloDict's mesh entries of the flat-bottomed cylinder with n cells
    across the orifice: the presets' bulk cells and margin
    (silodict.GRADED_PRESET) and FLAT_EXPANSION (with the courant
    scheme's numerics, the case's includes).  Also
    benchmarks/hopper_time_step.sh's `flat`."""
    return ("orificeCells %d;\nbulkCellSize %r;\nrefinementMargin %r;\n"
            "expansionRatio %r;"
            % (n, GRADED_PRESET["bulkCellSize"],
               GRADED_PRESET["refinementMargin"], FLAT_EXPANSION))


def make_flat(case, n, cap="min", dt=None, outer=8, factor=None):
    """The cylinder tutorial as a D_s = 60 d flat-bottomed hopper (with
    the largest time step dt where it is not the presets'), with outer
    iterations per step and the viscosity relaxed by factor between them
    where it is given."""
    shutil.copytree(os.path.join(ROOT, "tutorials", "silo", "cylinder"),
                    case)
    path = os.path.join(case, "system", "siloDict")
    text = open(path).read()
    for key, value in (("siloWidth", "60"), ("siloHeight", "200"),
                       ("fillHeight", "180"),
                       ("orificeWidth", repr(ORIFICE))):
        text, k = re.subn(r"(?m)^(%s\s+)[^;]+;" % key, r"\g<1>%s;" % value,
                          text)
        assert k == 1, key
    text, k = re.subn(r"(?m)^preset\s+[^;]+;.*$", flat_mesh_entries(n), text)
    assert k == 1
    with open(path, "w") as f:
        f.write(text)
    silocase.set_scheme(case, "courant")
    silocase.set_entries(case, "fvSolution",
                         {"PIMPLE": {"nOuterCorrectors": outer}})
    if dt not in (None, DT):
        silocase.set_entries(case, "controlDict", {"maxDeltaT": dt})
    sweep.set_eta_max_cap(os.path.join(case, "constant",
                                       "transportProperties"), cap)
    if factor is not None:
        sweep.set_relaxation(os.path.join(case, "system", "fvSolution"),
                             factor)


def run_flat(cap_n_dt):
    """Run one flat case: (cap, n, dt), or ("relaxed", n, factor) for the
    harmonic cap with the relaxed loop."""
    cap, n, dt = cap_n_dt
    if cap == "relaxed":
        case = relaxed_flat_case(n, dt)
    else:
        case = flat_case(cap, n, dt)
    if os.path.exists(os.path.join(case, "flowRate.json")):
        return case, 0.0
    shutil.rmtree(case, ignore_errors=True)
    if cap == "relaxed":
        make_flat(case, n, "harmonic", None, FLAT_RELAXED_OUTER, dt)
    else:
        make_flat(case, n, cap, dt)
    sweep._edit(os.path.join(case, "system", "controlDict"), "endTime",
                repr(END_TIME))
    t0 = time.time()
    subprocess.run(["bash", "-c", sweep.case_script(case, 1, None, END_TIME,
                                                    SKIP)], check=True)
    return case, time.time() - t0


def measure(case):
    """The numbers of one finished case."""
    fr = json.load(open(os.path.join(case, "flowRate.json")))
    log = open(os.path.join(case, "log.granularInterFoam")).read()
    clock = re.findall(r"ClockTime = (\S+) s", log)
    outer = re.findall(r"^Outer iterations: (\d+) of \d+, residuals U (\S+),"
                       r" p_rgh (\S+), eta change (\S+)", log, re.M)
    last = np.array([[float(x) for x in o] for o in outer[-300:]])
    return {"Q_hat": fr["Q_hat"],
            "halves": [fr["Q_hat_first_half"], fr["Q_hat_second_half"]],
            "steady": fr["steady"],
            "mass_balance": fr["mass_balance_rel_error"],
            "wall_s": float(clock[-1]) if clock else None,
            "steps": len(outer),
            "outer_per_step": float(last[:, 0].mean()),
            "residual_U": float(last[:, 1].mean()),
            "residual_p_rgh": float(last[:, 2].mean()),
            "eta_change": float(last[:, 3].mean())}


def collect(results):
    levels = [(name, ANGLES) for name in LEVELS]
    levels += [(name, angles) for name, (_, _, _, angles) in RELAXED.items()]
    for name, angles in levels:
        for angle in angles:
            case = os.path.join(level_dir(name), "hopperHalfAngle_%g" % angle)
            if os.path.exists(os.path.join(case, "flowRate.json")):
                results.setdefault(name, {})[str(angle)] = measure(case)
    flat = [(flat_case(*c), flat_name(*c)) for cap in CAPS
            for c in flat_cases(cap)]
    flat += [(relaxed_flat_case(*nf), relaxed_name(*nf))
             for nf in FLAT_RELAXED]
    for case, name in flat:
        if os.path.exists(os.path.join(case, "flowRate.json")):
            results.setdefault("flat", {})[name] = measure(case)
    return results


def load():
    if os.path.exists(RESULTS):
        return json.load(open(RESULTS))
    return {}


def save(results):
    os.makedirs(os.path.dirname(RESULTS), exist_ok=True)
    with open(RESULTS, "w") as f:
        json.dump(results, f, indent=1, sort_keys=True)


FLAT_GROUPS = ["flat_" + cap for cap in CAPS] + ["flat_relaxed"]


def run(args):
    names = args.only.split(",") if args.only else \
        list(LEVELS) + list(RELAXED) + FLAT_GROUPS
    unknown = [m for m in names if m not in LEVELS and m not in RELAXED
               and m not in FLAT_GROUPS]
    if unknown:
        print("hopper_convergence: unknown level %s; allowed: %s"
              % (unknown[0], ", ".join(list(LEVELS) + list(RELAXED)
                                       + FLAT_GROUPS)), file=sys.stderr)
        return 2
    t0 = time.time()
    for name in names:
        if name in FLAT_GROUPS:
            cap = name[len("flat_"):]
            cases = [("relaxed",) + nf for nf in FLAT_RELAXED] \
                if cap == "relaxed" else flat_cases(cap)
            with cf.ThreadPoolExecutor(args.jobs) as ex:
                for case, wall in ex.map(run_flat, cases):
                    print("flat %s: %.0f s" % (case, wall), flush=True)
        elif sweep.main((relaxed_argv(name) if name in RELAXED
                         else sweep_argv(name)) + ["--jobs",
                                                   str(args.jobs)]):
            return 1
        save(collect(load()))
    print("hopper_convergence: %.0f s in all" % (time.time() - t0))
    return table(args)


def fit(levels):
    """Richardson over levels [(n, Q)]: (Q0, dQ0, p, dp, fixed order)."""
    dx = np.array([ORIFICE / n for n, _ in levels])
    q = np.array([v for _, v in levels])
    free = richardson(dx, q)
    if len(levels) == 3 or not well_posed(free):
        # three levels fix the free order exactly, without an error
        return first_order(dx, q) + (True,)
    return tuple(free) + (False,)


CAP_TITLE = {"min": "etaMaxCap min (the default: η = min(μ p/|γ̇|, "
                     "η_max))",
             "harmonic": "etaMaxCap harmonic (1/η = |γ̇|/(μ p) + "
                          "1/η_max)"}


def grid_lines(results, cap):
    """The grid-series table of one cap: Q_hat per angle and level, the
    Richardson limit and the flat cylinder."""
    grid = [n for n in GRID if grid_name(cap, n) in results]
    if not grid:
        return []
    lines = ["## Q̂ against the cells across the orifice: %s, 8 outer "
             "iterations, no flux correction (before 2026-12-20)"
             % CAP_TITLE[cap], "",
             "| θ | " + " | ".join("n = %d" % n for n in grid)
             + " | last step | Q₀ (Richardson, n ≥ %d) | order p | finest "
             "from Q₀ |" % FIT_FROM, "|---" * (len(grid) + 5) + "|"]
    for angle in ANGLES:
        row = [results[grid_name(cap, n)].get(str(angle)) for n in grid]
        cells = ["%.2f%s" % (r["Q_hat"], "" if r["steady"] else " †")
                 if r else "" for r in row]
        levels = [(n, r["Q_hat"]) for n, r in zip(grid, row)
                  if r and n >= FIT_FROM]
        extra = ["", "", "", ""]
        if len(levels) >= 2:
            extra[0] = "%+.1f %%" % (100 * (levels[-1][1] - levels[-2][1])
                                     / levels[-2][1])
        if len(levels) >= 3:
            Q0, dQ0, p, dp, fixed = fit(levels)
            extra[1:] = ["%.1f ± %.1f" % (Q0, dQ0),
                         "1 (fixed)" if fixed else "%.2f ± %.2f" % (p, dp),
                         "%+.1f %%" % (100 * (levels[-1][1] - Q0) / Q0)]
        lines.append("| %d° | " % angle + " | ".join(cells + extra) + " |")
    flat = results.get("flat", {})
    cells = [flat.get(grid_name(cap, n)) for n in grid]
    if any(cells):
        lines.append("| flat (blockMesh, expansion 1.3) | " + " | ".join(
            "%.2f" % r["Q_hat"] if r else "" for r in cells) + " | | | | |")
    return lines + ["", "Last step: the change from the second-finest "
                    "level to the finest.  Order 1 (fixed): the free-order "
                    "fit is not determined by these levels, or there are "
                    "three; Q₀ is then the first-order limit, an estimate, "
                    "not a bound, where the steps shrink more slowly than "
                    "first order.", ""]


def against_row(first, cap, n, setting, r, ref):
    """One row of the outer-loop and time-step tables: a case against the
    same cap and cells at 8 iterations and the presets' step (ref)."""
    diff = "%+.1f %%" % (100 * (r["Q_hat"] - ref["Q_hat"])
                         / ref["Q_hat"]) if ref else ""
    return ("| %s | %s | %d | %s | %.2f%s | %s | %.4f | %.3f | %.0f |"
            % (first, cap, n, setting, r["Q_hat"],
               "" if r["steady"] else " †", diff, r["residual_U"],
               r["eta_change"], r["wall_s"]))


def level_rows(results, checks):
    """against_row of every angle of the levels that checks(outer, dt)
    names (its setting column), in LEVELS' order."""
    rows = []
    for name, (n, outer, cap, dt, _, ddt) in LEVELS.items():
        setting = checks(outer, dt)
        if setting is None or ddt != "none" or name not in results:
            continue
        for angle in ANGLES:
            r = results[name].get(str(angle))
            if r:
                rows.append(against_row(
                    "%d°" % angle, cap, n, setting, r,
                    results.get(grid_name(cap, n), {}).get(str(angle))))
    return rows


def time_step_lines(results):
    """The time-step table: each dt level (and the flat cylinder's) against
    the same cap and cells at the presets' dt."""
    rows = level_rows(results, lambda outer, dt: None if dt == DT
                      else "%g" % dt)
    flat = results.get("flat", {})
    for cap, n, dt in FLAT_DT:
        r = flat.get(flat_name(cap, n, dt))
        if r:
            rows.append(against_row("flat", cap, n, "%g" % dt, r,
                                    flat.get(grid_name(cap, n))))
    if not rows:
        return []
    return ["", "## The time step (8 outer iterations, no flux correction: "
            "2026-12-20)", "",
            "| θ | cap | n | largest Δt | Q̂ | against Δt = %g at the same "
            "n and cap | mean last U residual | mean η change | wall s |"
            % DT, "|---|---|---|---|---|---|---|---|---|"] + rows


def full_lines(results):
    """the 2026-12-20 table: Q_hat with the full flux correction at each
    (n, dt) of FULL, the change with the step at each n and with the
    cells at the presets' step."""
    levels = [(n, dt) for n, dt in FULL if full_name(n, dt) in results]
    if not levels:
        return []
    cells = sorted({n for n, _ in levels})
    head = ["n = %d, Δt %g" % nd for nd in levels]
    head += ["Δt change, n = %d" % n for n in cells
             if sum(1 for m, _ in levels if m == n) == 2]
    grid = [(n, DT) for n in cells if (n, DT) in levels]
    if len(grid) == 2:
        head.append("n %d → %d at Δt %g" % (grid[0][0], grid[1][0], DT))
    head.append("mean η change")
    lines = ["## With the full flux correction (silomesh's hopper default "
             "since 2026-12-20), harmonic cap, 8 outer iterations", "",
             "| θ | " + " | ".join(head) + " |",
             "|---" * (len(head) + 1) + "|"]

    def change(a, b):
        return "%+.1f %%" % (100 * (b["Q_hat"] - a["Q_hat"]) / a["Q_hat"]) \
            if a and b else ""
    for angle in ANGLES:
        got = {nd: results[full_name(*nd)].get(str(angle)) for nd in levels}
        row = ["%.2f%s" % (r["Q_hat"], "" if r["steady"] else " †")
               if r else "" for r in got.values()]
        for n in cells:
            pair = [got[nd] for nd in levels if nd[0] == n]
            if len(pair) == 2:
                row.append(change(*pair))
        if len(grid) == 2:
            row.append(change(got[grid[0]], got[grid[1]]))
        etas = [r["eta_change"] for r in got.values() if r]
        row.append("%.3f … %.3f" % (min(etas), max(etas)) if etas else "")
        lines.append("| %d° | " % angle + " | ".join(row) + " |")
    return lines + ["", "Δt change: from the larger step to the smaller "
                    "at the same cells.  Mean η change: the range over "
                    "the levels of the largest relative change of η in a "
                    "step's last outer iteration (at 30° it stays at "
                    "0.04–0.06 with this correction at any step; at 45° "
                    "the loop converges and the flow rate still follows "
                    "the step; docs/numerics.md \"2026-12-20\").", ""]


#: a loop whose mean last-iteration eta change is above this has not
#: converged (2026-12-21, 30 degrees at n = 16: 1.7e-3 and below agree
#: within 0.8 %, 6.3e-3 is 4.7 % off)
LOOP_TOLERANCE = 5e-3


def pair_limit(coarse, fine):
    """The limit of Q_hat from two levels [(n, Q)], extrapolated with
    order 2 and order 1: (Q0 order 2, Q0 order 1)."""
    (n1, q1), (n2, q2) = coarse, fine
    return tuple(q2 + (q2 - q1) / ((n2 / n1) ** p - 1) for p in (2, 1))


def relaxed_lines(results):
    """the 2026-12-21 table: Q_hat of each angle and relaxation factor at
    each n of the relaxed levels, the change per refinement, the limit
    extrapolated from the two finest levels, the mean eta change and the
    flat cylinder."""
    grid = sorted({n for n, _, _, _ in RELAXED.values()})
    loops = sorted({(f, o) for _, o, f, _ in RELAXED.values()},
                   key=lambda fo: (-fo[0], fo[1]))
    rows = []
    for angle in ANGLES:
        for factor, outer in loops:
            got = [results.get(relaxed_name(n, factor, outer), {}).get(
                str(angle)) for n in grid]
            if any(got):
                rows.append(("%d°" % angle, factor, outer, got))
    flat = results.get("flat", {})
    got = [flat.get(relaxed_name(n, 0.3)) for n in grid]
    if any(got):
        rows.append(("flat (blockMesh, expansion 1.3)", 0.3,
                     FLAT_RELAXED_OUTER, got))
    if not rows:
        return []
    head = ["n = %d" % n for n in grid]
    head += ["n %d → %d" % nn for nn in zip(grid, grid[1:])]
    pair = len(grid) >= 2
    if pair:
        head.append("Q₀ from n = %d, %d (order 2 … 1)" % tuple(grid[-2:]))
    head.append("mean η change")
    lines = ["## The relaxed loop (2026-12-21): the viscosity relaxed by W "
             "between the outer iterations, harmonic cap, the full flux "
             "correction, Δt %g" % DT, "",
             "| θ | W | outer iterations | " + " | ".join(head) + " |",
             "|---" * (len(head) + 3) + "|"]
    for first, factor, outer, got in rows:
        cells = ["%.2f%s%s" % (r["Q_hat"], "" if r["steady"] else " †",
                               " ‡" if r["eta_change"] > LOOP_TOLERANCE
                               else "") if r else "" for r in got]
        for a, b in zip(got, got[1:]):
            cells.append("%+.1f %%" % (100 * (b["Q_hat"] - a["Q_hat"])
                                       / a["Q_hat"]) if a and b else "")
        if pair and got[-2] and got[-1] and max(
                r["eta_change"] for r in got[-2:]) <= LOOP_TOLERANCE:
            cells.append("%.1f … %.1f" % pair_limit(
                (grid[-2], got[-2]["Q_hat"]), (grid[-1], got[-1]["Q_hat"])))
        elif pair:
            cells.append("")
        etas = [r["eta_change"] for r in got if r]
        cells.append("%.1e … %.1e" % (min(etas), max(etas)))
        lines.append("| %s | %g | %d | " % (first, factor, outer)
                     + " | ".join(cells) + " |")
    return lines + ["", "W: the fvSolution relaxationFactors fields nu1 "
                    "(the conicalHopper tutorial's 0.3; below 30° "
                    "silomesh and the sweep take 0.2).  Mean η change: the "
                    "range over the levels of the largest relative change "
                    "of η in a step's last outer iteration, over the last "
                    "300 steps; ‡: above %g, the loop has not converged "
                    "(docs/numerics.md \"2026-12-21\"), and the value is "
                    "the loop's.  Q₀: Richardson's limit from the two "
                    "finest levels with order 2 and order 1, an estimate "
                    "of the grid's error, not a bound (where the n = 16 "
                    "level sits on another branch, a three-level fit has "
                    "no meaning)." % LOOP_TOLERANCE, ""]


def table(args=None):
    results = load()
    if not results:
        print("hopper_convergence: no results in %s; run first" % RESULTS,
              file=sys.stderr)
        return 1
    lines = ["<!-- generated by benchmarks/hopper_convergence.py table from "
             "benchmarks/results/hopper_convergence.json -->", "",
             "# Conical hopper: the half-angle sweep against cells, outer "
             "iterations and the η_max cap", "",
             "D_s = 60 d, H = 200 d, fill 180 d, D = 9.375 d, medium "
             "friction, noSlip walls, from rest, Q̂ over t = 8 … 16 (the "
             "whole hopper, docs/units.md); the accurate preset's scheme "
             "(courant) with n cells across the orifice. "
             "`benchmarks/hopper_convergence.py run` makes every number; "
             "docs/numerics.md \"2026-12-20\" reads them.", "",
             "**Only the first table's loops converge, where it does not "
             "mark them ‡.** It relaxes the viscosity between the outer "
             "iterations, as the conicalHopper tutorial has since session "
             "21 (docs/numerics.md \"2026-12-21\"). "
             "Every later table ran 8 outer iterations (or the count "
             "given) without that relaxation, and where its mean η change "
             "is above 0.01 that loop circled instead of converging.", "",
             "**The tables measured before 2026-12-20 (every table after the "
             "second) are not converged flow rates.** They were run without "
             "the time-derivative flux correction (`ddtFluxCorrection "
             "none`), whose face flux smooths the pressure by 1/A ≈ Δt/ρ: "
             "halving the largest time step (0.025, the presets') moves "
             "them by tens of per cent, more than the grid series' steps "
             "(\"The time step\" below; docs/numerics.md \"2026-12-20\"). "
             "With the full correction (`full`, the second table; silomesh "
             "writes it for every hopper since 2026-12-20) the 30° "
             "hopper moves by 1–7 % per halving at n = 16, but by −24 % "
             "at n = 32, the 45° one by 13–17 % and the 15° one by "
             "+20 % over a factor 4: these are not converged either "
             "(docs/numerics.md "
             "\"2026-12-20\"). At n = 16 the face flux's pressure "
             "smoothing chooses the 45° state (Q̂ 25.1 … 135.9 among four "
             "forms of it at Δt 0.025, every loop converged), and at "
             "n = 32 the 30° one gives 144.1, 110.2, 125.5 and 81.9 at "
             "Δt 0.025, 0.0125, 0.00625 and 0.003125 (docs/numerics.md "
             "\"2026-12-20\").", ""]
    lines += relaxed_lines(results)
    lines += full_lines(results)
    for cap in CAPS:
        lines += grid_lines(results, cap)
    lines += ["† not steady: the window's halves differ by more than 2 %.",
              "", "## The outer loop (no flux correction: 2026-12-20)", "",
              "| θ | cap | n | outer iterations | Q̂ | against 8 at the "
              "same n and cap | mean last U residual | mean η change | "
              "wall s |", "|---|---|---|---|---|---|---|---|---|"]
    lines += level_rows(results, lambda outer, dt: None if outer == 8
                        or dt != DT else "%d" % outer)
    lines += time_step_lines(results)
    lines += ["", "## Cost (solver wall time, s, two runs on 2 cores)", "",
              "| θ | cap | " + " | ".join("n = %d" % n for n in GRID) + " |",
              "|---" * (len(GRID) + 2) + "|"]
    for cap in CAPS:
        for angle in ANGLES:
            row = [results.get(grid_name(cap, n), {}).get(str(angle))
                   for n in GRID]
            if any(row):
                lines.append("| %d° | %s | " % (angle, cap) + " | ".join(
                    "%.0f" % r["wall_s"] if r else "" for r in row) + " |")
    balance = [r["mass_balance"] for level in results.values()
               for r in level.values() if r.get("mass_balance") is not None]
    if balance:
        lines += ["", "Largest grain mass balance error of all cases: "
                  "%.1e." % max(balance)]
    text = "\n".join(lines) + "\n"
    with open(TABLE, "w") as f:
        f.write(text)
    print(text)
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(prog="hopper_convergence.py")
    ap.add_argument("mode", choices=("run", "table"))
    ap.add_argument("--only", default=None,
                    help="comma-separated levels (%s)"
                    % ", ".join(list(LEVELS) + list(RELAXED) + FLAT_GROUPS))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--smoke", action="store_true",
                    help="tiny study in benchmarks/_work (see above)")
    a = ap.parse_args(argv)
    if a.smoke:
        smoke()
    return run(a) if a.mode == "run" else table(a)


def smoke():
    """Point the study at a tiny one of its own (--smoke)."""
    global WORK, RESULTS, TABLE, ANGLES, GRID, FLAT, FLAT_DT, FIT_FROM
    global END_TIME, SKIP, FLAT_RELAXED, FLAT_RELAXED_OUTER
    WORK = os.path.join(ROOT, "benchmarks", "_work",
                        "smoke_hopper_convergence")
    RESULTS = os.path.join(WORK, "results.json")
    TABLE = os.path.join(WORK, "hopper-table.md")
    os.makedirs(WORK, exist_ok=True)
    ANGLES, GRID, FLAT, FLAT_DT, FIT_FROM = (30,), (8, 12, 16), (8,), (), 8
    FLAT_RELAXED, FLAT_RELAXED_OUTER = ((8, 0.3),), 2
    END_TIME, SKIP = 1.0, 0.5
    LEVELS.clear()
    LEVELS.update(("n%d" % n, (n, 8, "min", DT, "grid series", "none"))
                  for n in GRID)
    RELAXED.clear()
    RELAXED[relaxed_name(8, 0.3, 2)] = (8, 2, 0.3, (30,))


if __name__ == "__main__":
    sys.exit(main() or 0)
