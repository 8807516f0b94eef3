# SPDX-License-Identifier: GPL-3.0-or-later
"""Parameter sweeps over silo cases (Beverloo and dip studies).

    python3 -m silofoam.sweep beverloo  [--values 4.6875,9.375,...] ...
    python3 -m silofoam.sweep dip       [--values 0,4.6875,...] --friction medium
    python3 -m silofoam.sweep hopper    [--values 15,30,45,60]
                                        --preset converged8

Each value becomes a case folder under the sweep directory (default
run/sweeps/<name>); cases run concurrently, --jobs at a time (default: the
number of cores, each case serial unless -np is given), with a progress
line. A case with flowRate.json is finished and is not run again (resume);
one fitted over another window than --end-time and --skip ask for is
refused, or with --extend run on from its latest time and fitted again
(the same as a straight run when its old end time is a write time, as the
tutorials' t = 2, 4, ... are: tests/reliability/test_sweep_extend.py).
--emit-slurm writes a Slurm job-array script instead of running (and
refuses, before writing it, a finished case fitted over another window).
--orifice-cells n: the --preset's scheme with n cells across each orifice
(siloDict 'preset P; orificeCells n;'), for a resolution pair.
--outer-iterations N: N outer iterations per step instead of the preset's
(fvSolution PIMPLE nOuterCorrectors N; folder suffix _outer<N>).
--max-delta-t DT: the largest time step DT instead of the preset's
(controlDict maxDeltaT DT; folder suffix _dt<DT>), for a time-step study.
--ddt-flux-correction standard|full|none: the face flux's
time-derivative correction instead of the scheme's (fvSolution PIMPLE
ddtFluxCorrection; folder suffix _ddt<X>); a conical hopper includes
full, without which the 30-degree hopper's flow rate followed the time
step by -40 % per halving (docs/numerics.md "2026-12-20").
--fill-height H: the grains filled to H instead of the tutorial's
(siloDict fillHeight H; folder suffix _fill<H>); with strong wall
friction the tutorial's 140 d drains through a head-dependent transient
that lasts beyond t = 40, where 70 d is steady from t ~ 10
(docs/numerics.md "2026-12-21").
--eta-max E: muICoeffs etaMax E (folder suffix _etaMax<E>).
--eta-max-cap min|harmonic|smooth: how muI caps eta at etaMax (muICoeffs
etaMaxCap; folder suffix _cap<cap>); the conical hopper needs harmonic
for a flow rate that does not depend on the outer iterations' count.
--outer-tolerance U_TOL ETA_TOL: each step's outer iterations (up to
--outer-iterations) stop on PIMPLE residualControl U U_TOL and nu1
ETA_TOL with norm cellMean (folder suffix _tol<U_TOL>_<ETA_TOL>);
docs/numerics.md "2026-12-25: a step solved to a tolerance".

--eta-relaxation W: the grain viscosity relaxed between outer iterations
by W (fvSolution relaxationFactors/fields nu1 W; W = 1: not relaxed;
folder suffix _etaRelax<W>); the conical hopper tutorial's is 0.3
(docs/numerics.md "2026-12-21").

--coulomb-wall MU: the walls patch a coulombWall (Coulomb friction
mu_w = MU) instead of noSlip, and fvSolution without the equations'
relaxation factors; the viscosity's stay (folder suffix _muW<MU>).

--flowing-start T: bistable settings (nonlocal fluidity, high friction,
strong wall friction) stay on a creeping branch when started from rest.
Each case then runs to t = T with the tutorial's own settings (local
mu(I), medium friction, no extensions), which flow, and continues from
that flowing state with the swept settings to --end-time; the flow rate
is fitted over t >= T + 4.

Results: <sweep>/results.csv and results.png; for beverloo also the fit
Q_hat = C (W/d - k)^1.5 with standard errors (scipy curve_fit); for
cylinder (the axisymmetric tutorial, orifice diameter D) the 3-D law
Q_hat = C (D/d - k)^2.5; with 4 or more widths also a fit with the
exponent free.
"""

import argparse
import concurrent.futures as cf
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import time

import numpy as np

from . import case as silocase, presets
from .foamdict import read
from .hopperadvice import hopper_eta_relaxation, viscosity_relaxation
from .silodict import PRESETS
from .silomesh import write_mesh_dicts

#: fvSolution PIMPLE ddtFluxCorrection values (ddtFluxCorrection.H)
DDT_FLUX_CORRECTIONS = ("standard", "full", "none")


ROOT = os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))))

