#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The paper's flow-rate figures from the sweeps under run/sweeps.

    benchmarks/paper_figures.py [--out docs/figures] [--smoke]
    benchmarks/paper_figures.py --preset accurate --pair fast [--run]
        [--only SWEEP,...] [--values V,...] [--jobs J] [-np N] [--emit-slurm]

For each figure: the sweep directories it reads (run by silofoam.sweep, the
command is in FIGURES), a PNG in --out and a markdown table in
<out>/README.md.  A figure whose sweeps are missing, or have only some of
its table's points, is listed with the command that runs them (at a
--preset: this script's --run).  Reads flowRate.json of each case; the
swept value is the number in the case folder's name (separation_L,
orificeWidth_W) or, for single flowing-start folders, its _L<value> suffix
(default 18.75).

Without --preset the sweeps are the standard preset's, in run/sweeps (the
folders of each curve, globs of earlier sessions' names included).
--preset P reads only the first folder of each curve, run/sweeps/P/<name>,
and writes docs/figures/P and docs/paper-comparison.md; --pair Q
adds the same sweeps at preset Q (run/sweeps/Q/<name>) and gives each
point an error bar from the pair (error_bar below).  --run first runs
every missing case of both presets (--only: those sweeps), --jobs cases at
a time, each on -np ranks; finished cases are kept, so it resumes.  It
prints the wall time.  --emit-slurm writes each sweep's job-array script
instead.

