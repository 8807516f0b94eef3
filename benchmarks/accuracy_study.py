#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Accuracy against wall time: grid series of the standard silos.

    benchmarks/accuracy_study.py run   [--series NAME,...]
    benchmarks/accuracy_study.py table
    benchmarks/accuracy_study.py run|table --smoke

run: every missing level of every series, as silofoam.sweep cases under
run/sweeps/grid/<series>/N<N> (a level with flowRate.json is kept).
table: collects Q_hat, wall time (ClockTime of the solver logs), time steps
and cells of each level, fits Q_hat(dx) = Q0 - c dx^p (Richardson, least
squares over the flowing levels) and wall ~ N^q, and writes
docs/accuracy-table.md and docs/accuracy.png.

Both modes also cover the grid dependence of the answers the sweeps
compare (RATIOS): the dip, Q_hat(L)/Q_hat(28.125 d), and Beverloo's C and
k, at N = 96, 128 and 160.  The separations and widths differ per grid
because the orifice edges must lie on cell faces.

--smoke: one series at N = 32, 48 and 64 to t = 1 (fit over t >= 0.5),
in benchmarks/_work/smoke_accuracy_study, with the table and plot there
instead of docs/: checks that the study still runs, in seconds.

Levels run before this script existed are read from where they were run
(LEGACY).  Wall times are measured with two runs sharing the 2 cores.
"""

import argparse
import glob
import json
import os
import re
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GRID = os.path.join(ROOT, "run", "sweeps", "grid")
OUT = os.path.join(ROOT, "docs")          # accuracy-table.md, accuracy.png
SMOKE_FLAGS = []                          # extra sweep flags (--smoke)
F30 = "0.0333333333333"

# name: (sweep, value, sweep flags, levels N, label)
SERIES = {
    "twoOrifice": ("dip", 18.75, [], [80, 96, 112, 128, 160, 192],
                   "two orifices, base mu(I)"),
    "singleOrifice": ("beverloo", 9.375, [], [64, 96, 128, 160, 192, 224],
                      "single orifice, base mu(I)"),
    "twoOrifice_F0.0333": ("dip", 18.75, ["--wall-friction", F30],
                           [80, 96, 112, 128, 160],
                           "two orifices, wall friction F = 1/30"),
    "twoOrifice_phiG0.2": ("dip", 18.75, ["--phi-g", "0.2"],
                           [80, 96, 112, 128, 160],
                           "two orifices, dilatancy phiG = 0.2"),
    "twoOrifice_A0.5_flowing6": ("dip", 18.75, ["--nonlocal-A", "0.5",
                                                "--flowing-start", "6"],
                                 [96, 112, 128, 144, 160],
                                 "two orifices, nonlocal A = 0.5, flowing"),
}

LEGACY = {
    ("twoOrifice", 128): "run/sweeps/dip_medium/separation_18.75",
    ("twoOrifice", 160): "run/sweeps/resolution_N160/separation_18.75",
    ("twoOrifice", 192): "run/presets/fine",
    ("singleOrifice", 128): "run/sweeps/beverloo/orificeWidth_9.375",
    ("twoOrifice_F0.0333", 128): "run/sweeps/dip_medium_F0.0333/"
                                 "separation_18.75",
    ("twoOrifice_phiG0.2", 128): "run/sweeps/dip_medium_phiG0.2/"
                                 "separation_18.75",
    ("twoOrifice_A0.5_flowing6", 128): "run/sweeps/flowstart_A0.5",
}

# Grid dependence of the dip and of Beverloo k: sweep -> (key, values per
# N, folder per N).  L = 0 is the single orifice of width 2 W = 18.75 d (the
# two are the same mesh and give the same Q_hat), so it is read from the
# Beverloo sweep where the dip sweep lacks it.
RATIOS = {
    "dip": ("separation",
            {96: [0, 9.375, 18.75, 28.125], 128: [0, 9.375, 18.75, 28.125],
             160: [0, 9.375, 18.75, 28.125]},
            {96: "run/sweeps/grid_dip/N96", 128: "run/sweeps/dip_medium",
             160: "run/sweeps/grid_dip/N160"}),
    "beverloo": ("orificeWidth",
                 {96: [6.25, 9.375, 12.5, 18.75],
                  128: [7.03125, 9.375, 14.0625, 18.75],
                  160: [7.5, 9.375, 18.75]},
                 {96: "run/sweeps/grid_beverloo/N96",
                  128: "run/sweeps/beverloo",
                  160: "run/sweeps/grid_beverloo/N160"}),
}
DIP_FAR = 28.125        # the reference separation of the dip ratios
MIN_ORIFICE_CELLS = 6   # narrower orifices stay on the creeping branch

# the coarse preset is N = 96 with maxViscousNo 10; the series runs N = 96
# with the standard controls (maxViscousNo 5)
PRESETS = {128: "standard", 192: "fine"}


def level_dir(series, N):
    sweep, value, _, _, _ = SERIES[series]
    key = "separation" if sweep == "dip" else "orificeWidth"
    case = os.path.join(GRID, series, "N%d" % N, "%s_%g" % (key, value))
    if not os.path.exists(os.path.join(case, "flowRate.json")) and \
            (series, N) in LEGACY:
        case = os.path.join(ROOT, LEGACY[(series, N)])
    return case


def ratio_case(sweep, N, value):
    """The run of SWEEP at N and VALUE: its own folder, then the runs that
    other studies made of the same case."""
    key, _, folders = RATIOS[sweep]
    candidates = [os.path.join(ROOT, folders[N], "%s_%g" % (key, value))]
    if sweep == "dip" and value == 18.75:
        candidates.append(level_dir("twoOrifice", N))
    if sweep == "beverloo" and value == 9.375:
        candidates.append(level_dir("singleOrifice", N))
    if sweep == "dip" and value == 0:
        candidates.append(ratio_case("beverloo", N, 18.75))
    for c in candidates:
        if os.path.exists(os.path.join(c, "flowRate.json")):
            return c
    return candidates[0]


def run_ratios():
    for sweep, (_, values, folders) in RATIOS.items():
        for N, vals in values.items():
            for v in vals:
                if os.path.exists(os.path.join(ratio_case(sweep, N, v),
                                               "flowRate.json")):
                    continue
                cmd = [sys.executable, "-m", "silofoam.sweep", sweep,
                       "--values", repr(v), "--cells", str(N), "--jobs", "1",
                       "--dir", os.path.join(ROOT, folders[N])]
                print(" ".join(cmd), flush=True)
                subprocess.run(". %s/etc/bashrc && %s"
                               % (ROOT, " ".join(cmd)), shell=True,
                               executable="/bin/bash", check=True)


def ratio_lines(summary):
    """Tables of the dip ratios, the extensions' effects and the Beverloo
    fit per grid; SUMMARY holds the series' Richardson fits."""
    from silofoam.sweep import beverloo_fit
    if not RATIOS:                      # --smoke
        return []
    q = {}
    for sweep, (_, values, _) in RATIOS.items():
        for N, vals in values.items():
            for v in vals:
                c = ratio_case(sweep, N, v)
                if os.path.exists(os.path.join(c, "flowRate.json")):
                    q[sweep, N, v] = measure(c)["Q_hat"]
    seps = sorted({v for vals in RATIOS["dip"][1].values() for v in vals})
    lines = ["## Grid dependence of the dip (two orifices, base mu(I))", "",
             "Q̂(L), and in brackets Q̂(L)/Q̂(%g d)." % DIP_FAR, "",
             "| N | " + " | ".join("L = %g d" % L for L in seps) + " |",
             "|---|" + "---|" * len(seps)]
    for N in sorted(RATIOS["dip"][1]):
        far = q.get(("dip", N, DIP_FAR))
        cells = []
        for L in seps:
            v = q.get(("dip", N, L))
            cells.append("—" if v is None else "%.2f" % v if far is None
                         else "%.2f (%.3f)" % (v, v / far))
        lines.append("| %d | %s |" % (N, " | ".join(cells)))
    ext = [k for k in SERIES if k.startswith("twoOrifice_")]
    base = {N: measure(level_dir("twoOrifice", N))["Q_hat"]
            for N in SERIES["twoOrifice"][3]
            if os.path.exists(os.path.join(level_dir("twoOrifice", N),
                                           "flowRate.json"))}
    levels = sorted({N for k in ext for N in SERIES[k][3]} & set(base))
    lines += ["", "## Grid dependence of each extension's effect (two "
              "orifices, L = 18.75 d)", "",
              "Q̂ with the extension / Q̂ of base mu(I) at the same N.", "",
              "| extension | " + " | ".join("N = %d" % N for N in levels)
              + " | Q₀ / Q₀ (Richardson limits) |",
              "|---|" + "---|" * (len(levels) + 1)]
    fit0 = summary.get("twoOrifice", {}).get("fit")
    for k in ext:
        cells = []
        for N in levels:
            c = level_dir(k, N)
            cells.append("%.3f" % (measure(c)["Q_hat"] / base[N])
                         if os.path.exists(os.path.join(c, "flowRate.json"))
                         else "—")
        fit = summary.get(k, {}).get("fit")
        if fit and fit0:
            r = fit[0] / fit0[0]
            cells.append("%.3f ± %.3f" % (r, r * np.hypot(fit[1] / fit[0],
                                                           fit0[1] / fit0[0])))
        else:
            cells.append("—")
        lines.append("| %s | %s |" % (SERIES[k][4].replace(
            "two orifices, ", ""), " | ".join(cells)))
    lines += ["", "## Grid dependence of Beverloo's fit (single orifice, "
              "base mu(I))", "",
              "Q̂ = C (W − k)^1.5 fitted over the widths of each grid "
              "that are at least %d cells wide." % MIN_ORIFICE_CELLS, "",
              "| N | widths W/d: Q̂ | C | k/d |", "|---|---|---|---|"]
    for N, vals in sorted(RATIOS["beverloo"][1].items()):
        got = [(W, q[("beverloo", N, W)]) for W in vals
               if ("beverloo", N, W) in q]
        # orifices under MIN_ORIFICE_CELLS cells creep (docs/numerics.md)
        flowing = [(W, v) for W, v in got
                   if W / (150.0 / N) >= MIN_ORIFICE_CELLS - 1e-9]
        fit = "| — | — |"
        if len(flowing) >= 3:
            C, dC, k, dk = beverloo_fit(np.array([w for w, _ in flowing]),
                                        np.array([v for _, v in flowing]))
            fit = "| %.3f ± %.3f | %.2f ± %.2f |" % (C, dC, k, dk)
        lines.append("| %d | %s %s" % (N, ", ".join(
            "%g: %.2f%s" % (W, v, "" if (W, v) in flowing else
                            " (creeping, left out)") for W, v in got), fit))
    return lines + [""]


