#!/usr/bin/python3
"""Cost of mu(I): stock interFoam with a Newtonian grain phase against
granularInterFoam with muI, same mesh, same fixed time step.

    benchmarks/cost_muI.py [--cells 64] [--steps 200] [--dt 0.005]

Prints wall time per cell-step for each and the ratio (target <= 1.3).
Works on a copy of tutorials/silo/twoOrifice in benchmarks/_work/.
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


def prepare(case, cells, steps, dt, solver):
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
             "transportModel Newtonian;\n    rho 1;\n    nu 100;")
        edit(os.path.join(case, "system", "fvSchemes"),
             r"div\(etaGradUT\)[^;]*;",
             "div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;")
        os.remove(os.path.join(case, "constant", "granularProperties"))
    sh("/usr/bin/python3 -m silofoam.silomesh .", case)
    sh("blockMesh", case)
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    sh("setFields", case)


def timed(case, solver):
    t0 = time.perf_counter()
    sh("%s > log.%s 2>&1" % (solver, solver), case)
    return time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cells", type=int, default=64)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--dt", type=float, default=0.005)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    work = os.path.join(ROOT, "benchmarks", "_work", "cost_muI")
    ncells = a.cells * a.cells
    res = {}
    for solver in ("interFoam", "granularInterFoam"):
        case = os.path.join(work, solver)
        best = None
        for _ in range(a.repeat):
            prepare(case, a.cells, a.steps, a.dt, solver)
            t = timed(case, solver)
            best = t if best is None else min(best, t)
        res[solver] = best
        print("%-18s %8.3f s  %.3e s per cell-step (best of %d)"
              % (solver, best, best / (ncells * a.steps), a.repeat))
    print("ratio granularInterFoam/interFoam: %.3f"
          % (res["granularInterFoam"] / res["interFoam"]))


if __name__ == "__main__":
    main()
