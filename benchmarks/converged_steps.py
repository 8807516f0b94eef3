#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The converged-steps targets, side by side: the courant scheme against the
viscous-limit scheme on the uniform two-orifice silos.

    benchmarks/converged_steps.py run   [--jobs 1|2] [--only NAME,...]
    benchmarks/converged_steps.py table
    benchmarks/converged_steps.py run|table --smoke

run: every configuration of CONFIGS without a result yet, from an empty
case (silomesh, blockMesh, setFields, granularInterFoam, siloFlowRate, all
inside the timed wall time), in benchmarks/_work/converged_steps/<name>;
--jobs 2 runs two at a time, so every wall time is measured beside one
other run.  Results go to benchmarks/results/converged_steps.json
(tracked), so the table can be rebuilt without rerunning.
table: writes docs/converged-steps.md:
- the viscous-limit scheme (PISO, linear face eta) at maxViscousNo 10, 5
  and 2.5 on N = 96 and 5 and 2.5 on N = 128, extrapolated to dt -> 0 at
  first order in dt (dt is proportional to maxViscousNo there);
- the courant scheme (SIMPLEC, 4 outer iterations, dt by maxCo up to
  0.025, maxViscousNo off) on N = 96, 128 and 192 with the same linear
  face viscosity, so that only the time stepping differs;
- the targets: Q_hat within 1 % of the dt -> 0 value, the wall-time ratio
  at N = 128 against the standard preset (maxViscousNo 5), the exponent p
  of wall ~ N^p over 96 ... 192, and the cost of an outer iteration
  against the cost of an old step.