def run(args):
    if args.series in (None, "ratios"):
        run_ratios()
    if args.series == "ratios":
        return
    for series in (args.series.split(",") if args.series else SERIES):
        sweep, value, flags, levels, _ = SERIES[series]
        for N in levels:
            if os.path.exists(os.path.join(level_dir(series, N),
                                           "flowRate.json")):
                continue
            cmd = [sys.executable, "-m", "silofoam.sweep", sweep, "--values",
                   repr(value), "--cells", str(N), "--jobs", "1", "--dir",
                   os.path.join(GRID, series, "N%d" % N)] + flags \
                + SMOKE_FLAGS
            print(" ".join(cmd), flush=True)
            subprocess.run(". %s/etc/bashrc && %s" % (ROOT, " ".join(cmd)),
                           shell=True, executable="/bin/bash", check=True)


def measure(case):
    with open(os.path.join(case, "flowRate.json")) as f:
        fr = json.load(f)
    wall, steps = 0.0, 0
    for log in glob.glob(os.path.join(case, "log.granularInterFoam*")):
        text = open(log).read()
        clock = re.findall(r"ClockTime = (\S+) s", text)
        wall += float(clock[-1]) if clock else 0.0
        steps += len(re.findall(r"^Time = ", text, re.M))
    m = re.search(r"nCells: (\d+)", open(os.path.join(case,
                                                      "log.blockMesh")).read())
    return {"Q_hat": fr["Q_hat"], "steady": fr["steady"], "wall_s": wall,
            "steps": steps, "cells": int(m.group(1)) if m else None}