FRICTION = {"low": (0.47, 0.38), "medium": (0.62, 0.48),
            "high": (0.77, 0.58)}

SWEEPS = {
    # name: (tutorial, siloDict key, default values)
    "beverloo": ("singleOrifice", "orificeWidth",
                 [4.6875, 7.03125, 9.375, 14.0625, 18.75]),
    "dip": ("twoOrifice", "separation",
            [0.0, 2.34375, 4.6875, 9.375, 18.75, 28.125, 42.1875]),
    # the axisymmetric cylinder: D from 7 d up (at the converged8 preset a
    # smaller orifice puts the viscous number of its cells above 50)
    "cylinder": ("cylinder", "orificeWidth",
                 [7.03125, 9.375, 11.71875, 14.0625, 18.75]),
    # the conical hopper's half-angle (degrees); its flow rates are not
    # yet resolution-independent (docs/numerics.md "The conical hopper")
    "hopper": ("conicalHopper", "hopperHalfAngle", [15, 30, 45, 60]),
}
#: the x axis of the plots of each swept entry
AXIS_LABEL = {"orificeWidth": "W/d", "separation": "L/d",
              "hopperHalfAngle": "half-angle (degrees)"}
#: Beverloo exponent of each Beverloo-type sweep: (W - k)^1.5 for the
#: planar slab, (D - k)^2.5 for the cylinder
BEVERLOO_EXPONENT = {"beverloo": 1.5, "cylinder": 2.5}


def _edit(path, key, value):
    with open(path) as f:
        s = f.read()
    s2, n = re.subn(r"(?m)^(\s*%s\s+)[^;]+;" % re.escape(key),
                    r"\g<1>%s;" % value, s)
    if n != 1:
        raise RuntimeError("%s: entry %s found %d times" % (path, key, n))
    with open(path, "w") as f:
        f.write(s2)


def _value(path, key):
    """The value of the one entry key of a dictionary file."""
    with open(path) as f:
        found = re.findall(r"(?m)^\s*%s\s+([^;]+);" % re.escape(key),
                           f.read())
    if len(found) != 1:
        raise RuntimeError("%s: entry %s found %d times"
                           % (path, key, len(found)))
    return found[0].strip()


def _replace_line(path, key, line):
    with open(path) as f:
        s = f.read()
    s2, n = re.subn(r"(?m)^\s*%s\s+[^;]+;.*$" % key, line, s)
    if n != 1:
        raise RuntimeError("%s: entry %s found %d times" % (path, key, n))
    with open(path, "w") as f:
        f.write(s2)


MODEL_FILES = ("transportProperties", "granularProperties")


def set_eta_max_cap(path, cap):
    """muICoeffs etaMaxCap of a transportProperties: the entry replaced
    where the file has one, else added after etaMax."""
    with open(path) as f:
        has = re.search(r"(?m)^\s*etaMaxCap\s", f.read())
    if has:
        _edit(path, "etaMaxCap", cap)
    else:
        _replace_line(path, "etaMax", r"\g<0>\n        etaMaxCap   %s;" % cap)


def _piso(preset):
    """Whether a preset's steps are one PISO iteration (the viscous-limit
    scheme: one outer iteration, the step bound by maxViscousNo)."""
    return presets.numerics(preset)["fvSolution"]["PIMPLE"][
        "nOuterCorrectors"] == 1


