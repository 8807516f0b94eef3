# SPDX-License-Identifier: GPL-3.0-or-later
"""How far each time step's outer loop is from converged, side by side.

The two-orifice silo of the tutorials (W = 9.375 d, L = 18.75 d, medium
friction) at a preset's mesh and steps, run by ``silofoam.sweep dip`` with
one element of the outer loop changed per variant: the number of outer
iterations, the grain viscosity's relaxation between them (fvSolution
relaxationFactors/fields nu1) and the form of the eta_max cap (muI
etaMaxCap min, harmonic or smooth).  Outer iterations to a tolerance
(sweep --outer-tolerance) are not among them: from rest to t = 8 such a
run does not finish in reasonable time (measured 2026-12-25: U 1e-5 and
nu1 cellMean 1e-4 with up to 50 iterations reached t = 0.27 in 293 steps
and 193 s, dt halved to 0.0015), so they are measured from the flowing
state instead (docs/numerics.md "2026-12-25: a step solved to a
tolerance").  For each variant the table gives, over the
steps in the window [--from, --end], what the last outer iteration of a
step still changes: the median and the 90th percentile of the U initial
residual, of the eta change (max |nu_k - nu_(k-1)| / max nu over the
grain cells, outerIterationMonitor) and of the mean change per grain
cell (|nu_k - nu_(k-1)| / max(nu_k, nu_(k-1))), the median of the
largest change per cell, the mean outer iterations per step, the
solver's wall time for the whole run, and the flow rate Q-hat over the
same window with its fit error.  A loop that converges shows its last
iteration's changes fall as the iterations rise; a loop that circles
shows them flat.

    benchmarks/outer_loop_convergence.py                # fast, t = 0 ... 8
    benchmarks/outer_loop_convergence.py --preset accurate --end 10 --from 6
    benchmarks/outer_loop_convergence.py --smoke        # a few steps
    benchmarks/outer_loop_convergence.py --only smooth  # some variants

Writes benchmarks/results/outer_loop_convergence.md (not with --smoke)
and prints the table.  Runs one variant at a time (--jobs N: N at once;
the wall times are then measured with N runs beside each other).
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

#: (label, sweep options): the variants, each one change from the first
VARIANTS = [
    ("4 outer iterations", ["--outer-iterations", "4"]),
    ("8 outer iterations", ["--outer-iterations", "8"]),
    ("16 outer iterations", ["--outer-iterations", "16"]),
    ("32 outer iterations", ["--outer-iterations", "32"]),
    ("16, nu1 relaxed by 0.7", ["--outer-iterations", "16",
                                "--eta-relaxation", "0.7"]),
    ("16, nu1 relaxed by 0.5", ["--outer-iterations", "16",
                                "--eta-relaxation", "0.5"]),
    ("16, nu1 relaxed by 0.3", ["--outer-iterations", "16",
                                "--eta-relaxation", "0.3"]),
    ("8, etaMaxCap harmonic", ["--outer-iterations", "8",
                               "--eta-max-cap", "harmonic"]),
    ("16, etaMaxCap harmonic", ["--outer-iterations", "16",
                                "--eta-max-cap", "harmonic"]),
    ("8, etaMaxCap smooth", ["--outer-iterations", "8",
                             "--eta-max-cap", "smooth"]),
    ("16, etaMaxCap smooth", ["--outer-iterations", "16",
                              "--eta-max-cap", "smooth"]),
]
SMOKE_VARIANTS = [VARIANTS[0], VARIANTS[4]]

STEP = re.compile(r"^Time = (\S+)$", re.M)
OUTER = re.compile(r"^Outer iterations: (\d+) of (\d+), residuals U (\S+), "
                   r"p_rgh (\S+), eta change (\S+) \(per grain cell: mean "
                   r"(\S+), max (\S+)\)", re.M)


def last_iterations(log, t_from):
    """(U residual, eta change, mean and max change per grain cell,
    outer iterations used) of each step's last outer iteration at
    t >= t_from, from a granularInterFoam log."""
    text = open(log).read()
    times = [(m.start(), float(m.group(1))) for m in STEP.finditer(text)]
    out = []
    for m in OUTER.finditer(text):
        t = max((tt for pos, tt in times if pos < m.start()), default=None)
        if t is not None and t >= t_from - 1e-9:
            out.append((float(m.group(3)), float(m.group(5)),
                        float(m.group(6)), float(m.group(7).rstrip(",")),
                        float(m.group(1))))
    return np.array(out).reshape(-1, 5)


def wall_time(log):
    """The solver's last ExecutionTime (s) in a log."""
    times = re.findall(r"(?m)^ExecutionTime = (\S+) s", open(log).read())
    return float(times[-1]) if times else float("nan")


