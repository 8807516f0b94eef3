#!/usr/bin/python3
"""The paper's flow-rate figures from the sweeps under run/sweeps.

    benchmarks/paper_figures.py [--out docs/figures] [--smoke]

For each figure: the sweep directories it reads (run by silofoam.sweep, the
command is in COMMANDS), a PNG in --out and a markdown table in
<out>/README.md.  A figure whose sweeps are missing is listed with the
command that makes them.  Reads flowRate.json of each case; the swept value
is the number in the case folder's name (separation_L, orificeWidth_W) or,
for single flowing-start folders, its _L<value> suffix (default 18.75).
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
sys.path.insert(0, os.path.join(ROOT, "python"))

from silofoam.sweep import beverloo_fit  # noqa: E402

SWEEP = "python3 -m silofoam.sweep"
DIP = "dip"
BEV = "beverloo"
# the 4-cell orifice (W = 4.69 d) sits on the creeping branch at N = 128:
# Beverloo fits use W >= 7 d (docs/numerics.md)
FIT_WMIN = 7.0

# figure: (kind, title, [(label, [sweep folders], command)])
FIGURES = {
    "beverloo": (BEV, "Single orifice: Beverloo (paper Fig. beverloo)", [
        ("mu(I), medium friction", ["beverloo"], SWEEP + " beverloo")]),
    "dip_friction": (DIP, "Dip against bulk friction (paper Fig. dip)", [
        ("low", ["dip_low"], SWEEP + " dip --friction low"),
        ("medium", ["dip_medium"], SWEEP + " dip"),
        ("high, from rest", ["dip_high"], SWEEP + " dip --friction high"),
        ("high, flowing start", ["flowstart_high1*"],
         SWEEP + " dip --friction high --flowing-start 6")]),
    "dip_wall_friction": (DIP, "Dip with Hele-Shaw wall friction", [
        ("F = 0", ["dip_medium"], SWEEP + " dip"),
        ("F = 1/30 (paper 0.5)", ["dip_medium_F0.0333"],
         SWEEP + " dip --wall-friction 0.0333333333333"),
        ("F = 1/15 (paper 1)", ["dip_medium_F0.0667"],
         SWEEP + " dip --wall-friction 0.0666666666667")]),
    "dip_dilatancy": (DIP, "Dip with dilatancy", [
        ("phi_g = 0", ["dip_medium"], SWEEP + " dip"),
        ("phi_g = 0.1", ["dip_medium_phiG0.1"], SWEEP + " dip --phi-g 0.1"),
        ("phi_g = 0.2", ["dip_medium_phiG0.2"], SWEEP + " dip --phi-g 0.2"),
        ("phi_g = 0.4", ["dip_medium_phiG0.4"], SWEEP + " dip --phi-g 0.4")]),
    "dip_nonlocal": (DIP, "Dip with nonlocal fluidity (flowing starts)", [
        ("A = 0 (mu(I))", ["dip_medium"], SWEEP + " dip"),
        ("A = 0.25", ["dip_medium_A0.25_flowing6", "flowstart_A0.25"],
         SWEEP + " dip --nonlocal-A 0.25 --flowing-start 6"),
        ("A = 0.5", ["flowstart_A0.5", "flowstart_A0.5_L*"],
         SWEEP + " dip --nonlocal-A 0.5 --flowing-start 6"),
        ("A = 1", ["dip_medium_A1_flowing6"],
         SWEEP + " dip --nonlocal-A 1 --flowing-start 6")]),
    "beverloo_additions": (BEV, "Beverloo with the extensions (paper Fig. "
                                "beverloo_additions)", [
        ("mu(I)", ["beverloo"], SWEEP + " beverloo"),
        ("wall friction F = 1/30", ["beverloo_F0.0333"],
         SWEEP + " beverloo --wall-friction 0.0333333333333"),
        ("dilatancy phi_g = 0.2", ["beverloo_phiG0.2"],
         SWEEP + " beverloo --phi-g 0.2"),
        ("nonlocal A = 0.5", ["beverloo_A0.5_flowing6"],
         SWEEP + " beverloo --nonlocal-A 0.5 --flowing-start 6"),
        ("nonlocal + wall friction", ["beverloo_F0.0333_A0.5_flowing6"],
         SWEEP + " beverloo --nonlocal-A 0.5 --wall-friction 0.0333333333333"
         " --flowing-start 6"),
        ("nonlocal + dilatancy", ["beverloo_phiG0.2_A0.5_flowing6"],
         SWEEP + " beverloo --nonlocal-A 0.5 --phi-g 0.2 --flowing-start 6")]),
}


def points(folders):
    """{value: Q_hat} from the sweep folders (globs under run/sweeps)."""
    out = {}
    for pattern in folders:
        for top in sorted(glob.glob(os.path.join(SWEEPS, pattern))):
            single = os.path.join(top, "flowRate.json")
            cases = [(top, single)] if os.path.exists(single) else \
                [(c, os.path.join(c, "flowRate.json")) for c in
                 sorted(glob.glob(os.path.join(top, "*_*")))]
            for case, path in cases:
                if not os.path.exists(path):
                    continue
                name = os.path.basename(case)
                m = re.match(r"(?:separation|orificeWidth)_([\d.]+)$", name)
                if m:
                    v = float(m.group(1))
                else:
                    m = re.search(r"_L([\d.]+)$", name)
                    v = float(m.group(1)) if m else 18.75
                with open(path) as f:
                    out.setdefault(v, json.load(f)["Q_hat"])
    return dict(sorted(out.items()))


def figure(name, spec, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    kind, title, curves = spec
    md, missing = ["## %s" % title, ""], []
    data = [(label, points(folders), cmd) for label, folders, cmd in curves]
    values = sorted({v for _, p, _ in data for v in p})
    if not values:
        return ["## %s" % title, "", "No sweeps yet: " + "; ".join(
            "`%s`" % c for _, _, c in curves), ""]
    key = "L/d" if kind == DIP else "W/d"
    fit_col = kind == BEV
    md += ["| %s | " % key + " | ".join("%g" % v for v in values) + " |"
           + (" Beverloo fit, W ≥ %g d |" % FIT_WMIN if fit_col else ""),
           "|---|" + "---|" * (len(values) + fit_col)]
    fig, ax = plt.subplots(1, 2, figsize=(10.5, 4))
    for label, p, cmd in data:
        if not p:
            missing.append("`%s`" % cmd)
            continue
        md.append("| %s | " % label + " | ".join(
            "%.2f" % p[v] if v in p else "" for v in values) + " |")
        x, q = np.array(list(p)), np.array(list(p.values()))
        line, = ax[0].plot(x, q, "o-" if kind == DIP else "o", label=label)
        if kind == DIP:
            if 0.0 in p:
                ax[1].plot(x, q / p[0.0], "o-", color=line.get_color())
        elif (x >= FIT_WMIN).sum() >= 3:
            C, dC, k, dk = beverloo_fit(x[x >= FIT_WMIN], q[x >= FIT_WMIN])
            ww = np.linspace(max(k, 0), x.max() * 1.05, 60)
            ax[0].plot(ww, C * (ww - k) ** 1.5, "-", lw=0.8,
                       color=line.get_color())
            ax[1].plot(x, q ** (2 / 3), "o", color=line.get_color())
            ax[1].plot(ww, (C * (ww - k) ** 1.5) ** (2 / 3), "-", lw=0.8,
                       color=line.get_color())
            md[-1] += " C = %.3f ± %.3f, k = %.2f ± %.2f |" % (C, dC, k, dk)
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
    if missing:
        md += ["Missing: " + "; ".join(missing), ""]
    return md


def smoke_sweeps(args):
    """--smoke: two tiny sweeps (32 cells, t = 0 ... 1) of its own, read in
    place of run/sweeps, and the output beside them."""
    import subprocess
    global SWEEPS
    SWEEPS = os.path.join(ROOT, "benchmarks", "_work", "smoke_paper_figures")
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


def main(argv=None):
    ap = argparse.ArgumentParser(prog="paper_figures.py")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "figures"))
    ap.add_argument("--smoke", action="store_true",
                    help="two tiny sweeps of its own and their figures in "
                    "benchmarks/_work/smoke_paper_figures: a check that it "
                    "runs")
    a = ap.parse_args(argv)
    if a.smoke:
        smoke_sweeps(a)
    os.makedirs(a.out, exist_ok=True)
    md = ["<!-- generated by benchmarks/paper_figures.py -->",
          "# The paper's flow-rate figures, as siloFoam reproduces them", "",
          "Standard preset (N = 128), t = 0 … 16, Q̂ fitted over t ≥ 8 "
          "(t ≥ 10 for flowing starts); F in 1/d (the paper's F/15, "
          "docs/units.md). Commands: tutorials/silo/README.md.", ""]
    for name, spec in FIGURES.items():
        md += figure(name, spec, a.out)
    with open(os.path.join(a.out, "README.md"), "w") as f:
        f.write("\n".join(md))
    print("\n".join(md))
    return 0


if __name__ == "__main__":
    sys.exit(main())