def make_case(case, tutorial, key, value, args):
    shutil.copytree(os.path.join(ROOT, "tutorials", "silo", tutorial), case)
    if args.flowing_start is not None:
        # the tutorial's model files drive the flowing start (to t = T)
        start = os.path.join(case, "constant", "flowingStart")
        os.makedirs(start)
        for name in MODEL_FILES:
            shutil.copy(os.path.join(case, "constant", name), start)
    _edit(os.path.join(case, "system", "siloDict"), key, repr(value))
    silo = os.path.join(case, "system", "siloDict")
    if args.cells is not None:
        _replace_line(silo, "preset", "cellsAcross     %d;" % args.cells)
        silocase.set_scheme(case, "viscousLimit", uniform=True)
    else:
        silocase.set_preset(case, args.preset)
        if args.orifice_cells is not None:
            _replace_line(silo, "preset", "preset          %s;\n"
                          "orificeCells    %d;" % (args.preset,
                                                   args.orifice_cells))
    pimple = {}
    if args.outer_iterations is not None:
        pimple["nOuterCorrectors"] = args.outer_iterations
    if args.ddt_flux_correction is not None:
        pimple["ddtFluxCorrection"] = args.ddt_flux_correction
    if pimple:
        silocase.set_entries(case, "fvSolution", {"PIMPLE": pimple})
    if args.max_delta_t is not None:
        silocase.set_entries(case, "controlDict",
                             {"maxDeltaT": args.max_delta_t})
    if args.fill_height is not None:
        _edit(silo, "fillHeight", repr(args.fill_height))
    _edit(os.path.join(case, "system", "controlDict"), "endTime",
          repr(args.end_time))
    tp = os.path.join(case, "constant", "transportProperties")
    mu_s, dmu = FRICTION[args.friction]
    _edit(tp, "mu_s", repr(mu_s))
    _edit(tp, "dmu", repr(dmu))
    if args.eta_max is not None:
        _edit(tp, "etaMax", repr(args.eta_max))
    if args.eta_max_cap is not None:
        set_eta_max_cap(tp, args.eta_max_cap)
    if args.nonlocal_A is not None:
        _replace_line(tp, "transportModel(?=\\s+muI;)",
                      "    transportModel  %s;"
                      % ("nonlocalFluidity" if args.nonlocal_A > 0
                         else "muI"))
        _edit(tp, "A", repr(args.nonlocal_A))
    if args.xi_max is not None:
        _edit(tp, "xiMax", repr(args.xi_max))
    if args.wall_fluidity is not None:
        _replace_line(tp, "xiMax", "        xiMax       %s;\n"
                      "        wallFluidity %s;" % (
                          args.xi_max if args.xi_max is not None else
                          _value(tp, "xiMax"), args.wall_fluidity))
    gp = os.path.join(case, "constant", "granularProperties")
    if args.phi_g is not None:
        _set_block(gp, "dilatancy",
                   "type linear; phiMax 0.6; phiMin 0.2; phiG %r; "
                   "relaxation 5;" % args.phi_g if args.phi_g > 0
                   else "type none;")
    if args.wall_friction is not None:
        _set_block(gp, "wallFriction",
                   "type HeleShaw; F %r;" % args.wall_friction
                   if args.wall_friction > 0 else "type none;")
    fv = os.path.join(case, "system", "fvSolution")
    if args.coulomb_wall is not None:
        _set_patch(os.path.join(case, "0.orig", "U"), "walls",
                   "type coulombWall; mu_w %r; value uniform (0 0 0);"
                   % args.coulomb_wall)
    eta = args.eta_relaxation
    if eta is None and key == "hopperHalfAngle" and \
            viscosity_relaxation(fv) > hopper_eta_relaxation(value):
        # the tutorial's factor circles at this half-angle (silomesh)
        eta = hopper_eta_relaxation(value)
        print("%s: hopperHalfAngle %g: the viscosity relaxed by %g, which "
              "its loop needs (the tutorial's %g circles)"
              % (case, value, eta, viscosity_relaxation(fv)))
    if args.coulomb_wall is not None or eta is not None:
        # relax(1) would tie the sliding wall cells to the previous outer
        # iterate (docs/numerics.md "2026-12-20"): no equation relaxation
        set_relaxation(fv, viscosity_relaxation(fv) if eta is None else eta,
                       equations=args.coulomb_wall is None)
    if getattr(args, "outer_tolerance", None) is not None:
        set_outer_tolerance(case, *args.outer_tolerance)
    if args.flowing_start is not None:
        # the swept model files, switched on at t = T by case_script
        swept = os.path.join(case, "constant", "swept")
        os.makedirs(swept)
        for name in MODEL_FILES:
            shutil.copy(os.path.join(case, "constant", name), swept)
    # the mesh dictionaries now (the run writes them again): a bad siloDict
    # stops the set-up, not a queued job
    write_mesh_dicts(case)


def _set_patch(path, name, body):
    """Replace the boundaryField entry 'name' of a field file by body."""
    with open(path) as f:
        s = f.read()

    def entry(m):
        ind = m.group(1)
        return "%s%s\n%s{\n%s    %s\n%s}" % (ind, name, ind, ind, body, ind)

    s2, n = re.subn(r"(?m)^([ \t]*)%s\s*\{[^}]*\}" % re.escape(name),
                    entry, s)
    if n != 1:
        raise RuntimeError("%s: patch %s found %d times" % (path, name, n))
    with open(path, "w") as f:
        f.write(s2)