def run_variant(label, options, a, top):
    folder = os.path.join(top, re.sub(r"[^A-Za-z0-9]+", "_", label).strip("_"))
    cmd = [sys.executable, "-m", "silofoam.sweep", "dip", "--values",
           "18.75", "--preset", a.preset, "--end-time", repr(a.end),
           "--skip", repr(a.t_from), "--dir", folder, "--jobs", "1"] + options
    if os.path.isdir(folder) and not a.smoke:
        cmd.append("--extend")
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode:
        raise SystemExit("outer_loop_convergence: %s failed:\n%s%s"
                         % (label, r.stdout[-2000:], r.stderr[-2000:]))
    case = os.path.join(folder, "separation_18.75")
    log = os.path.join(case, "log.granularInterFoam")
    res = last_iterations(log, a.t_from)
    q = json.load(open(os.path.join(case, "flowRate.json")))
    return dict(label=label, steps=len(res),
                U=np.percentile(res[:, 0], [50, 90]).tolist(),
                eta=np.percentile(res[:, 1], [50, 90]).tolist(),
                cell_mean=np.percentile(res[:, 2], [50, 90]).tolist(),
                cell_max=np.median(res[:, 3]),
                iterations=float(np.mean(res[:, 4])), wall=wall_time(log),
                Q=q["Q_hat"], Q_err=q["Q_hat_stderr"], steady=q["steady"])


def table(rows, a):
    lines = ["| variant | steps | U residual, median / 90 %% | eta change, "
             "median / 90 %% | per-cell change, mean: median / 90 %% | "
             "per-cell change, max: median | iterations per step, mean | "
             "solver wall time, s | Q-hat (t = %g … %g) |"
             % (a.t_from, a.end), "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %s | %d | %.2g / %.2g | %.3g / %.3g | %.3g / %.3g | "
                     "%.3g | %.1f | %.0f | %.2f ± %.2f%s |"
                     % (r["label"], r["steps"], r["U"][0], r["U"][1],
                        r["eta"][0], r["eta"][1], r["cell_mean"][0],
                        r["cell_mean"][1], r["cell_max"], r["iterations"],
                        r["wall"], r["Q"], r["Q_err"],
                        "" if r["steady"] else " †"))
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--preset", default="fast")
    ap.add_argument("--end", type=float, default=8.0)
    ap.add_argument("--from", dest="t_from", type=float, default=4.0)
    ap.add_argument("--smoke", action="store_true")
    ap.add_argument("--jobs", type=int, default=1,
                    help="variants run at once")
    ap.add_argument("--only", default=None, metavar="TEXT",
                    help="the variants whose label contains TEXT (the table "
                    "is printed, not written)")
    a = ap.parse_args(argv)
    variants = VARIANTS
    if a.only:
        variants = [v for v in VARIANTS if a.only in v[0]]
        if not variants:
            ap.error("--only %r: no variant's label has it" % a.only)
    if a.smoke:
        a.end, a.t_from, variants = 0.3, 0.1, SMOKE_VARIANTS
    top = os.path.join(HERE, "_work", "outer_loop_convergence_" + a.preset
                       + ("_smoke" if a.smoke else ""))
    if a.smoke:
        shutil.rmtree(top, ignore_errors=True)
    with ThreadPoolExecutor(max_workers=max(a.jobs, 1)) as pool:
        rows = list(pool.map(lambda v: run_variant(v[0], v[1], a, top),
                             variants))
    text = table(rows, a)
    print(text)
    if not a.smoke and not a.only:
        out = os.path.join(HERE, "results", "outer_loop_convergence.md")
        with open(out, "w") as f:
            f.write("# The outer loop's last iteration, preset %s\n\n"
                    "benchmarks/outer_loop_convergence.py --preset %s "
                    "--end %g --from %g; † not steady.\n\n%s\n"
                    % (a.preset, a.preset, a.end, a.t_from, text))
        print("wrote", out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