--smoke: N = 32 to t = 1 (fit over t >= 0.5), two configurations, in
benchmarks/_work/smoke_converged_steps with its table there.
"""

import argparse
import json
import os
import re
import shutil
import sys
import time
from concurrent.futures import ThreadPoolExecutor, as_completed

import numpy as np

from accuracy_per_second import MEASURED_ON, prepare, run_logged  # the same steps
from silofoam import presets  # noqa: E402 (accuracy_per_second's path)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORK = os.path.join(ROOT, "benchmarks", "_work", "converged_steps")
RESULTS = os.path.join(ROOT, "benchmarks", "results", "converged_steps.json")
OUT = os.path.join(ROOT, "docs")
END, SKIP = 16.0, 8.0

#: name: (N, scheme, maxViscousNo or None); every configuration uses the
#: linear face viscosity
CONFIGS = {
    "viscous96_10": (96, "viscousLimit", 10),
    "viscous96_5": (96, "viscousLimit", 5),
    "viscous96_2.5": (96, "viscousLimit", 2.5),
    "viscous128_5": (128, "viscousLimit", 5),
    "viscous128_2.5": (128, "viscousLimit", 2.5),
    "courant96": (96, "courant", None),
    "courant128": (128, "courant", None),
    "courant192": (192, "courant", None),
}
#: the standard preset of today (the converged-steps reference for the wall time)
STANDARD = "viscous128_5"


def run_case(name):
    n, scheme, visc = CONFIGS[name]
    case = os.path.join(WORK, name)
    # the scheme's numerics with the linear face viscosity of the uniform
    # presets and, where given, another viscous-number limit
    numerics = {"scheme": scheme, "fvSchemes": {"interpolationSchemes": {
        "interpolate(muEff)": "linear"}}}
    if visc is not None:
        numerics["controlDict"] = {"maxViscousNo": visc}
    prepare(case, 2, "cellsAcross %d;" % n, numerics, END, uniform=True)
    start = time.monotonic()
    run_logged([sys.executable, "-m", "silofoam.silomesh", "."], case,
         "log.silomesh")
    controls = presets.case_numerics(case)["controlDict"]
    run_logged(["blockMesh"], case, "log.blockMesh")
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    run_logged(["setFields"], case, "log.setFields")
    base = {"name": name, "N": n, "scheme": scheme, "maxViscousNo": visc,
            "maxCo": float(controls["maxCo"]),
            "maxDeltaT": float(controls["maxDeltaT"]), "measured": MEASURED_ON}
    try:
        run_logged(["granularInterFoam"], case, "log.granularInterFoam")
    except RuntimeError:
        log = open(os.path.join(case, "log.granularInterFoam")).read()
        m = re.search(r"Numerical trouble at time (\S+)", log)
        return dict(base, failed=(
            "stopped by the guard at t = %.2f" % float(m.group(1))
            if m else "granularInterFoam failed"),
            wall_s=round(time.monotonic() - start, 1))
    run_logged(["siloFlowRate", ".", "--skip", "%g" % SKIP], case,
         "log.siloFlowRate")
    wall = time.monotonic() - start
    with open(os.path.join(case, "flowRate.json")) as f:
        fr = json.load(f)
    log = open(os.path.join(case, "log.granularInterFoam")).read()
    steps = len(re.findall(r"(?m)^Time = ", log))
    outer = [int(k) for k in
             re.findall(r"(?m)^Outer iterations: (\d+) of", log)]
    clock = re.findall(r"(?m)ClockTime = (\S+) s", log)
    return dict(base, **{
            "Q_hat": fr["Q_hat"], "steady": fr["steady"],
            "wall_s": round(wall, 1),
            "solver_s": float(clock[-1]) if clock else None,
            "steps": steps,
            "outer_per_step": (sum(outer) / len(outer)) if outer else 1.0})


def load():
    if os.path.isfile(RESULTS):
        with open(RESULTS) as f:
            return json.load(f)
    return {}


def save(results):
    os.makedirs(os.path.dirname(RESULTS), exist_ok=True)
    with open(RESULTS, "w") as f:
        json.dump(results, f, indent=1, sort_keys=True)
        f.write("\n")


def run(args):
    names = args.only.split(",") if args.only else list(CONFIGS)
    bad = [n for n in names if n not in CONFIGS]
    if bad:
        print("unknown configuration %r; allowed: %s"
              % (bad[0], ", ".join(CONFIGS)), file=sys.stderr)
        return 2
    results = load()
    todo = [n for n in names if n not in results]
    for n in names:
        if n in results:
            print("kept %s" % n)
    # the longest first, so that two lanes finish together
    todo.sort(key=lambda n: -CONFIGS[n][0] ** 3 / (CONFIGS[n][2] or 20))
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for done in as_completed([pool.submit(run_case, n) for n in todo]):
            r = done.result()
            results = load()
            results[r["name"]] = dict(r, jobs=args.jobs)
            save(results)
            if "failed" in r:
                print("%s: %s" % (r["name"], r["failed"]), flush=True)
                continue
            print("%s: Q_hat %.3f, %.0f s, %d steps, %.1f outer/step"
                  % (r["name"], r["Q_hat"], r["wall_s"], r["steps"],
                     r["outer_per_step"]), flush=True)
    return 0


def dt_limit(rows, order=None):
    """Q_hat at dt -> 0 from runs at maxViscousNo v, 2v, 4v ... (dt ~ v):
    with three, Richardson with the observed order; with two, at the given
    order (1 if None).  Returns (limit, order)."""
    rows = sorted(rows, key=lambda r: r["maxViscousNo"])
    q = [r["Q_hat"] for r in rows]
    if len(q) < 2:
        return None, None
    if len(q) >= 3:
        order = float(np.log2((q[2] - q[1]) / (q[1] - q[0])))
    order = order or 1.0
    return q[0] + (q[0] - q[1]) / (2 ** order - 1), order


def table(args):
    res = load()
    lines = ["<!-- generated by benchmarks/converged_steps.py table -->", "",
             "# Converged steps at a Courant-bound Δt (the converged-steps targets)",
             "", "Two-orifice silo of Table 1, uniform N × N, linear face "
             "viscosity for both schemes, t = 0 … %g from rest, Q̂ over "
             "t ≥ %g; wall time from the empty case to the number on "
             "the 2-core machine, with the number of runs that shared it "
             "(benchmarks/converged_steps.py; results in "
             "benchmarks/results/converged_steps.json)." % (END, SKIP), "",
             "| configuration | N | Δt control | steps | outer iterations "
             "per step | Q̂ | wall s | wall per outer iteration, ms | "
             "runs at a time | measured |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for name in CONFIGS:
        r = res.get(name)
        if not r:
            continue
        # rows before 2026-12-19 recorded neither the date nor maxCo (0.5)
        control = ("maxViscousNo %g" % r["maxViscousNo"]
                   if r["maxViscousNo"] else "maxCo %g, maxDeltaT %g"
                   % (r.get("maxCo", 0.5), r.get("maxDeltaT", 0.025)))
        measured = r.get("measured", "2026-12-18 (b8e0cc4)")
        if "failed" in r:
            lines.append("| %s | %d | %s | | | %s | %s | | %s | %s |"
                         % (name, r["N"], control, r["failed"],
                            "%.0f" % r["wall_s"] if r["wall_s"] else "",
                            r.get("jobs", ""), measured))
            continue
        per = 1000 * r["wall_s"] / (r["steps"] * r["outer_per_step"])
        lines.append("| %s | %d | %s | %d | %.1f | %.2f | %.0f | %.1f | %s "
                     "| %s |" % (name, r["N"], control, r["steps"],
                                 r["outer_per_step"], r["Q_hat"],
                                 r["wall_s"], per, r.get("jobs", ""),
                                 measured))
    lines += ["", "## Against the targets", ""]
    ok = {k: r for k, r in res.items() if "failed" not in r}
    observed = None                     # the order of the 3-level series
    for n in sorted({c[0] for c in CONFIGS.values()}):
        old = [ok[k] for k, c in CONFIGS.items()
               if c[0] == n and c[1] == "viscousLimit" and k in ok]
        new = [ok[k] for k, c in CONFIGS.items()
               if c[0] == n and c[1] == "courant" and k in ok]
        q0, order = dt_limit(old)
        if q0 is None or not new:
            continue
        text = ("- N = %d: the viscous-limit scheme's Δt → 0 value %.2f "
                "(from maxViscousNo %s, order %.2f in Δt%s); the courant "
                "scheme %.2f, **%+.2f %%** (target: within 1 %%)"
                % (n, q0, ", ".join("%g" % r["maxViscousNo"] for r in old),
                   order, ", observed" if len(old) >= 3 else "",
                   new[0]["Q_hat"], 100 * (new[0]["Q_hat"] / q0 - 1)))
        if len(old) >= 3:
            observed = order
        elif observed:
            q1, _ = dt_limit(old, observed)
            text += "; at the observed order %.2f the limit is %.2f (%+.2f %%)" \
                % (observed, q1, 100 * (new[0]["Q_hat"] / q1 - 1))
        lines.append(text + ".")
    if STANDARD in ok and "courant128" in ok:
        a, b = ok["courant128"], ok[STANDARD]
        lines.append("- Wall time at N = 128, t = 0 … %g: courant %.0f s "
                     "against the standard preset's %.0f s, **ratio %.2f** "
                     "(target ≤ 1/3)." % (END, a["wall_s"], b["wall_s"],
                                          a["wall_s"] / b["wall_s"]))
        per_new = a["wall_s"] / (a["steps"] * a["outer_per_step"])
        per_old = b["wall_s"] / b["steps"]
        lines.append("- Cost of an outer iteration against an old step at "
                     "N = 128: **%.2f×** (target ≤ 1.3×)."
                     % (per_new / per_old))
    pts = [(ok[k]["N"], ok[k]["wall_s"]) for k, c in CONFIGS.items()
           if c[1] == "courant" and k in ok]
    if len(pts) >= 2:
        p = np.polyfit(np.log([x for x, _ in pts]),
                       np.log([w for _, w in pts]), 1)[0]
        lines.append("- Wall ∝ N^p over N = %s: **p = %.2f** (target ≤ 3.3; "
                     "4.3 for the viscous-limit presets, docs/accuracy.md)."
                     % ("/".join(str(x) for x, _ in pts), p))
    lines.append("")
    with open(os.path.join(OUT, "converged-steps.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))
    return 0


def smoke():
    """Two tiny configurations of their own (--smoke)."""
    global WORK, OUT, END, SKIP, RESULTS
    WORK = os.path.join(ROOT, "benchmarks", "_work", "smoke_converged_steps")
    OUT = WORK
    RESULTS = os.path.join(WORK, "results.json")
    os.makedirs(OUT, exist_ok=True)
    END, SKIP = 1.0, 0.5
    CONFIGS.clear()
    CONFIGS["viscous32_5"] = (32, "viscousLimit", 5)
    CONFIGS["courant32"] = (32, "courant", None)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="converged_steps.py")
    ap.add_argument("mode", choices=("run", "table"))
    ap.add_argument("--only", default=None,
                    help="comma-separated configurations (default: all)")
    ap.add_argument("--jobs", type=int, choices=(1, 2), default=2,
                    help="runs at a time (default 2)")
    ap.add_argument("--smoke", action="store_true",
                    help="two tiny cases in benchmarks/_work (see above)")
    a = ap.parse_args(argv)
    sys.path.insert(0, os.path.join(ROOT, "python"))
    if a.smoke:
        smoke()
        if a.mode == "run" and os.path.isfile(RESULTS):
            os.remove(RESULTS)          # a smoke run keeps nothing of before
    return run(a) if a.mode == "run" else table(a)


if __name__ == "__main__":
    sys.exit(main() or 0)