def set_relaxation(path, eta, equations=True):
    """fvSolution's relaxationFactors: fields nu1 eta where eta < 1 (the
    grain viscosity between outer iterations), equations ".*" 1 where
    equations; no block where neither."""
    body = ""
    if eta < 1:
        body += "    fields\n    {\n        nu1             %r;\n    }\n" % eta
    if equations:
        body += "    equations\n    {\n        \".*\"            1;\n    }\n"
    with open(path) as f:
        s = f.read()
    if re.search(r"(?m)^relaxationFactors\s*\{", s):
        _drop_block(path, "relaxationFactors")
        with open(path) as f:
            s = f.read()
    trailer = s.rfind("// ****")
    head, tail = (s, "") if trailer < 0 else (s[:trailer],
                                               "\n" + s[trailer:])
    s = head.rstrip("\n") + "\n" + (
        "\nrelaxationFactors\n{\n" + body + "}\n" if body else "") + tail
    with open(path, "w") as f:
        f.write(s)


def set_outer_tolerance(case, u_tol, eta_tol):
    """fvSolution PIMPLE residualControl: U's initial residual below u_tol
    and the grain viscosity's mean change per grain cell (nu1, norm
    cellMean, outerIterationMonitor) below eta_tol end a step's outer
    iterations."""
    silocase.set_entries(case, "fvSolution", {"PIMPLE": {"residualControl": {
        "U": {"tolerance": u_tol, "relTol": 0},
        "nu1": {"tolerance": eta_tol, "relTol": 0,
                "norm": "cellMean"}}}})


def _drop_block(path, name):
    """Remove the top-level sub-dictionary 'name' of a dictionary file."""
    with open(path) as f:
        s = f.read()
    s2, n = re.subn(r"(?ms)^%s\s*\{.*?^\}\n?" % re.escape(name), "", s)
    if n != 1:
        raise RuntimeError("%s: no %s block" % (path, name))
    with open(path, "w") as f:
        f.write(s2)


def _set_block(path, name, body):
    """Replace the sub-dictionary 'name' of a dictionary file by body."""
    with open(path) as f:
        s = f.read()
    s2, n = re.subn(r"(?ms)^%s\s*\{.*?^\}" % name,
                    "%s\n{\n    %s\n}" % (name, body), s)
    if n != 1:
        raise RuntimeError("%s: no %s block" % (path, name))
    with open(path, "w") as f:
        f.write(s2)

def case_script(case, np_, flowing_start=None, end_time=None, skip=None):
    solve = "granularInterFoam > %s 2>&1"
    decompose = ""
    fit_from = fit_start(flowing_start, skip)
    if np_ > 1:
        _edit(os.path.join(case, "system", "decomposeParDict"),
              "numberOfSubdomains", str(np_))
        _edit(os.path.join(case, "system", "decomposeParDict"), "n",
              "(%d 1 1)" % np_)
        decompose = "decomposePar > log.decomposePar 2>&1; "
        solve = "mpirun -np %d granularInterFoam -parallel > %%s 2>&1" % np_
    run = decompose + solve % "log.granularInterFoam"
    if flowing_start is not None:
        # the second run restarts from the written (decomposed) state
        set_end = "sed -i 's/^endTime .*/endTime %r;/' system/controlDict; "
        run = ("cp constant/flowingStart/* constant; "
               + set_end % flowing_start + decompose
               + solve % "log.granularInterFoam.start"
               + "; cp constant/swept/* constant; "
               + set_end % end_time + solve % "log.granularInterFoam")
    return ("set -e; . %s/etc/bashrc; cd %s; "
            "/usr/bin/python3 -m silofoam.silomesh . --mesh > log.silomesh "
            "2>&1; rm -rf 0; cp -r 0.orig 0; "
            "setFields > log.setFields 2>&1; %s; "
            "siloFlowRate . --skip %r > log.siloFlowRate 2>&1"
            % (ROOT, case, run, fit_from))


case_skip = 8.0
#: the runs' default end (--end-time)
END_TIME = 16.0
#: a case's fit window may differ from the asked one by less than a step
WINDOW_TOL = 0.05


def fit_start(flowing_start, skip):
    """Start of the fit window: --skip, else the flowing start + 4, else
    case_skip (case_script's rule)."""
    if skip is not None:
        return skip
    return case_skip if flowing_start is None else flowing_start + 4.0