def richardson(dx, q):
    """Least-squares Q = Q0 - c dx^p: (Q0, dQ0, p, dp)."""
    import warnings
    from scipy.optimize import OptimizeWarning, curve_fit
    warnings.simplefilter("ignore", OptimizeWarning)
    try:
        (Q0, c, p), cov = curve_fit(lambda h, Q0, c, p: Q0 - c * h ** p, dx,
                                    q, p0=(q.max() * 1.1, 5.0, 1.0),
                                    maxfev=20000)
    except RuntimeError:                # no fit: levels not asymptotic
        return np.nan, np.nan, np.nan, np.nan
    err = np.sqrt(np.diag(cov))
    return Q0, err[0], p, err[2]


def first_order(dx, q):
    """Least-squares Q = Q0 - c dx (order fixed at 1): (Q0, dQ0, 1, 0)."""
    A = np.vstack([np.ones_like(dx), dx]).T
    coef = np.linalg.lstsq(A, q, rcond=None)[0]
    res = q - A @ coef
    cov = res @ res / (len(q) - 2) * np.linalg.inv(A.T @ A)
    return coef[0], np.sqrt(cov[0, 0]), 1.0, 0.0


def well_posed(fit):
    """A free-order fit that the levels determine: 0.3 < p < 6 and Q0
    known to 10 %."""
    Q0, dQ0, p, _ = fit
    return 0.3 < p < 6 and np.isfinite(dQ0) and dQ0 < 0.1 * abs(Q0)