With --preset every finished case under run/sweeps/<preset> (and <pair>)
is also kept in benchmarks/results/paper_figures.json (committed; Q_hat,
window, steady flag, mass balance and where the number came from), and a
case missing from run/ is read from there: a new machine regenerates the
figures and docs/paper-comparison.md without rerunning the sweeps.
The kinematic model is fitted the same way to the preset's silos of
KINEMATIC_CASES where run/ has them (benchmarks/results/kinematic.json,
plots kinematic_*.png in --out).
The standard preset's sweeps are not kept there: where the sweeps found
give fewer points than the README in --out shows, nothing is written and
it exits non-zero (a checkout without them cannot wipe the figures).
"""

import argparse
import glob
import json
import os
import re
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SWEEPS = os.path.join(ROOT, "run", "sweeps")
#: every preset case's numbers, kept in git (store_results): {preset:
#: {sweep folder: {case folder: {Q_hat, window, steady, mass_balance,
#: source}}}}
RESULTS = os.path.join(ROOT, "benchmarks", "results", "paper_figures.json")
#: the kinematic model's fits at each preset (store_kinematic): {preset:
#: {silo: silofoam.kinematic's result}}, kept in git
KINEMATIC_RESULTS = os.path.join(ROOT, "benchmarks", "results",
                                 "kinematic.json")
#: the silos the kinematic model is fitted to: (silo, sweep folder, case,
#: time); the two-orifice one over its steady window (docs/numerics.md
#: "2026-12-20")
KINEMATIC_CASES = [("one orifice", "beverloo", "orificeWidth_9.375", "16"),
                   ("two orifices", "dip_medium_t40", "separation_18.75",
                    "36")]
#: the heights it samples (d)
KINEMATIC_HEIGHTS = (10.0, 20.0, 40.0, 60.0, 80.0, 100.0)
#: "high in the silo": from this height up (d)
KINEMATIC_HIGH = 60.0
sys.path.insert(0, os.path.join(ROOT, "python"))

from silofoam.silodict import PRESETS  # noqa: E402
from silofoam.sweep import (END_TIME, WINDOW_TOL, beverloo_fit,  # noqa: E402
                            fit_start)

SWEEP = "python3 -m silofoam.sweep"
DIP = "dip"
BEV = "beverloo"
# the 4-cell orifice (W = 4.69 d) sits on the creeping branch at N = 128:
# Beverloo fits use W >= 7 d (docs/numerics.md)
FIT_WMIN = 7.0

# with wall friction the widely spaced orifices start up slowly (at fast,
# L = 42.19 d rises until t ~ 34, then holds to t = 64; docs/numerics.md
# "2026-12-20"): these sweeps run to t = 40 and are fitted over t >= 32
WALL_WINDOW = " --end-time 40 --skip 32"

# figure: (kind, title, [(label, [sweep folders], command)])
FIGURES = {
    "beverloo": (BEV, "Single orifice: Beverloo (paper Fig. beverloo)", [
        ("mu(I), medium friction", ["beverloo"], SWEEP + " beverloo")]),
    "dip_friction": (DIP, "Dip against bulk friction (paper Fig. dip)", [
        ("low", ["dip_low"], SWEEP + " dip --friction low"),
        ("medium", ["dip_medium"], SWEEP + " dip"),
        ("high, from rest", ["dip_high"], SWEEP + " dip --friction high"),
        ("high, flowing start", ["dip_high_flowing6", "flowstart_high1*"],
         SWEEP + " dip --friction high --flowing-start 6")]),
    "dip_wall_friction": (DIP, "Dip with Hele-Shaw wall friction", [
        ("F = 0", ["dip_medium_t40"], SWEEP + " dip" + WALL_WINDOW),
        ("F = 1/30 (paper 0.5)", ["dip_medium_F0.0333"],
         SWEEP + " dip --wall-friction 0.0333333333333" + WALL_WINDOW),
        # from rest it creeps at accurate (L = 0: 4.73; docs/numerics.md
        # "2026-12-20"): a flowing start, as for high friction; filled to
        # 140 d it drains through a crater that doubles Q-hat between
        # t = 30 and 40, filled to 70 d it is steady from t ~ 10
        # (docs/numerics.md "2026-12-21"); its ends still rise over
        # t = 10 ... 16: fitted over t = 18 ... 26, where all but L = 0
        # are steady (L = 0 peaks and falls as the fill drains;
        # docs/numerics.md "2026-12-21")
        ("F = 1/15 (paper 1), flowing start, fill 70 d",
         ["dip_medium_F0.0667_fill70_flowing6"],
         SWEEP + " dip --wall-friction 0.0666666666667 --fill-height 70"
         " --flowing-start 6 --end-time 26 --skip 18")]),
    "dip_dilatancy": (DIP, "Dip with dilatancy", [
        ("phi_g = 0", ["dip_medium"], SWEEP + " dip"),
        ("phi_g = 0.1", ["dip_medium_phiG0.1"], SWEEP + " dip --phi-g 0.1"),
        ("phi_g = 0.2", ["dip_medium_phiG0.2"], SWEEP + " dip --phi-g 0.2"),
        ("phi_g = 0.4", ["dip_medium_phiG0.4"], SWEEP + " dip --phi-g 0.4")]),
    "dip_nonlocal": (DIP, "Dip with nonlocal fluidity (flowing starts)", [
        ("A = 0 (mu(I))", ["dip_medium"], SWEEP + " dip"),
        ("A = 0.25", ["dip_medium_A0.25_flowing6", "flowstart_A0.25"],
         SWEEP + " dip --nonlocal-A 0.25 --flowing-start 6"),
        ("A = 0.5", ["dip_medium_A0.5_flowing6", "flowstart_A0.5",
                     "flowstart_A0.5_L*"],
         SWEEP + " dip --nonlocal-A 0.5 --flowing-start 6"),
        ("A = 1", ["dip_medium_A1_flowing6"],
         SWEEP + " dip --nonlocal-A 1 --flowing-start 6")]),
    "beverloo_additions": (BEV, "Beverloo with the extensions (paper Fig. "
                                "beverloo_additions)", [
        ("mu(I)", ["beverloo"], SWEEP + " beverloo"),
        # with friction the single orifice filled to the tutorial's 140 d
        # still rises at t = 80, filled to 70 d it is steady from t ~ 12
        # (docs/numerics.md "2026-12-20"): filled to 70 d, from a flowing
        # start as the nonlocal curves (fitted over t = 10 ... 16), and
        # compared with the curves without friction filled to 70 d, fitted
        # over the same window (the fill changes Q-hat by a few per cent,
        # "2026-12-21")
        ("mu(I), fill 70 d", ["beverloo_fill70"],
         SWEEP + " beverloo --fill-height 70 --skip 10"),
        ("nonlocal A = 0.5, fill 70 d", ["beverloo_A0.5_fill70_flowing6"],
         SWEEP + " beverloo --nonlocal-A 0.5 --fill-height 70"
         " --flowing-start 6"),
        ("wall friction F = 1/30, fill 70 d",
         ["beverloo_F0.0333_fill70_flowing6"],
         SWEEP + " beverloo --wall-friction 0.0333333333333 --fill-height 70"
         " --flowing-start 6"),
        ("dilatancy phi_g = 0.2", ["beverloo_phiG0.2"],
         SWEEP + " beverloo --phi-g 0.2"),
        ("nonlocal A = 0.5", ["beverloo_A0.5_flowing6"],
         SWEEP + " beverloo --nonlocal-A 0.5 --flowing-start 6"),
        ("nonlocal + wall friction, fill 70 d",
         ["beverloo_F0.0333_A0.5_fill70_flowing6"],
         SWEEP + " beverloo --nonlocal-A 0.5 --wall-friction 0.0333333333333"
         " --fill-height 70 --flowing-start 6"),
        ("nonlocal + dilatancy", ["beverloo_phiG0.2_A0.5_flowing6"],
         SWEEP + " beverloo --nonlocal-A 0.5 --phi-g 0.2 --flowing-start 6")]),
}


def curve_window(cmd):
    """(start, end) of the fit window a curve's sweep command asks for, with
    silofoam.sweep's defaults: t = 0 ... 16, fitted over t >= 8, or over
    t >= T + 4 after a flowing start to T."""
    arg = cmd.split()

    def option(name, default):
        return float(arg[arg.index(name) + 1]) if name in arg else default
    return (fit_start(option("--flowing-start", None),
                      option("--skip", None)),
            option("--end-time", END_TIME))


#: {first sweep folder: its fit window}
WINDOWS = {}
for _, _, _curves in FIGURES.values():
    for _, _folders, _cmd in _curves:
        if WINDOWS.setdefault(_folders[0], curve_window(_cmd)) != \
                curve_window(_cmd):
            raise AssertionError("FIGURES: sweep %s has two fit windows"
                                 % _folders[0])


def orifice_cells(preset):
    """Cells across an orifice of W = 9.375 d at a preset (graded: its
    orificeCells; uniform: cellsAcross W/siloWidth)."""
    p = PRESETS[preset]
    return (p["graded"]["orificeCells"] if "graded" in p
            else p["cellsAcross"] * 9.375 / 150.0)


def error_bar(q, q_pair, n, n_pair):
    """Richardson's step from q (n cells across an orifice) to the grid
    limit, from the pair q_pair (n_pair cells), first order assumed: the
    lower of the orders measured on the tutorials' silos (1.0 and 1.85,
    docs/accuracy.md), which gives the larger step.  Signed: the limit is
    q + it."""
    if not n > n_pair > 0:
        raise ValueError("error_bar: n = %g must exceed n_pair = %g > 0"
                         % (n, n_pair))
    return (q - q_pair) / (n / n_pair - 1.0)


def sweep_dir(folder, preset=None):
    """run/sweeps/<folder> (the standard preset's sweeps) or
    run/sweeps/<preset>/<folder>."""
    return os.path.join(SWEEPS, folder) if preset is None else \
        os.path.join(SWEEPS, preset, folder)


def case_value(name):
    """The swept value of a case folder's name: separation_L or
    orificeWidth_W, or a single flowing-start folder's _L<value> suffix
    (default 18.75)."""
    m = re.match(r"(?:separation|orificeWidth)_([\d.]+)$", name)
    if m:
        return float(m.group(1))
    m = re.search(r"_L([\d.]+)$", name)
    return float(m.group(1)) if m else 18.75


def _cases(top):
    """[(case name, flowRate.json)] of a sweep folder (or of a single
    case folder), finished cases only."""
    single = os.path.join(top, "flowRate.json")
    cases = [(top, single)] if os.path.exists(single) else \
        [(c, os.path.join(c, "flowRate.json"))
         for c in sorted(glob.glob(os.path.join(top, "*_*")))]
    return [(os.path.basename(c), path) for c, path in cases
            if os.path.exists(path)]


def _record(result):
    """What RESULTS keeps of one case's flowRate.json."""
    return {"Q_hat": result["Q_hat"], "window": result.get("window"),
            "steady": result.get("steady"),
            "mass_balance": result.get("mass_balance_rel_error"),
            "source": "run"}


def load_results():
    if os.path.exists(RESULTS):
        with open(RESULTS) as f:
            return json.load(f)
    return {}


def store_results(presets):
    """Merge every finished case of each curve's sweep folder under
    run/sweeps/<preset> into RESULTS (a case run again replaces its
    record); the number of records written."""
    results, n = load_results(), 0
    for preset in presets:
        for folder in WINDOWS:
            for name, path in _cases(sweep_dir(folder, preset)):
                with open(path) as f:
                    record = _record(json.load(f))
                results.setdefault(preset, {}).setdefault(folder, {})[
                    name] = record
                n += 1
    if n:
        os.makedirs(os.path.dirname(RESULTS), exist_ok=True)
        with open(RESULTS, "w") as f:
            json.dump(results, f, indent=1, sort_keys=True)
    return n


def load_kinematic():
    """KINEMATIC_RESULTS ({} without the file)."""
    if os.path.exists(KINEMATIC_RESULTS):
        with open(KINEMATIC_RESULTS) as f:
            return json.load(f)
    return {}


def store_kinematic(preset, out):
    """Fit the kinematic model (silofoam.kinematic) to each silo of
    KINEMATIC_CASES found under run/sweeps/<preset>, keep the fits in
    KINEMATIC_RESULTS and their plots in out; the number fitted."""
    from silofoam import kinematic
    kept, n = load_kinematic(), 0
    for silo, folder, name, time in KINEMATIC_CASES:
        case = os.path.join(sweep_dir(folder, preset), name)
        if not os.path.isdir(os.path.join(case, time)):
            continue
        try:
            result, samples = kinematic.analyse(
                case, list(KINEMATIC_HEIGHTS), time=time)
        except kinematic.KinematicError as err:
            sys.exit("paper_figures: the kinematic fit of %s failed: %s"
                     % (case, err))
        result["case"] = os.path.relpath(case, ROOT)
        kept.setdefault(preset, {})[silo] = result
        os.makedirs(out, exist_ok=True)
        kinematic.plot(result, samples, os.path.join(
            out, "kinematic_%s.png" % silo.replace(" ", "_")))
        n += 1
    if n:
        with open(KINEMATIC_RESULTS, "w") as f:
            json.dump(kept, f, indent=1, sort_keys=True)
    return n


def kinematic_section(preset):
    """The figures README's lines on the kinematic fits kept for preset
    (none kept: none). Lists, not tables: table_points counts tables."""
    fits, md = load_kinematic().get(preset, {}), []
    for silo, _, _, _ in KINEMATIC_CASES:
        if silo not in fits:
            continue
        r = fits[silo]
        heights = r["heights"]
        md += ["- %s (`%s`, t = %s): global B = %.2f d, Q = %.2f per "
               "orifice (area flux); at y = %s d: B(y) = %s d, peak "
               "velocity μ(I)/model = %s." % (
                   silo, r["case"], r["time"], r["B"], r["Q"],
                   ", ".join("%g" % h["height"] for h in heights),
                   ", ".join("%.2f" % h["B_height"] for h in heights),
                   ", ".join("%.2f" % h["peak_ratio"] for h in heights)),
               "", "![kinematic %s](kinematic_%s.png)" % (
                   silo, silo.replace(" ", "_")), ""]
    if md:
        md = ["## The kinematic model fitted to μ(I) (paper Fig. "
              "kinematic_compare)", "", "Lines: the Nedderman–Tüzün model with one "
              "global B; points: U_y sampled where α ≥ 0.5 "
              "(silofoam.kinematic).", ""] + md
    return md


def preset_cases(folder, preset):
    """{case name: record} of one curve at preset: the cases under
    run/sweeps/<preset>/<folder>, or where that has none, the records
    kept in RESULTS (so the figures and the comparison regenerate on a
    machine without the sweeps)."""
    cases = {}
    for name, path in _cases(sweep_dir(folder, preset)):
        with open(path) as f:
            cases[name] = (path, _record(json.load(f)))
    kept = load_results().get(preset, {}).get(folder, {})
    for name, record in kept.items():
        cases.setdefault(name, ("%s: %s/%s/%s" % (os.path.relpath(
            RESULTS, ROOT), preset, folder, name), record))
    return cases


def points(folders, preset=None):
    """{value: Q_hat} from the sweep folders (globs under run/sweeps), or
    at a preset from its first folder's cases (preset_cases), each
    checked against the curve's fit window."""
    out = {}
    if preset is not None:
        window = WINDOWS.get(folders[0])
        for name, (where, record) in sorted(
                preset_cases(folders[0], preset).items()):
            if window is not None:
                _check_window(where, record, window)
            out.setdefault(case_value(name), record["Q_hat"])
        return dict(sorted(out.items()))
    for pattern in folders:
        for top in sorted(glob.glob(os.path.join(SWEEPS, pattern))):
            for name, path in _cases(top):
                with open(path) as f:
                    out.setdefault(case_value(name), json.load(f)["Q_hat"])
    return dict(sorted(out.items()))


def _check_window(path, result, window):
    """A preset's case must be fitted over its curve's window: a case run
    with other settings would enter the figure unseen."""
    got = result.get("window")
    if got is None or any(abs(g - w) > WINDOW_TOL
                          for g, w in zip(got, window)):
        raise SystemExit("paper_figures.py: %s: fitted over t = %s, but "
                         "its curve asks for t = %g ... %g; rerun it, or "
                         "refit it with siloFlowRate --skip %g" % (
                             path, "%g ... %g" % tuple(got) if got else
                             "(no window)", window[0], window[1],
                             window[0]))


def unsteady(folders, preset):
    """The values of a curve at preset (its first folder) whose case is
    not steady (silofoam.flowrate's flag: the halves of its window
    disagree)."""
    if preset is None:
        return set()
    return {case_value(name) for name, (_, record) in
            preset_cases(folders[0], preset).items()
            if record.get("steady") is False}


def measured(folders, preset, pair):
    """({value: Q_hat}, {value: Richardson step}) of one curve's sweep
    folders (points); no steps without a pair."""
    p = points(folders, preset)
    bar = {}
    if pair is not None and p:
        q = points(folders, pair)
        bar = {v: error_bar(p[v], q[v], orifice_cells(preset),
                            orifice_cells(pair)) for v in p if v in q}
    return p, bar


def rerun_command(folder, cmd, preset=None, pair=None, values=()):
    """The command that runs a curve's sweep (values: only those): its
    silofoam.sweep command at the standard preset, else paper_figures'
    --run at the preset and its pair."""
    only = " --values " + ",".join("%g" % v for v in values) if values \
        else ""
    if preset is None:
        return "`%s%s`" % (cmd, only)
    return "`benchmarks/paper_figures.py --preset %s%s --run --only %s%s`" \
        % (preset, " --pair %s" % pair if pair else "", folder, only)


def figure(name, spec, out, preset=None, pair=None):
    """The figure's PNG in out and its markdown lines.  With pair: each
    point carries error_bar's step to the grid limit (table: +step)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    kind, title, curves = spec
    md, missing, marked = ["## %s" % title, ""], [], False
    incomplete = []
    data = [(label,) + measured(folders, preset, pair)
            + ((folders[0], cmd), unsteady(folders, preset))
            for label, folders, cmd in curves]
    values = sorted({v for _, p, _, _, _ in data for v in p})
    if not values:
        return ["## %s" % title, "", "No sweeps yet: " + "; ".join(
            rerun_command(*sweep, preset=preset, pair=pair)
            for _, _, _, sweep, _ in data), ""]
    key = "L/d" if kind == DIP else "W/d"
    fit_col = kind == BEV
    md += ["| %s | " % key + " | ".join("%g" % v for v in values) + " |"
           + (" Beverloo fit, W ≥ %g d |" % FIT_WMIN if fit_col else ""),
           "|---|" + "---|" * (len(values) + fit_col)]
    fig, ax = plt.subplots(1, 2, figsize=(10.5, 4))
    for label, p, bar, sweep, moving in data:
        if not p:
            missing.append(rerun_command(*sweep, preset=preset, pair=pair))
            continue
        marked |= bool(moving)
        gaps = [v for v in values if v not in p]
        if gaps:
            incomplete.append("%s at %s = %s (%s)" % (
                label, key, ", ".join("%g" % v for v in gaps),
                rerun_command(*sweep, preset=preset, pair=pair,
                              values=gaps)))
        md.append("| %s | " % label + " | ".join(
            ("%.2f" % p[v] + (" %+.2f" % bar[v] if v in bar else "")
             + (" †" if v in moving else ""))
            if v in p else "" for v in values) + " |")
        x, q = np.array(list(p)), np.array(list(p.values()))
        e = np.array([bar.get(v, 0.0) for v in p])
        # the bar spans the point and its Richardson limit
        yerr = [np.clip(-e, 0, None), np.clip(e, 0, None)]
        line = ax[0].errorbar(x, q, yerr=yerr if bar else None,
                              fmt="o-" if kind == DIP else "o", capsize=2,
                              label=label)[0]
        if kind == DIP:
            if 0.0 in p:
                r = q / p[0.0]
                er = (q + e) / (p[0.0] + bar.get(0.0, 0.0)) - r
                ax[1].errorbar(x, r, yerr=[np.clip(-er, 0, None),
                                           np.clip(er, 0, None)]
                               if bar else None, fmt="o-", capsize=2,
                               color=line.get_color())
        elif (x >= FIT_WMIN).sum() >= 3:
            wide = x >= FIT_WMIN
            C, dC, k, dk = beverloo_fit(x[wide], q[wide])
            ww = np.linspace(max(k, 0), x.max() * 1.05, 60)
            ax[0].plot(ww, C * (ww - k) ** 1.5, "-", lw=0.8,
                       color=line.get_color())
            ax[1].plot(x, q ** (2 / 3), "o", color=line.get_color())
            ax[1].plot(ww, (C * (ww - k) ** 1.5) ** (2 / 3), "-", lw=0.8,
                       color=line.get_color())
            md[-1] += " C = %.3f ± %.3f, k = %.2f ± %.2f" % (C, dC, k, dk)
            if bar and all(v in bar for v in x[wide]):
                C0, _, k0, _ = beverloo_fit(x[wide], (q + e)[wide])
                md[-1] += "; at the limits C = %.3f, k = %.2f" % (C0, k0)
            md[-1] += " |"
    ax[0].set_xlabel(key)
    ax[1].set_xlabel(key)
    ax[0].set_ylabel(r"$\hat Q$")
    ax[1].set_ylabel(r"$\hat Q/\hat Q(L=0)$" if kind == DIP
                     else r"$\hat Q^{2/3}$")
    ax[0].legend(fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, name + ".png"), dpi=90)
    plt.close(fig)
    md += ["", "![%s](%s.png)" % (name, name), ""]
    windows = [(label, WINDOWS[folders[0]]) for label, folders, _ in curves]
    if any(w != (fit_start(None, None), END_TIME) for _, w in windows):
        md += ["Q̂ fitted over: " + "; ".join(
            "%s t = %g … %g" % (label, w[0], w[1]) for label, w in windows)
            + ".", ""]
    if marked:
        md += ["† not steady: the fitted Q̂ of the window's two halves "
               "differ by more than 2 %.", ""]
    if missing:
        md += ["Missing: " + "; ".join(missing), ""]
    if incomplete:
        md += ["Not yet run: " + "; ".join(incomplete), ""]
    return md


def sweeps(only=None):
    """{first folder: silofoam.sweep arguments} of every curve (only: those
    folders)."""
    out = {}
    for _, _, curves in FIGURES.values():
        for _, folders, cmd in curves:
            if only is None or folders[0] in only:
                out[folders[0]] = cmd.split()[3:]
    return out


def run_sweeps(a):
    """--run: every missing case of the chosen sweeps at --preset (and
    --pair), through silofoam.sweep (which keeps finished cases)."""
    import time
    from silofoam import sweep
    only = a.only.split(",") if a.only else None
    todo = sweeps(only)
    if only and set(only) - set(todo):
        raise SystemExit("paper_figures.py: --only %s: no such sweep; "
                         "allowed: %s" % (sorted(set(only) - set(todo))[0],
                                          ", ".join(sweeps())))
    start = time.monotonic()
    for preset in [a.preset] + ([a.pair] if a.pair else []):
        for folder, args in todo.items():
            argv = args + ["--preset", preset, "--dir",
                           sweep_dir(folder, preset), "--jobs", str(a.jobs),
                           "-np", str(a.np_)]
            if a.values:
                argv += ["--values", a.values]
            if a.emit_slurm:
                argv.append("--emit-slurm")
            if a.extend:
                argv.append("--extend")
            print("paper_figures: %s at %s" % (folder, preset), flush=True)
            if sweep.main(argv):
                raise SystemExit("paper_figures.py: sweep %s at %s failed"
                                 % (folder, preset))
    print("paper_figures: wall time %.0f s" % (time.monotonic() - start))


def claim_beverloo_k(preset, pair):
    p, bar = measured(["beverloo"], preset, pair)
    W = np.array([w for w in p if w >= FIT_WMIN])
    if len(W) < 3:
        return None
    q = np.array([p[w] for w in W])
    _, _, k, dk = beverloo_fit(W, q)
    text = "k = %.2f ± %.2f d" % (k, dk)
    if all(w in bar for w in W):
        k0 = beverloo_fit(W, q + np.array([bar[w] for w in W]))[2]
        text += ", %.2f d at the limits" % k0
    return text, "disagree" if abs(k - 1.92) > 3 * dk else "agree", None


def _depth(p, bar, values):
    """The dip over the separations values of one curve (p, bar from
    measured): (L, min over 0 < L < L_max of Q(L)/Q(L_max), the same
    ratio at the Richardson limits where bar has the points, L_max), or
    None with fewer than two inner separations."""
    top = max(values)
    inner = [v for v in values if 0 < v < top]
    if len(inner) < 2:
        return None
    L = min(inner, key=lambda v: p[v])
    r = p[L] / p[top]
    r0 = ((p[L] + bar[L]) / (p[top] + bar[top])
          if L in bar and top in bar else None)
    return L, r, r0, top


def _dip(folders, preset, pair):
    """_depth of a curve over all its separations."""
    p, bar = measured(folders, preset, pair)
    return _depth(p, bar, list(p)) if p else None


#: the standard preset's dips (docs/figures/README.md), for the frictions
#: without a sweep at the chosen preset
STANDARD_DIP = {"low": "no minimum (57.30 at 18.75 d, 57.25 at 42.19 d)",
                "medium": "0.955 at 4.69 d",
                "high": "creeps from rest (3.6–6.7); from a flowing start "
                        "0.87 at 4.69 d"}


#: a dip is a minimum at least this far below Q(L_max) (the paper: low
#: friction "does not dip significantly")
DIP_DEPTH = 0.02


def claim_dip_friction(preset, pair):
    out, verdicts, standard = [], [], []
    # high friction is bistable at coarse grids (from rest it creeps):
    # its flowing start, where measured, is a second high-friction curve
    for friction, folder, dips in (("low", "dip_low", False),
                                   ("medium", "dip_medium", True),
                                   ("high", "dip_high", True),
                                   ("high, flowing start",
                                    "dip_high_flowing6", True)):
        d = _dip([folder], preset, pair)
        if d is None:
            if friction in STANDARD_DIP:
                standard.append("%s %s" % (friction, STANDARD_DIP[friction]))
            continue
        L, r, r0, top = d
        out.append("%s: min Q̂(L)/Q̂(%g) = %.3f at L = %g d%s" % (
            friction, top, r, L, "" if r0 is None else
            " (%.3f at the limits)" % r0))
        verdicts.append((r < 1 - DIP_DEPTH) == dips)
    if not out:
        return None
    if standard:
        out.append("*standard: %s*" % "; ".join(standard))
    return "; ".join(out), ("agree" if all(verdicts) else "disagree") + (
        "" if not standard else " (%d of 3 frictions at this preset)"
        % (3 - len(standard))), (
        "A dip counts when its minimum is at least %g %% below Q̂(L_max) "
        "(the paper: low friction \"does not dip significantly\")."
        % (100 * DIP_DEPTH))


def claim_large_L(preset, pair):
    p, bar = measured(["dip_medium"], preset, pair)
    if 0.0 not in p or len(p) < 2:
        return None
    top = max(p)
    r = p[top] / p[0.0]
    text = "Q̂(%g)/Q̂(0) = %.3f" % (top, r)
    if top in bar and 0.0 in bar:
        text += " (%.3f at the limits)" % ((p[top] + bar[top])
                                            / (p[0.0] + bar[0.0]))
    single, _ = measured(["beverloo"], preset, pair)
    if 9.375 in single and 18.75 in p:
        text += "; Q̂(18.75)/(2 Q̂ of one orifice) = %.3f" % (
            p[18.75] / (2 * single[9.375]))
    if abs(r - 0.7) > 0.05:
        return text, "disagree", None
    return text, "agree", (
        "At the standard preset the ratio is 0.591: the merged 2W opening "
        "has twice the cells of each W orifice, so the grid costs it less "
        "(its ratio to L = 28 d falls with N, docs/accuracy.md \"How the "
        "compared answers depend on the grid\"); resolved, the paper's "
        "1/√2 holds.")


def _relative(folders, base, preset, pair):
    """{L: (Q̂/Q̂_base, the same at the Richardson limits or None)} where
    both curves have the point."""
    p, bar = measured(folders, preset, pair)
    b, bbar = measured(base, preset, pair)
    return {v: (p[v] / b[v], (p[v] + bar[v]) / (b[v] + bbar[v])
                if v in bar and v in bbar else None)
            for v in p if v in b}


def _signed(x):
    """x with one decimal and its sign, the minus as the tables' −."""
    return ("%+.1f" % x).replace("-", "−")


def _percent(rel):
    return ", ".join("%s %% at L = %g d%s" % (
        _signed(100 * (r - 1)), v, "" if r0 is None else
        " (%s %% at the limits)" % _signed(100 * (r0 - 1)))
        for v, (r, r0) in rel.items())


def claim_kinematic(preset, pair):
    """The kinematic model's fits at preset (KINEMATIC_RESULTS): its
    global B, how B(y) varies, and the peak velocity of μ(I) over the
    model's from KINEMATIC_HIGH up (below 1: flatter, the paper's plug
    flow)."""
    fits = load_kinematic().get(preset)
    if not fits:
        return None
    texts, flatter, spread = [], [], []
    for silo, _, _, _ in KINEMATIC_CASES:
        if silo not in fits:
            continue
        r = fits[silo]
        B = [h["B_height"] for h in r["heights"]]
        high = [h["peak_ratio"] for h in r["heights"]
                if h["height"] >= KINEMATIC_HIGH]
        texts.append("%s, t = %s: global B = %.2f d; B(y) %.2f d at %g d "
                     "… %.2f d at most; peak velocity μ(I)/kinematic "
                     "%.2f–%.2f from %g d up" % (
                         silo, r["time"], r["B"], B[0],
                         r["heights"][0]["height"], max(B), min(high),
                         max(high), KINEMATIC_HIGH))
        flatter.append(max(high) < 1)
        spread.append(max(B) / min(B))
    if not texts:
        return None
    return "; ".join(texts), "agree" if all(flatter) else "disagree", (
        "The μ(I) profiles are flatter than the model's from %g d up, as "
        "the paper says; but one B does not fit: B(y) varies by a factor "
        "of %.1f–%.1f between %g and %g d (tutorials/silo/README.md "
        "\"Kinematic model\")." % (KINEMATIC_HIGH, min(spread),
                                     max(spread), KINEMATIC_HEIGHTS[0],
                                     KINEMATIC_HEIGHTS[-1]))


#: the half-width of "about" in the paper's relative claims (-20 %, half)
ABOUT = 0.05
#: the normalised large-L value counts as unchanged within this share
SAME_LARGE_L = 0.05


#: the wall-friction row's note where its sweeps were measured
WALL_FRICTION_NOTE = (
    "Both curves over t = 32 … 40: with friction the tall column starts "
    "up slowly (at fast, L = 42.19 d rises until t ≈ 34 at fill 140 d; "
    "at fill 100 d it is steady from t ≈ 12 at the same Q̂), and without "
    "it the merged orifice drifts +2 % after t = 16 (docs/numerics.md "
    "\"2026-12-20\"). F = 1/15 is filled to 70 d (filled to 140 d it "
    "drains through a crater, and Q̂ doubles between t = 30 and 40, "
    "\"2026-12-21\") and fitted over t = 18 … 26, where every L but 0 "
    "is steady; the merged orifice peaks and falls as the 70 d fill "
    "drains (105.2 over t = 18 … 22, 91.8 over 22 … 26, \"2026-12-21\"), "
    "so F = 1/15's large-L ratio is not final. Friction raises Q̂, "
    "though, where the paper's "
    "lowers it: the walls carry part of the weight, and the pressure "
    "above the orifices falls (\"2026-12-20\"). The standard preset's "
    "−28 % is its PISO steps, under which the sink makes the slow cells "
    "jitter: at N = 96 the same mesh gives −22.9 % with PISO and −4.9 % "
    "with 4 outer iterations.")


#: the wall-friction curves: (F in 1/d, sweep folder), F growing
WALL_FRICTION_SERIES = [("1/30", "dip_medium_F0.0333"),
                        ("1/15", "dip_medium_F0.0667_fill70_flowing6")]


def claim_wall_friction(preset, pair):
    # every curve over the wall-friction window (the merged orifice, L =
    # 0, is not steady by t = 16 even without friction); each F's dip is
    # compared with F = 0's, and with the smaller F's, over the
    # separations both have
    base = "dip_medium_t40"
    p0, bar0 = measured([base], preset, pair)
    if 0.0 not in p0:
        return None
    dips, against, deeper, same = [], [], [], []
    smaller = None
    for F, folder in WALL_FRICTION_SERIES:
        pF, barF = measured([folder], preset, pair)
        common = sorted(v for v in pF if v in p0)
        dF = _depth(pF, barF, common) if 0.0 in common else None
        if dF is None:
            continue
        d0, top = _depth(p0, bar0, common), common[-1]
        over = ("" if common == sorted(p0) else " over L = %s d" % ", ".join(
            "%g" % v for v in common))
        text = ("F = %s: min Q̂(L)/Q̂(%g)%s = %.3f at L = %g d%s, against "
                "%.3f at %g d without" % (
                    F, top, over, dF[1], dF[0], "" if dF[2] is None else
                    " (%.3f at the limits)" % dF[2], d0[1], d0[0]))
        deeper.append(dF[1] < d0[1])
        if smaller is not None and all(v in smaller[1] for v in common):
            ds = _depth(smaller[1], smaller[2], common)
            text += " and %.3f at %g d with F = %s" % (ds[1], ds[0],
                                                      smaller[0])
            deeper.append(dF[1] < ds[1])
        large = pF[top] / pF[0.0], p0[top] / p0[0.0]
        text += "; Q̂(%g)/Q̂(0) = %.3f against %.3f" % (top, large[0],
                                                       large[1])
        still = sorted(set(common) & unsteady([folder], preset))
        if still:
            text += " (not steady at L = %s d)" % ", ".join("%g" % v
                                                           for v in still)
        dips.append(text)
        same.append(abs(large[0] / large[1] - 1) <= SAME_LARGE_L)
        against.append("F = %s against F = 0: " % F + _percent(
            _relative([folder], [base], preset, pair)))
        smaller = (F, pF, barF)
    if not dips:
        return None
    deeper, same = all(deeper), all(same)
    verdict = ("agree" if deeper and same else
               "%s on the dip, %s on the large-L value" % (
                   "agree" if deeper else "disagree",
                   "agree" if same else "disagree"))
    return "; ".join(dips + against), verdict, WALL_FRICTION_NOTE


def _along(series, values, usable, preset, pair):
    """The curves of series ((label, folder), in order) measured at the
    separations values: each is taken while usable(the separations shared
    so far and its own) holds. (The separations the taken curves share,
    sorted; [(label, folder, points)])."""
    shared, curves = set(values), []
    for label, folder in series:
        p, _ = measured([folder], preset, pair)
        keep = shared & set(p)
        if usable(keep):
            shared = keep
            curves.append((label, folder, p))
    return sorted(shared), curves


def _not_steady(name, curves, values, preset):
    """'name = label at L = … d' for each curve's points among values that
    are not steady."""
    out = []
    for label, folder, _ in curves:
        still = sorted(set(values) & unsteady([folder], preset))
        if still:
            out.append("%s = %s at L = %s d" % (
                name, label, ", ".join("%g" % v for v in still)))
    return out


#: why the paper's dilatancy cannot be matched: its sign
DILATANCY_SIGN_NOTE = (
    "The paper's source ∇·u = +(1/ρ)Dρ/Dt has the sign opposite to mass "
    "conservation; siloFoam's default conserves grain mass, and the "
    "paper's form destroys grains (60 % of the outflow per time unit, "
    "docs/numerics.md \"The paper's sign\"). What the paper's code did "
    "with its density cannot be reproduced from its text.")

#: what the accurate dilatancy curves measured (docs/numerics.md
#: "2026-12-21"), before the sign
DILATANCY_NOTE = (
    "Dilatancy lowers the packing at the outlets by about 10 % at every "
    "separation (α = 0.89–0.91 of φ_max at φ_g = 0.2 over t = 10 … 16), "
    "the size of the loss at large L; at close orifices the exit speed "
    "rises instead (L = 2.34 d: 4.07 against 3.46, Q̂/2W, without "
    "dilatancy at accurate, 3.92 against 3.59 at fast), so Q̂ rises there, "
    "and the more so the finer the grid: the close-orifice gains are not "
    "converged. "
    "The large-L flows fall most, which removes the dip, as at the "
    "standard preset (docs/choosing-models.md). ")

#: the dilatancy curves (φ_g, sweep folder), from rest
DILATANCY_SERIES = [("0.1", "dip_medium_phiG0.1"),
                    ("0.2", "dip_medium_phiG0.2"),
                    ("0.4", "dip_medium_phiG0.4")]


def claim_dilatancy(preset, pair):
    """φ_g = 0.2 against μ(I) (the paper: −20 %); where the curves have
    L = 0, the paper's two claims along φ_g, over the separations the
    φ_g's share: the dip stays at every φ_g (a minimum DIP_DEPTH below
    Q̂(L_max)), and Q̂(L)/Q̂(0) dips deeper as φ_g grows."""
    base = "dip_medium"
    rel = _relative(["dip_medium_phiG0.2"], [base], preset, pair)
    if not rel:
        return None
    ok = all(abs(r - 0.8) <= ABOUT for r, _ in rel.values())
    text = "φ_g = 0.2 against φ_g = 0: " + _percent(rel)
    verdict = "agree" if ok else "disagree"
    p0, _ = measured([base], preset, pair)
    # a φ_g whose points would leave L = 0 or fewer than two L between 0
    # and the largest is left out
    shared, curves = _along(
        DILATANCY_SERIES, p0, lambda keep: 0.0 in keep and len(
            [v for v in keep if 0 < v < max(keep)]) >= 2, preset, pair)
    if not curves:
        return text, verdict, None
    inner = [v for v in shared if v > 0]
    normalised, dips, change = [], [], []
    for phi, folder, pa in [("0", base, p0)] + curves:
        normalised.append((phi, min(pa[v] for v in inner) / pa[0.0]))
        dips.append((phi, _depth(pa, {}, shared)))
        if folder == base:
            continue
        r = [pa[v] / p0[v] - 1 for v in shared]
        change.append("%s %s … %s %%" % (phi, _signed(100 * min(r)),
                                         _signed(100 * max(r))))
    moving = _not_steady("φ_g", curves, shared, preset)
    top = shared[-1]
    text += ("; over L = %s d: against φ_g = 0 %s; min Q̂(L)/Q̂(%g) along "
             "φ_g: %s; min Q̂(L)/Q̂(0): %s" % (
                 ", ".join("%g" % v for v in shared), ", ".join(change), top,
                 ", ".join("%s %.3f at %g d" % (phi, d[1], d[0])
                           for phi, d in dips),
                 ", ".join("%s %.3f" % n for n in normalised)))
    if moving:
        text += " (not steady: %s)" % "; ".join(moving)
    gone = [phi for phi, d in dips if d[1] >= 1 - DIP_DEPTH]
    deeper = all(b[1] < a[1] for a, b in zip(normalised, normalised[1:]))
    verdict = ("%s on the factor, %s on the dip (%s), %s on the normalised "
               "dip (%s)" % (
                   verdict, "disagree" if gone else "agree",
                   "none at φ_g = %s" % ", ".join(gone) if gone
                   else "at every φ_g", "agree" if deeper else "disagree",
                   "deeper as φ_g grows" if deeper
                   else "not deeper at each step"))
    return text, verdict, DILATANCY_NOTE + DILATANCY_SIGN_NOTE


#: the nonlocal curves (A, sweep folder), flowing starts
NONLOCAL_SERIES = [("0.25", "dip_medium_A0.25_flowing6"),
                   ("0.5", "dip_medium_A0.5_flowing6"),
                   ("1", "dip_medium_A1_flowing6")]


def claim_nonlocal(preset, pair):
    A, base = "dip_medium_A0.5_flowing6", "dip_medium"
    rel = _relative([A], [base], preset, pair)
    if not rel:
        return None
    half = all(abs(r - 0.5) <= ABOUT for r, _ in rel.values())
    text = "A = 0.5 against μ(I): " + _percent(rel)
    verdict = "%s on the factor" % ("agree" if half else "disagree")
    pA, _ = measured([A], preset, pair)
    p0, _ = measured([base], preset, pair)
    common = sorted(v for v in pA if v in p0)
    inner = [v for v in common if 0 < v < common[-1]]
    if len(inner) >= 2:
        # the dip depths over the same separations
        rA = min(pA[v] for v in inner) / pA[common[-1]]
        r0 = min(p0[v] for v in inner) / p0[common[-1]]
        text += ("; min Q̂(L)/Q̂(%g) over L = %s d: %.3f against %.3f "
                 "for μ(I)" % (common[-1], ", ".join("%g" % v
                                                      for v in inner),
                               rA, r0))
        verdict += ", %s on the dip (%s)" % (
            "agree" if rA > r0 else "disagree",
            "shallower" if rA > r0 else "deeper")
        # the same depth along A, over the separations the A's share with
        # μ(I) and A = 0.5; an A whose points would leave fewer than two
        # inner ones (or drop the largest L) is left out
        shared, curves = _along(
            NONLOCAL_SERIES, common, lambda keep: common[-1] in keep and len(
                [v for v in keep if 0 < v < common[-1]]) >= 2, preset, pair)
        inner_s = [v for v in shared if 0 < v < shared[-1]]
        if len(curves) > 1:
            top = shared[-1]
            series = ["0 %.3f" % (min(p0[v] for v in inner_s) / p0[top])]
            for a, folder, pa in curves:
                series.append("%s %.3f" % (a, min(pa[v] for v in inner_s)
                                           / pa[top]))
            moving = _not_steady("A", curves, shared, preset)
            text += "; the same along A%s: %s" % (
                "" if shared == common else " (over L = %s d)" % ", ".join(
                    "%g" % v for v in inner_s), ", ".join(series))
            if moving:
                text += " (not steady: %s)" % "; ".join(moving)
    return text, verdict, (
        "The reduction shrinks with the resolution: −17, −14 and −13 % at "
        "N = 96, 128 and 160 (docs/choosing-models.md), a few per cent "
        "here, so the paper's factor of 2 is not a resolved result of "
        "this model. The dip's trend with A turns with the grid: deeper as "
        "A grows at standard (0.955, 0.891, 0.748 for A = 0, 0.5, 1), "
        "shallower here, where the 42.19 d points still fall at t = 16 "
        "(docs/numerics.md \"2026-12-20\").")


#: the single-orifice curves of Fig. beverloo_additions: (name, sweep
#: folder, the folder it is compared with: μ(I), or nonlocal alone, at the
#: same fill)
BEVERLOO_EXTENSIONS = [
    ("nonlocal", "beverloo_A0.5_flowing6", "beverloo"),
    ("dilatancy", "beverloo_phiG0.2", "beverloo"),
    ("wall friction", "beverloo_F0.0333_fill70_flowing6", "beverloo_fill70"),
    ("dilatancy with nonlocal", "beverloo_phiG0.2_A0.5_flowing6",
     "beverloo_A0.5_flowing6"),
    ("wall friction with nonlocal", "beverloo_F0.0333_A0.5_fill70_flowing6",
     "beverloo_A0.5_fill70_flowing6")]
#: the curves the extensions are compared with: {folder: name}
BEVERLOO_BASES = {"beverloo": "μ(I)", "beverloo_fill70": "μ(I) filled to 70 d",
                  "beverloo_A0.5_fill70_flowing6": "nonlocal filled to 70 d"}


def _beverloo_k(folder, preset):
    """Beverloo's k (d) fitted to a single-orifice curve over W >= FIT_WMIN,
    or None with fewer than three such widths."""
    p = points([folder], preset)
    W = np.array(sorted(w for w in p if w >= FIT_WMIN))
    if len(W) < 3:
        return None
    return beverloo_fit(W, np.array([p[w] for w in W]))[2]


def claim_beverloo_extensions(preset, pair):
    """Fig. beverloo_additions: each extension's Q̂ against μ(I) (the
    combined ones against nonlocal alone; the wall-friction ones against
    the curve without friction at their fill) at every width both curves
    have, their Beverloo k, and the paper's four statements: nonlocal and
    dilatancy lower Q̂, nonlocal the more; wall friction raises it at small
    W and lowers it at large W (a smaller k); with nonlocal present,
    dilatancy and wall friction lower Q̂, by less than without it."""
    rel = {}
    for name, folder, base in BEVERLOO_EXTENSIONS:
        r = _relative([folder], [base], preset, pair)
        if r:
            rel[name] = r
    if not rel:
        return None

    def share(name):
        return np.mean([r for r, _ in rel[name].values()])

    def widths(ws):
        return ", ".join("%g" % w for w in sorted(ws))

    def length(k):
        return ("%.2f" % k).replace("-", "−")
    parts, every = [], points(["beverloo"], preset)
    for name, folder, base in BEVERLOO_EXTENSIONS:
        if name not in rel:
            continue
        r = [rel[name][w][0] - 1 for w in sorted(rel[name])]
        parts.append("%s %s … %s %%%s" % (
            name, _signed(100 * min(r)), _signed(100 * max(r)),
            "" if set(rel[name]) == set(every)
            else " (W = %s d)" % widths(rel[name])))
    text = ("against μ(I) (with nonlocal: against nonlocal alone; with "
            "wall friction: without it at the same fill) at W = %s d: "
            % widths(every) + "; ".join(parts))
    names = dict(BEVERLOO_BASES)
    names.update((f, n) for n, f, _ in BEVERLOO_EXTENSIONS)
    ks = {f: _beverloo_k(f, preset) for f in names}
    ks = {f: k for f, k in ks.items() if k is not None}
    if len(ks) > 1:
        text += "; k = " + ", ".join("%s %s d" % (names[f], length(k))
                                     for f, k in ks.items())
    moving = []
    for name, folder, _ in BEVERLOO_EXTENSIONS:
        still = sorted(set(rel.get(name, ())) & unsteady([folder], preset))
        if still:
            moving.append("%s at W = %s d" % (
                name, ", ".join("%g" % w for w in still)))
    if moving:
        text += " (not steady: %s)" % "; ".join(moving)
    verdicts = []
    lower = [n for n in ("nonlocal", "dilatancy") if n in rel]
    if lower:
        ok = all(r < 1 for n in lower for r, _ in rel[n].values())
        verdicts.append("%s on the decrease (%s)" % (
            "agree" if ok else "disagree", " and ".join(lower)))
    if len(lower) == 2:
        ok = share("nonlocal") < share("dilatancy")
        verdicts.append("%s on nonlocal the stronger (mean %s against "
                        "%s %%)" % ("agree" if ok else "disagree",
                                    _signed(100 * (share("nonlocal") - 1)),
                                    _signed(100 * (share("dilatancy") - 1))))
    _, friction, without = BEVERLOO_EXTENSIONS[2]
    if "wall friction" in rel and friction in ks and without in ks:
        W = sorted(rel["wall friction"])
        narrow, wide = (rel["wall friction"][w][0] for w in (W[0], W[-1]))
        for ok, what in (
                (narrow > 1, "at small W (%s %% at W = %g d)"
                 % (_signed(100 * (narrow - 1)), W[0])),
                (wide < 1, "at large W (%s %% at W = %g d)"
                 % (_signed(100 * (wide - 1)), W[-1])),
                (ks[friction] < ks[without], "on k (%s against %s d)"
                 % (length(ks[friction]), length(ks[without])))):
            verdicts.append("%s on wall friction %s" % (
                "agree" if ok else "disagree", what))
    for alone in ("dilatancy", "wall friction"):
        both = alone + " with nonlocal"
        if alone in rel and both in rel:
            ok = share(alone) < share(both) < 1
            verdicts.append("%s on %s with nonlocal (mean %s against %s %% "
                            "without)" % (
                                "agree" if ok else "disagree", alone,
                                _signed(100 * (share(both) - 1)),
                                _signed(100 * (share(alone) - 1))))
    return text, ", ".join(verdicts), BEVERLOO_EXTENSIONS_NOTE


#: the Beverloo extensions row's note where its sweeps were measured
BEVERLOO_EXTENSIONS_NOTE = (
    "The wall-friction curves are filled to 70 d, from a flowing start "
    "(filled to 140 d the single orifice with friction still speeds up at "
    "t = 80; filled to 70 or 100 d it gives the same Q̂ from t ≈ 12, "
    "docs/numerics.md \"2026-12-20\") and compared with the curves "
    "without friction filled to 70 d, fitted over the same t = 10 … 16; "
    "the others are filled to the tutorial's 140 d. Without friction the "
    "fill of 70 d runs 1.2–8.1 % faster than 140 d, the narrow orifices "
    "the most: mostly the η_max = 1800 cap, under which more of a deeper "
    "bulk is capped (at 5400: 1.3 %, fast, W = 4.69 d; \"2026-12-21\"). "
    "Friction raises Q̂ at every width, as on the two-orifice silo: the "
    "front and back walls carry part of the weight (\"2026-12-20\"). "
    "Nonlocal fluidity's reduction, −13 % at the standard preset, shrinks "
    "with the grid, as on the two-orifice silo.")


#: The paper's claims: (claim, the paper's number, measurement at the
#: chosen preset or None, (ours, verdict, reason) from the standard-preset
#: studies of docs/ where the preset has no sweep, the reason of a
#: disagreement)
CLAIMS = [
    ("Beverloo k ≈ 1.92 (single orifice, μ(I))", "k = 1.92 d (n = 8: "
     "256 cells across the silo, 16 across W)", claim_beverloo_k,
     ("standard: k = 1.85 ± 0.07 d", "agree at standard only"),
     "k is a grid effect. On uniform meshes k ≈ 0.47 d + 1.19 Δx "
     "(docs/accuracy.md), so the lip loses about one cell per edge; with "
     "the lip resolved (graded meshes, harmonic face viscosity) k falls "
     "to a few tenths of d. The paper's 1.92 d is 3.3 cells of its grid "
     "(Δx = 0.59 d)."),
    ("Beverloo with the extensions (single orifice): nonlocal A = 0.5 and "
     "dilatancy φ_g = 0.2 lower Q̂, nonlocal the more; wall friction F = "
     "1/30 raises it at small W and lowers it at large W (a smaller k); "
     "with nonlocal present, dilatancy and wall friction lower Q̂ by less "
     "than without it",
     "no numbers (Fig. beverloo_additions's points)",
     claim_beverloo_extensions,
     ("standard (W = 7–14 d, docs/figures/README.md): nonlocal −13.5 … "
      "−13.2 %, dilatancy −3.8 … +5.4 %, wall friction −51.8 … −28.1 % "
      "(k −1.99 against 1.85 d); with nonlocal: dilatancy +24.1 … "
      "+33.8 %, wall friction −31.1 … −9.2 %", "not determined: the "
      "standard preset's PISO steps make the friction sink jitter"),
     "The standard preset's wall friction is its PISO steps' (see the "
     "wall-friction row)."),
    ("The dip appears for medium and high friction, not for low",
     "low: monotone; medium and high: a minimum near L ≈ 5–10 d",
     claim_dip_friction,
     ("standard: low 57.25 at 42.19 d, no minimum below it (monotone); "
      "medium min 0.955 at 4.69 d; high from rest creeps (3.6–6.7), "
      "flowing start 35.4 at 4.69 d against 40.7 at 42.19 d",
      "agree (standard)"), ""),
    ("Hele-Shaw wall friction deepens the dip; the normalised large-L "
     "value does not depend on F", "deeper dip as F grows; the same "
     "Q̂(L)/Q̂(0) at large L", claim_wall_friction,
     ("standard, F = 1/30 (paper 0.5): min Q̂(L)/Q̂(42.19) = 0.737 at "
      "2.34 d against 0.955 without; Q̂(42.19)/Q̂(0) = 1.24 against 0.59",
      "not determined: the time scheme decides (standard: agree on the "
      "dip, disagree on the large-L value)"),
     "The standard preset's −28 % is its PISO steps, under which the sink "
     "makes the slow cells jitter: at N = 96 the same mesh gives −22.9 % "
     "with PISO and −4.9 % with 4 outer iterations; with converged steps "
     "F = 1/30 raises Q̂ by about 8 % (docs/numerics.md \"2026-12-20\")."),
    ("Dilatancy φ_g = 0.2 lowers Q̂ by about 20 %; the dip stays at every "
     "φ_g, and Q̂(L)/Q̂(0) dips deeper as φ_g grows", "−20 %; a dip at "
     "φ_g = 0.1, 0.2, 0.4; deeper normalised dip", claim_dilatancy,
     ("standard: +4.2 % (49.52 against 47.52 at L = 18.75 d); between "
      "the grid limits +0.5 ± 2.1 %; the paper's sign "
      "(`divergenceSign paper`, graded8): the run compacts the lip and the "
      "guard stops it at t = 0.66", "disagree"), DILATANCY_SIGN_NOTE),
    ("Nonlocal A = 0.5 gives about half the flow rate, with a weaker dip",
     "×0.5, shallower dip", claim_nonlocal,
     ("standard, g = 0 on walls: −14 % (40.77), between the grid limits "
      "−14 ± 5 %; dip 0.891 at A = 0.5 against 0.955 (deeper); "
      "`zeroGradient`/`local` walls remove the dip but take ≤ 6 % of Q̂",
      "disagree"),
     "No wall condition on g reproduces both (docs/numerics.md \"Nonlocal "
     "fluidity\"); with ξ capped at 10 d the fluidity is pulled down only "
     "near the walls. Not run at the accurate preset."),
    ("The normalised large-L limit is about 0.7 (1/√2 from Beverloo with "
     "k = 0)", "Q̂(L → ∞)/Q̂(0) ≈ 0.7", claim_large_L,
     ("standard: Q̂(42.19)/Q̂(0) = 0.591", "disagree"),
     "Beverloo gives 2 (W − k)^1.5/(2W − k)^1.5 = 0.70 for k ≈ 0.2 d, "
     "but the merged 2W opening runs faster than that law of the single "
     "W orifice predicts, while at L = 18.75 d each orifice gives about "
     "what a single one does (the ratio to twice the single orifice)."),
    ("The extended model (wall friction, dilatancy, nonlocal) is closer "
     "to the experiments the paper cites", "qualitatively closer to "
     "Fullard et al. (2019), amaranth", None,
     ("not compared", "not tested"),
     "The experimental flow rates are neither in the paper's text nor in "
     "this repository."),
    ("The kinematic model: one fitted B; μ(I) profiles flatter high in "
     "the silo (plug flow)", "no number for B; flatter μ(I) profiles "
     "above", claim_kinematic,
     ("standard, t = 15: global B = 4.85 d (one orifice), 5.15 d (two); "
      "B(y) grows from 1.4 d at 10 d to 9.6 d at 40 d; peak velocity "
      "μ(I)/kinematic 0.74–0.88 from 40 d up", "agree"),
     "A height-independent B does not fit: B(y) varies sevenfold "
     "(tutorials/silo/README.md \"Kinematic model\")."),
]


def comparison(preset, pair, path):
    """docs/paper-comparison.md: one row per claim, measured at preset
    where its sweeps exist, otherwise the standard-preset studies."""
    lines = ["<!-- generated by benchmarks/paper_figures.py -->",
             "# The paper's claims against siloFoam", "",
             "Measured rows: preset %s%s, from the sweeps of "
             "docs/figures/%s (`benchmarks/paper_figures.py --preset %s%s "
             "--run`). Rows marked *standard* come from the standard "
             "preset's studies (uniform N = 128, 18–26 %% below the grid "
             "limit; docs/figures/README.md, docs/accuracy.md, "
             "docs/numerics.md) because their sweeps have not been run at "
             "%s." % (preset, "" if pair is None else
                      " with the Richardson step from the pair with " + pair,
                      preset, preset, "" if pair is None else
                      " --pair " + pair, preset), "",
             "| claim | paper | siloFoam | verdict "
             "| why they differ, or a note |",
             "|---|---|---|---|---|"]
    for claim, paper, compute, standard, reason in CLAIMS:
        got = compute(preset, pair) if compute else None
        if got is None:
            ours, verdict = standard
            ours = "*%s*" % ours
        else:
            ours, verdict, measured_reason = got
            ours = "%s: %s" % (preset, ours)
            reason = measured_reason or reason
        lines.append("| %s | %s | %s | %s | %s |"
                     % (claim, paper, ours, verdict, reason))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return lines


def smoke_sweeps(args):
    """--smoke: two tiny sweeps (32 cells, t = 0 ... 1) of its own, read in
    place of run/sweeps, and the output beside them."""
    import subprocess
    global SWEEPS, RESULTS
    SWEEPS = os.path.join(ROOT, "benchmarks", "_work", "smoke_paper_figures")
    RESULTS = os.path.join(SWEEPS, "results.json")
    args.out = SWEEPS
    for sweep, folder, values in (("dip", "dip_medium", "0,9.375"),
                                  ("beverloo", "beverloo",
                                   "9.375,18.75,28.125")):
        subprocess.run(
            ". %s/etc/bashrc && /usr/bin/python3 -m silofoam.sweep %s "
            "--values %s --cells 32 --end-time 1 --skip 0.5 --dir %s "
            "> /dev/null" % (ROOT, sweep, values,
                             os.path.join(SWEEPS, folder)),
            shell=True, executable="/bin/bash", check=True)


def table_points(path):
    """How many measured points the markdown tables of a figures README
    hold (cells that start with a number; 0 without the file)."""
    if not os.path.exists(path):
        return 0
    n = 0
    for line in open(path, encoding="utf-8"):
        if line.startswith("| ") and not line.startswith(("| L/d", "| W/d")):
            n += sum(bool(re.match(r"-?\d+\.\d", c.strip()))
                     for c in line.strip().strip("|").split("|")[1:])
    return n


def found_points(preset):
    """How many points the figures would show at preset, counted as
    table_points counts them."""
    return sum(len(points(folders, preset))
               for _, _, curves in FIGURES.values()
               for _, folders, _ in curves)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="paper_figures.py")
    ap.add_argument("--out", default=None,
                    help="default docs/figures (docs/figures/<preset>)")
    ap.add_argument("--preset", choices=tuple(PRESETS), default=None,
                    help="sweeps in run/sweeps/<preset> (default: the "
                    "standard preset's, run/sweeps)")
    ap.add_argument("--pair", choices=tuple(PRESETS), default=None,
                    help="the coarser preset of the error bars")
    ap.add_argument("--run", action="store_true",
                    help="run the missing cases first (needs --preset)")
    ap.add_argument("--only", default=None,
                    help="--run: these sweeps (comma-separated)")
    ap.add_argument("--values", default=None,
                    help="--run: these values of each sweep only (its "
                    "defaults otherwise)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("-np", dest="np_", type=int, default=1)
    ap.add_argument("--emit-slurm", action="store_true")
    ap.add_argument("--extend", action="store_true",
                    help="--run: cases finished over an earlier window run "
                    "on to their curve's (silofoam.sweep --extend)")
    ap.add_argument("--smoke", action="store_true",
                    help="two tiny sweeps of its own and their figures in "
                    "benchmarks/_work/smoke_paper_figures: a check that it "
                    "runs")
    a = ap.parse_args(argv)
    if (a.run or a.pair) and a.preset is None:
        ap.error("--run and --pair need --preset")
    if a.pair and not orifice_cells(a.preset) > orifice_cells(a.pair):
        ap.error("--pair %s: must have fewer orifice cells than --preset %s"
                 % (a.pair, a.preset))
    if a.smoke:
        smoke_sweeps(a)
    # the comparison goes to docs/ beside the default figures, or into
    # an explicit --out
    compare_to = os.path.join(a.out or os.path.join(ROOT, "docs"),
                              "paper-comparison.md")
    if a.out is None:
        a.out = os.path.join(ROOT, "docs", "figures",
                             *([a.preset] if a.preset else []))
    if a.run:
        run_sweeps(a)
        if a.emit_slurm:
            return 0
    if a.preset is not None:
        n = store_results([a.preset] + ([a.pair] if a.pair else []))
        print("paper_figures: %d cases of run/sweeps kept in %s"
              % (n, os.path.relpath(RESULTS, ROOT)))
    readme = os.path.join(a.out, "README.md")
    have, found = table_points(readme), found_points(a.preset)
    if found < have:
        # a checkout without the sweeps (the standard preset's are not in
        # the results file) must not wipe the figures made from them
        sys.exit("paper_figures: %s shows %d measured points, but the "
                 "sweeps found give %d: nothing written (run the missing "
                 "sweeps, or give --out another folder)"
                 % (os.path.relpath(readme, ROOT), have, found))
    os.makedirs(a.out, exist_ok=True)
    if a.preset is not None:
        n = store_kinematic(a.preset, a.out)
        print("paper_figures: %d kinematic fits kept in %s"
              % (n, os.path.relpath(KINEMATIC_RESULTS, ROOT)))
    if a.preset is None:
        head = ("Standard preset (N = 128), t = 0 … 16, Q̂ fitted over "
                "t ≥ 8 (t ≥ 10 for flowing starts); F in 1/d (the paper's "
                "F/15, docs/units.md). Commands: tutorials/silo/README.md.")
    else:
        head = ("Preset %s (%g cells across an orifice), t = 0 … 16, Q̂ "
                "fitted over t ≥ 8, unless a figure lists its curves' "
                "windows; F in 1/d "
                "(the paper's F/15, docs/units.md)." % (
                    a.preset, orifice_cells(a.preset)))
        if a.pair:
            head += (" Each Q̂ is followed by its Richardson step to the "
                     "grid limit from the pair with preset %s (%g cells), "
                     "first order assumed; the plots' bars span it."
                     % (a.pair, orifice_cells(a.pair)))
        head += (" Made by `benchmarks/paper_figures.py --preset %s%s "
                 "--run`." % (a.preset, " --pair " + a.pair if a.pair
                              else ""))
    md = ["<!-- generated by benchmarks/paper_figures.py -->",
          "# The paper's flow-rate figures, as siloFoam reproduces them", "",
          head, ""]
    for name, spec in FIGURES.items():
        md += figure(name, spec, a.out, a.preset, a.pair)
    if a.preset is not None:
        md += kinematic_section(a.preset)
    with open(readme, "w") as f:
        f.write("\n".join(md))
    print("\n".join(md))
    if a.preset is not None:
        print("\n".join(comparison(a.preset, a.pair, compare_to)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