def fitted_window(case):
    """[start, end] of a finished case's fit (flowRate.json; nan, nan if
    it does not say), or None."""
    path = os.path.join(case, "flowRate.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f).get("window", [float("nan")] * 2)


def extend_script(case, np_, end_time, skip):
    """Run a finished case on from its latest time to end_time (a restart
    reproduces a straight run: docs/numerics.md "Restart and parallel")
    and fit it again from skip."""
    solve = ("mpirun -np %d granularInterFoam -parallel" % np_ if np_ > 1
             else "granularInterFoam")
    return ("set -e; . %s/etc/bashrc; cd %s; "
            "sed -i 's/^endTime .*/endTime %r;/' system/controlDict; "
            "%s > log.granularInterFoam.extend 2>&1; "
            "siloFlowRate . --skip %r > log.siloFlowRate 2>&1"
            % (ROOT, case, end_time, solve, skip))


def extend_case(case, np_, end_time, skip):
    t0 = time.time()
    proc = subprocess.run(extend_script(case, np_, end_time, skip),
                          shell=True, executable="/bin/bash")
    return proc.returncode, time.time() - t0


def run_case(case, np_, flowing_start=None, end_time=None, skip=None):
    t0 = time.time()
    proc = subprocess.run(case_script(case, np_, flowing_start, end_time,
                                      skip),
                          shell=True,
                          executable="/bin/bash")
    return proc.returncode, time.time() - t0


def beverloo_fit(W, Q, exponent=1.5):
    """C, dC, k, dk of Q = C (W - k)^exponent."""
    from scipy.optimize import curve_fit

    def f(w, C, k):
        return C * np.clip(w - k, 0, None) ** exponent

    (C, k), cov = curve_fit(f, W, Q, p0=(1.0, 1.5))
    err = np.sqrt(np.diag(cov))
    return C, err[0], k, err[1]


def beverloo_fit_free(W, Q, exponent=1.5):
    """C, k and the exponent n of Q = C (W - k)^n, with their standard
    errors (needs at least 4 widths), starting from the fixed-exponent
    fit."""
    from scipy.optimize import curve_fit

    def f(w, C, k, n):
        return C * np.clip(w - k, 1e-12, None) ** n

    C0, _, k0, _ = beverloo_fit(W, Q, exponent)
    p, cov = curve_fit(f, W, Q, p0=(C0, k0, exponent), maxfev=20000)
    err = np.sqrt(np.diag(cov))
    return dict(C=p[0], C_err=err[0], k=p[1], k_err=err[1], n=p[2],
                n_err=err[2])


def main(argv=None):
    ap = argparse.ArgumentParser(prog="silofoam.sweep")
    ap.add_argument("sweep", choices=sorted(SWEEPS))
    ap.add_argument("--values", default=None,
                    help="comma-separated values (d)")
    ap.add_argument("--friction", choices=sorted(FRICTION),
                    default="medium")
    ap.add_argument("--eta-max", type=float, default=None)
    ap.add_argument("--eta-max-cap", choices=("min", "harmonic", "smooth"),
                    default=None, help="muI etaMaxCap: how eta is capped "
                    "at etaMax (default: the tutorial's; harmonic for the "
                    "conical hopper, min elsewhere)")
    ap.add_argument("--nonlocal-A", type=float, default=None, metavar="A",
                    help="nonlocalFluidity with this A (0: muI)")
    ap.add_argument("--xi-max", type=float, default=None,
                    help="nonlocalFluidity cap on xi (d)")
    ap.add_argument("--wall-fluidity", default=None,
                    choices=("zero", "zeroGradient", "local"),
                    help="nonlocalFluidity: g on the walls (default zero)")
    ap.add_argument("--phi-g", type=float, default=None,
                    help="linear dilatancy with this phiG (0: type none)")
    ap.add_argument("--wall-friction", type=float, default=None,
                    metavar="F", help="Hele-Shaw wall friction F = 2 mu_w/W_d"
                    " (0: type none)")
    ap.add_argument("--coulomb-wall", type=float, default=None,
                    metavar="MU", help="the walls patch a coulombWall with "
                    "mu_w = MU (> 0) instead of noSlip")
    ap.add_argument("--preset", choices=tuple(PRESETS), default="standard")
    ap.add_argument("--cells", type=int, default=None,
                    help="cells across the silo instead of a preset")
    ap.add_argument("--orifice-cells", type=int, default=None,
                    metavar="n", help="the preset's scheme with n cells "
                    "across each orifice (a resolution pair)")
    ap.add_argument("--outer-iterations", type=int, default=None,
                    metavar="N", help="N outer iterations per step instead "
                    "of the preset's (fvSolution PIMPLE nOuterCorrectors; "
                    "courant and converged presets)")
    ap.add_argument("--max-delta-t", type=float, default=None,
                    metavar="DT", help="the largest time step DT instead of "
                    "the preset's (controlDict maxDeltaT; courant and "
                    "converged presets; a smaller one, for a time-step study)")
    ap.add_argument("--ddt-flux-correction", default=None,
                    choices=DDT_FLUX_CORRECTIONS,
                    help="the face flux's time-derivative correction "
                    "instead of the scheme's (fvSolution PIMPLE "
                    "ddtFluxCorrection; "
                    "a conical hopper's is full)")
    ap.add_argument("--outer-tolerance", type=float, nargs=2, default=None,
                    metavar=("U_TOL", "ETA_TOL"),
                    help="outer iterations to a tolerance: fvSolution PIMPLE "
                    "residualControl U (initial residual) U_TOL and nu1 "
                    "(the grain viscosity's change, norm cellMean) ETA_TOL, "
                    "up to --outer-iterations per step")
    ap.add_argument("--eta-relaxation", type=float, default=None,
                    metavar="W", help="the grain viscosity relaxed between "
                    "outer iterations by W (fvSolution relaxationFactors "
                    "fields nu1; 1: not relaxed; default: the tutorial's, "
                    "or for a hopper the factor its half-angle needs, 0.2 "
                    "below 30 degrees)")
    ap.add_argument("--fill-height", type=float, default=None, metavar="H",
                    help="the grains filled to H (d) instead of the "
                    "tutorial's (siloDict fillHeight; 0 < H <= its "
                    "siloHeight)")
    ap.add_argument("--end-time", type=float, default=END_TIME)
    ap.add_argument("--skip", type=float, default=None, metavar="T",
                    help="fit the flow rate over t >= T (default 8, or "
                    "the flowing start + 4)")
    ap.add_argument("--flowing-start", type=float, default=None,
                    metavar="T", help="run the tutorial's flowing model to "
                    "t = T first, then the swept settings (fit t >= T + 4)")
    ap.add_argument("--extend", action="store_true",
                    help="cases finished over an earlier window run on "
                    "from their latest time to --end-time and are fitted "
                    "again (without it they are refused)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("-np", dest="np_", type=int, default=1)
    ap.add_argument("--dir", default=None)
    ap.add_argument("--emit-slurm", action="store_true")
    ap.add_argument("--single-limit", type=float, default=None,
                    help="Q_hat of the single orifice of the same W: the "
                    "dip plot draws twice it (the large-L limit)")
    ap.add_argument("--fit-wmin", type=float, default=0.0,
                    help="fit Beverloo only to W >= this (d); smaller "
                    "orifices resolved by a few cells sit on the creeping "
                    "branch (docs/numerics.md)")
    a = ap.parse_args(argv)

    tutorial, key, values = SWEEPS[a.sweep]
    if a.values:
        values = [float(v) for v in a.values.split(",")]
    name = (a.sweep if a.sweep in BEVERLOO_EXPONENT or a.sweep == "hopper"
            else "dip_" + a.friction)
    if a.wall_friction is not None:
        name += "_F%g" % a.wall_friction
    if a.eta_max is not None:
        if not a.eta_max > 0:
            ap.error("--eta-max %g: must be > 0 (leave the option out for "
                     "the tutorial's)" % a.eta_max)
        name += "_etaMax%g" % a.eta_max
    if a.eta_max_cap is not None:
        name += "_cap" + a.eta_max_cap
    if a.phi_g is not None:
        name += "_phiG%g" % a.phi_g
    if a.nonlocal_A is not None:
        name += "_A%g" % a.nonlocal_A
    if a.xi_max is not None:
        name += "_xiMax%g" % a.xi_max
    if a.wall_fluidity is not None:
        if not a.nonlocal_A:
            ap.error("--wall-fluidity needs --nonlocal-A > 0")
        name += "_wall" + a.wall_fluidity
    if a.eta_relaxation is not None:
        if not 0 < a.eta_relaxation <= 1:
            ap.error("--eta-relaxation %g: must lie in (0, 1] (1: the "
                     "viscosity not relaxed)" % a.eta_relaxation)
        name += "_etaRelax%g" % a.eta_relaxation
    if a.coulomb_wall is not None:
        if not a.coulomb_wall > 0:
            ap.error("--coulomb-wall %g: mu_w must be > 0 (leave the option "
                     "out for noSlip walls)" % a.coulomb_wall)
        name += "_muW%g" % a.coulomb_wall
    if a.orifice_cells is not None:
        if a.cells is not None:
            ap.error("--orifice-cells with --cells: give one")
        name += "_%s_n%d" % (a.preset, a.orifice_cells)
    if a.outer_iterations is not None:
        if a.outer_iterations < 2:
            ap.error("--outer-iterations %d: must be >= 2 (leave the option "
                     "out for the preset's)" % a.outer_iterations)
        if _piso(a.preset):
            ap.error("--outer-iterations with --preset %s: its scheme is "
                     "viscousLimit (one PISO iteration per step); use a "
                     "courant or converged preset" % a.preset)
        name += "_outer%d" % a.outer_iterations
    if a.outer_tolerance is not None:
        if a.outer_iterations is None:
            ap.error("--outer-tolerance needs --outer-iterations (the most "
                     "per step)")
        if not all(0 < t < 1 for t in a.outer_tolerance):
            ap.error("--outer-tolerance %g %g: each must lie in (0, 1)"
                     % tuple(a.outer_tolerance))
        name += "_tol%g_%g" % tuple(a.outer_tolerance)
    if a.max_delta_t is not None:
        largest = presets.numerics(a.preset)["controlDict"]["maxDeltaT"]
        if _piso(a.preset):
            ap.error("--max-delta-t with --preset %s: its scheme is "
                     "viscousLimit (its step is bound by maxViscousNo); use "
                     "a courant or converged preset" % a.preset)
        if not 0 < a.max_delta_t <= largest:
            ap.error("--max-delta-t %g: must lie in (0, %g] (the preset's "
                     "own step)" % (a.max_delta_t, largest))
        name += "_dt%g" % a.max_delta_t
    if a.ddt_flux_correction is not None:
        name += "_ddt%s" % a.ddt_flux_correction
    if a.fill_height is not None:
        height = read(os.path.join(ROOT, "tutorials", "silo", tutorial,
                                   "system", "siloDict"))["siloHeight"]
        if not 0 < a.fill_height <= height:
            ap.error("--fill-height %g: must lie in (0, %g] (the %s "
                     "tutorial's siloHeight)" % (a.fill_height, height,
                                                 tutorial))
        name += "_fill%g" % a.fill_height
    if a.skip is not None and not 0 <= a.skip < a.end_time:
        ap.error("--skip %g: must lie in [0, end time = %g)"
                 % (a.skip, a.end_time))
    if a.flowing_start is not None:
        if not 0 < a.flowing_start <= a.end_time - 4:
            ap.error("--flowing-start %g: must lie in (0, end time - 4 = %g]"
                     % (a.flowing_start, a.end_time - 4))
        name += "_flowing%g" % a.flowing_start
    top = os.path.abspath(a.dir or os.path.join(ROOT, "run", "sweeps",
                                                name))
    os.makedirs(top, exist_ok=True)
    cases = []
    for v in values:
        case = os.path.join(top, "%s_%g" % (key, v))
        if not os.path.isdir(case):
            make_case(case, tutorial, key, v, a)
        cases.append((v, case))

    window = (fit_start(a.flowing_start, a.skip), a.end_time)
    todo, extend = [], []
    for v, c in cases:
        got = fitted_window(c)
        if got is None:
            todo.append((v, c))
        elif not all(abs(g - w) <= WINDOW_TOL for g, w in zip(got, window)):
            extend.append((v, c, got))
    if extend and (a.emit_slurm or not a.extend):
        ap.error("%s was fitted over t = %g ... %g, not t = %g ... %g: %s"
                 % ((extend[0][1],) + tuple(extend[0][2]) + window
                    + ("the Slurm script would keep it as it is; delete it, "
                       "or run it on here with --extend" if a.emit_slurm
                       else "pass --extend to run it on from its latest "
                       "time, or delete it",)))
    past = [c for _, c, got in extend if got[1] > a.end_time + WINDOW_TOL]
    if past:
        ap.error("--extend: %s already runs past --end-time %g"
                 % (past[0], a.end_time))
    if a.emit_slurm:
        path = os.path.join(top, "slurm.sh")
        with open(path, "w") as f:
            f.write("#!/bin/bash\n#SBATCH --array=0-%d\n#SBATCH "
                    "--ntasks=%d\n#SBATCH --job-name=%s\ncases=(%s)\n"
                    "case=${cases[$SLURM_ARRAY_TASK_ID]}\n"
                    "[ -f \"$case/flowRate.json\" ] && exit 0\n%s\n"
                    % (len(cases) - 1, a.np_, name,
                       " ".join(c for _, c in cases),
                       case_script("$case", 1, a.flowing_start,
                                   a.end_time, a.skip).replace("cd $case",
                                                       'cd "$case"')))
        print("wrote %s (sbatch %s)" % (path, path))
        return 0

    print("%s: %d cases, %d to run, %d to extend to t = %g, %d at a time"
          % (name, len(cases), len(todo), len(extend), a.end_time, a.jobs))
    failed = []
    with cf.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        futs = {pool.submit(run_case, c, a.np_, a.flowing_start,
                            a.end_time, a.skip): (v, c) for v, c in todo}
        futs.update({pool.submit(extend_case, c, a.np_, a.end_time,
                                 window[0]): (v, c) for v, c, _ in extend})
        done = 0
        for fut in cf.as_completed(futs):
            v, c = futs[fut]
            rc, dt = fut.result()
            done += 1
            if rc:
                failed.append(c)
            print("[%d/%d] %s = %g: %s in %.0f s"
                  % (done, len(futs), key, v, "failed" if rc else "done",
                     dt), flush=True)

    rows = []
    for v, c in cases:
        p = os.path.join(c, "flowRate.json")
        if os.path.exists(p):
            with open(p) as f:
                r = json.load(f)
            rows.append((v, r["Q_hat"], r["Q_hat_stderr"], r["steady"]))
    with open(os.path.join(top, "results.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow([key, "Q_hat", "Q_hat_stderr", "steady"])
        w.writerows(rows)
    summary = {"sweep": name, "rows": rows}
    if a.single_limit is not None:
        summary["doubled_single"] = 2 * a.single_limit
    fit_rows = [r for r in rows if r[0] >= a.fit_wmin]
    if a.sweep in BEVERLOO_EXPONENT and len(fit_rows) >= 3:
        W = np.array([r[0] for r in fit_rows])
        Q = np.array([r[1] for r in fit_rows])
        n = BEVERLOO_EXPONENT[a.sweep]
        C, dC, k, dk = beverloo_fit(W, Q, n)
        summary.update({"C": C, "C_err": dC, "k": k, "k_err": dk,
                        "exponent": n, "fit_wmin": a.fit_wmin})
        print("Beverloo fit (exponent %g): C = %.4f +- %.4f, k = %.3f +- "
              "%.3f" % (n, C, dC, k, dk))
        if len(fit_rows) >= 4:
            free = beverloo_fit_free(W, Q, n)
            summary["free_exponent"] = free
            print("free exponent: n = %.3f +- %.3f, C = %.4f +- %.4f, "
                  "k = %.3f +- %.3f" % (free["n"], free["n_err"], free["C"],
                                        free["C_err"], free["k"],
                                        free["k_err"]))
    with open(os.path.join(top, "results.json"), "w") as f:
        json.dump(summary, f, indent=2)
    plot(top, key, rows, summary)
    for r in rows:
        print("%s = %-8g Q_hat = %.3f +- %.3f %s"
              % (key, r[0], r[1], r[2], "" if r[3] else "(NOT steady)"))
    if failed:
        print("failed: %s" % ", ".join(failed), file=sys.stderr)
        return 1
    return 0


def plot(top, key, rows, summary):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if not rows:
        return
    x = np.array([r[0] for r in rows])
    q = np.array([r[1] for r in rows])
    if "C" in summary:
        n = summary["exponent"]
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        ww = np.linspace(max(summary["k"], 0), x.max() * 1.05, 100)
        ax[0].plot(x, q ** (1 / n), "ko")
        ax[0].plot(ww, (summary["C"] * (ww - summary["k"]) ** n)
                   ** (1 / n), "r-")
        ax[0].set_ylabel(r"$\hat Q^{1/%g}$" % n)
        ax[1].plot(x, q, "ko", label="simulation")
        ax[1].plot(ww, summary["C"] * (ww - summary["k"]) ** n, "r-",
                   label="C (W/d - k)^%g, k = %.2f" % (n, summary["k"]))
        ax[1].set_ylabel(r"$\hat Q$")
        ax[1].legend()
        for a_ in ax:
            a_.set_xlabel(AXIS_LABEL[key])
    else:
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        ax[0].plot(x, q, "ko-")
        ax[0].set_ylabel(r"$\hat Q$")
        q0 = q[np.argmin(x)]
        ax[1].plot(x, q / q0, "ko-")
        if "doubled_single" in summary:
            lim = summary["doubled_single"]
            ax[0].axhline(lim, color="k", ls=":", label="2 x single orifice")
            ax[1].axhline(lim / q0, color="k", ls=":",
                          label="2 x single orifice")
            ax[0].legend()
        ax[1].set_ylabel(r"$\hat Q/\hat Q$(%s = %g)" % (key, x.min()))
        for a_ in ax:
            a_.set_xlabel(AXIS_LABEL.get(key, key))
    fig.tight_layout()
    fig.savefig(os.path.join(top, "results.png"), dpi=100)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
