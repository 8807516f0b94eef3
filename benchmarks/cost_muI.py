#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Cost of mu(I): stock interFoam with a Newtonian grain phase against
granularInterFoam with muI, same mesh, same fixed time step.

    benchmarks/cost_muI.py [--cells 128] [--steps 200] [--dt 0.005]
        [--repeat 3] [--callgrind STEPS] [--smoke]

Prints wall time per cell-step for each and the ratio (target <= 1.3).
Works on a copy of tutorials/silo/twoOrifice in benchmarks/_work/.

The two cases share the mesh, the fixed time step, fvSolution (solvers and
tolerances), fvSchemes and the function objects.  They differ in the grain
phase only: interFoam's is Newtonian (nu 100 or --nu, interFoam's own laminar
stress), granularInterFoam's is mu(I) (eta up to etaMax 1800, the
etaDifference transpose term, the viscous-number report and the solution
guard).  The higher viscosity makes the linear solvers iterate more: the
log's mean iteration counts are printed for both.

--callgrind STEPS runs each once under valgrind for STEPS steps and prints
instruction counts (repeatable whatever else the machine is doing) and
the inclusive cost of the parts that differ (docs/numerics.md, cost table).
--smoke: 32 cells, 3 steps, once: checks that the benchmark still runs.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "python"))
from silofoam import case as silocase  # noqa: E402


def sh(cmd, cwd):
    cmd = ". %s/etc/bashrc && %s" % (ROOT, cmd)
    subprocess.run(cmd, cwd=cwd, shell=True, check=True, executable="/bin/bash",
                   stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)


def edit(path, pattern, repl):
    with open(path) as f:
        s = f.read()
    s2, n = re.subn(pattern, repl, s, flags=re.S)
    if n == 0:
        raise RuntimeError("%s: pattern %r not found" % (path, pattern))
    with open(path, "w") as f:
        f.write(s2)


def prepare(case, cells, steps, dt, solver, nu=100):
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "tutorials", "silo", "twoOrifice"),
                    case)
    edit(os.path.join(case, "system", "siloDict"),
         r"(?m)^preset\s+\w+;", "cellsAcross %d;" % cells)
    cd = os.path.join(case, "system", "controlDict")
    edit(cd, r"(?m)^endTime\s+[^;]+;", "endTime %r;" % (steps * dt))
    edit(cd, r"(?m)^deltaT\s+[^;]+;", "deltaT %r;" % dt)
    edit(cd, r"adjustTimeStep\s+yes;", "adjustTimeStep no;")
    edit(cd, r"(?m)^writeControl\s+adjustable;", "writeControl timeStep;")
    edit(cd, r"(?m)^writeInterval\s+[^;]+;", "writeInterval %d;" % (10 * steps))
    edit(cd, r"application\s+\w+;", "application %s;" % solver)
    if solver == "interFoam":
        edit(os.path.join(case, "constant", "transportProperties"),
             r"transportModel\s+muI;.*?muICoeffs\s*\{[^}]*\}",
             "transportModel Newtonian;\n    rho 1;\n    nu %r;" % nu)
        silocase.set_entries(case, "fvSchemes", {"divSchemes": {
            "div(((rho*nuEff)*dev2(T(grad(U)))))": "Gauss linear"}})
        os.remove(os.path.join(case, "constant", "granularProperties"))
    sh("/usr/bin/python3 -m silofoam.silomesh .", case)
    sh("blockMesh", case)
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    sh("setFields", case)


def timed(case, solver):
    t0 = time.perf_counter()
    sh("%s > log.%s 2>&1" % (solver, solver), case)
    return time.perf_counter() - t0


def iterations(case, solver):
    """Mean linear-solver iterations per solve of Ux, p_rgh and alpha."""
    log = open(os.path.join(case, "log." + solver)).read()
    out = {}
    for field in ("Ux", "p_rgh", "alpha.grains"):
        its = [int(n) for n in re.findall(
            r"Solving for %s,.*No Iterations (\d+)" % re.escape(field), log)]
        out[field] = sum(its) / len(its) if its else float("nan")
    return out