def table(args):
    lines = ["<!-- generated by benchmarks/accuracy_study.py table -->", ""]
    summary = {}
    for series, (_, _, _, levels, label) in SERIES.items():
        rows = []
        for N in levels:
            case = level_dir(series, N)
            if os.path.exists(os.path.join(case, "flowRate.json")):
                rows.append(dict(measure(case), N=N, dx=150.0 / N))
        if not rows:
            continue
        qmax = max(r["Q_hat"] for r in rows)
        flowing = [r for r in rows if r["Q_hat"] > 0.3 * qmax]
        fit, free = None, None
        if len(flowing) >= 3:
            dx = np.array([r["dx"] for r in flowing])
            qs = np.array([r["Q_hat"] for r in flowing])
            fit = free = richardson(dx, qs)
            if len(flowing) > 3 and not well_posed(free):
                fit = first_order(dx, qs)
        big = [r for r in flowing if r["N"] >= 96]
        q_exp = None
        if len(big) >= 3:
            q_exp = np.polyfit(np.log([r["N"] for r in big]),
                               np.log([r["wall_s"] for r in big]), 1)[0]
        summary[series] = {"rows": rows, "fit": fit, "wall_exponent": q_exp,
                           "order_fixed": fit is not free}
        lines += ["## %s" % label, "",
                  "| N | Δx/d | Q̂ | error vs Q₀ | wall s | steps | "
                  "µs per cell-step |", "|---|---|---|---|---|---|---|"]
        for r in rows:
            err = "" if fit is None or r not in flowing else \
                "%.1f %%" % (100 * (fit[0] - r["Q_hat"]) / fit[0])
            tag = " (%s)" % PRESETS[r["N"]] if r["N"] in PRESETS and \
                series in ("twoOrifice", "singleOrifice") else ""
            creep = "" if r in flowing else " creeping"
            lines.append("| %d%s | %.3f | %.2f%s | %s | %.0f | %d | %.2f |"
                         % (r["N"], tag, r["dx"], r["Q_hat"], creep, err,
                            r["wall_s"], r["steps"],
                            1e6 * r["wall_s"] / (r["cells"] * r["steps"])))
        lines.append("")
        if fit is not free:
            lines.append("The free-order fit over %d flowing levels is not "
                         "determined (p = %.2f ± %.2f, Q₀ = %.3g ± %.2g): "
                         "the levels are not in the asymptotic range. "
                         "First order (p fixed at 1): Q₀ = %.1f ± %.1f."
                         % (len(flowing), free[2], free[3], free[0], free[1],
                            fit[0], fit[1]))
        elif fit and len(flowing) > 3:
            lines.append("Richardson over %d flowing levels: Q₀ = %.1f ± %.1f,"
                         " observed order p = %.2f ± %.2f."
                         % (len(flowing), fit[0], fit[1], fit[2], fit[3]))
        elif fit:
            lines.append("Richardson through the 3 flowing levels (exact, no "
                         "uncertainty): Q₀ = %.1f, observed order p = %.2f."
                         % (fit[0], fit[2]))
        else:
            lines.append("Fewer than 3 flowing levels: no Richardson fit.")
        if q_exp is not None:
            lines.append("Wall time ∝ N^%.1f (levels N ≥ 96)." % q_exp)
        lines.append("")
    lines += ratio_lines(summary)
    with open(os.path.join(OUT, "accuracy-table.md"), "w") as f:
        f.write("\n".join(lines))
    os.makedirs(GRID, exist_ok=True)
    with open(os.path.join(GRID, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2, default=float)
    plot(summary)
    print("\n".join(lines))


def plot(summary):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for series, s in summary.items():
        rows, fit = s["rows"], s["fit"]
        label = SERIES[series][4]
        dx = np.array([r["dx"] for r in rows])
        q = np.array([r["Q_hat"] for r in rows])
        line, = ax[0].plot(dx, q, "o", label=label)
        if fit:
            h = np.linspace(0, dx.max(), 50)
            Q0, p = fit[0], fit[2]
            c = np.mean((Q0 - q[q > 0.3 * q.max()])
                        / dx[q > 0.3 * q.max()] ** p)
            ax[0].plot(h, Q0 - c * h ** p, "-", color=line.get_color(),
                       lw=0.8)
            ok = q > 0.3 * q.max()
            ax[1].loglog([r["wall_s"] for r, k in zip(rows, ok) if k],
                         np.abs(Q0 - q[ok]) / Q0, "o-",
                         color=line.get_color(), label=label)
    ax[0].set_xlabel(r"$\Delta x/d$")
    ax[0].set_ylabel(r"$\hat Q$")
    ax[0].set_xlim(left=0)
    ax[0].legend(fontsize=7)
    ax[1].set_xlabel("wall time [s], serial, 2 runs on 2 cores")
    ax[1].set_ylabel(r"$|\hat Q - \hat Q_0|/\hat Q_0$ (Richardson $Q_0$)")
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "accuracy.png"), dpi=90)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="accuracy_study.py")
    ap.add_argument("mode", choices=("run", "table"))
    ap.add_argument("--series", default=None,
                    help="comma-separated series, or 'ratios' for the dip "
                    "and Beverloo grid study only")
    ap.add_argument("--smoke", action="store_true",
                    help="tiny series in benchmarks/_work (see above)")
    a = ap.parse_args(argv)
    sys.path.insert(0, os.path.join(ROOT, "python"))
    if a.smoke:
        smoke()
        a.series = None
    return run(a) if a.mode == "run" else table(a)


def smoke():
    """Point the study at a tiny series of its own (--smoke)."""
    global GRID, OUT
    GRID = os.path.join(ROOT, "benchmarks", "_work", "smoke_accuracy_study")
    OUT = GRID
    os.makedirs(OUT, exist_ok=True)
    SMOKE_FLAGS[:] = ["--end-time", "1", "--skip", "0.5"]
    sweep, value, _, _, label = SERIES["twoOrifice"]
    SERIES.clear()
    SERIES["twoOrifice"] = (sweep, value, [], [32, 48, 64], label)
    LEGACY.clear()
    RATIOS.clear()


if __name__ == "__main__":
    sys.exit(main() or 0)