#: parts whose inclusive instruction count the --callgrind table reports
PARTS = [
    ("momentum solve (U)", r"PBiCGStab::solve\("),
    ("pressure solve (p_rgh)", r"GAMGSolver::solve\("),
    ("alpha (MULES)", r"alphaEqn\.H:main"),
    ("mu(I) viscosity", r"muI::correct\(\)"),
    ("transpose term", r"etaDifference::divEtaGradUT\("),
    ("solution guard", r"solutionGuard::check\("),
    ("function objects", r"functionObjectList::execute\("),
]


def callgrind(case, solver):
    """Total and per-part instruction counts of one run under callgrind."""
    sh("valgrind --tool=callgrind --callgrind-out-file=cg.out %s "
       "> log.%s 2>&1" % (solver, solver), case)
    out = subprocess.run(["callgrind_annotate", "--inclusive=yes",
                          "--threshold=100", "cg.out"], cwd=case,
                         capture_output=True, text=True, check=True).stdout
    total = int(re.search(r"([\d,]+) \(100\.0+%\)\s+PROGRAM TOTALS",
                          out).group(1).replace(",", ""))
    parts = {}
    for name, pattern in PARTS:
        counts = [int(m.group(1).replace(",", "")) for m in re.finditer(
            r"(?m)^\s*([\d,]+) \([ \d.]+%\)\s+\S*" + pattern, out)]
        parts[name] = max(counts) if counts else 0
    return total, parts


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--cells", type=int, default=128)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--dt", type=float, default=0.005)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--callgrind", type=int, default=None, metavar="STEPS")
    ap.add_argument("--nu", type=float, default=100,
                    help="interFoam's Newtonian grain viscosity")
    ap.add_argument("--smoke", action="store_true")
    a = ap.parse_args(argv)
    if a.smoke:
        a.cells, a.steps, a.repeat = 32, 3, 1
    work = os.path.join(ROOT, "benchmarks", "_work",
                        "smoke_cost_muI" if a.smoke else "cost_muI")
    ncells = a.cells * a.cells
    solvers = ("interFoam", "granularInterFoam")

    if a.callgrind:
        res = {}
        for solver in solvers:
            case = os.path.join(work, solver)
            prepare(case, a.cells, a.callgrind, a.dt, solver, a.nu)
            res[solver] = callgrind(case, solver)
        print("instructions, %d cells, %d steps of dt = %g"
              % (ncells, a.callgrind, a.dt))
        print("%-24s %16s %16s" % ("part", *solvers))
        print("%-24s %16d %16d" % ("total", res[solvers[0]][0],
                                   res[solvers[1]][0]))
        for name, _ in PARTS:       # stock binaries lack the file names
            print("%-24s %16s %16d" % (name, res[solvers[0]][1][name] or "-",
                                       res[solvers[1]][1][name]))
        print("ratio granularInterFoam/interFoam (instructions): %.3f"
              % (res[solvers[1]][0] / res[solvers[0]][0]))
        return 0

    res = {}
    for solver in solvers:
        case = os.path.join(work, solver)
        best = None
        for _ in range(a.repeat):
            prepare(case, a.cells, a.steps, a.dt, solver, a.nu)
            t = timed(case, solver)
            best = t if best is None else min(best, t)
        res[solver] = best
        its = iterations(case, solver)
        print("%-18s %8.3f s  %.3e s per cell-step (best of %d); mean "
              "iterations Ux %.1f, p_rgh %.1f, alpha %.1f"
              % (solver, best, best / (ncells * a.steps), a.repeat,
                 its["Ux"], its["p_rgh"], its["alpha.grains"]))
    print("ratio granularInterFoam/interFoam: %.3f"
          % (res["granularInterFoam"] / res["interFoam"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
