# SPDX-License-Identifier: GPL-3.0-or-later
"""Flow rate out of a silo from granularInterFoam's function-object logs.

Reads, under CASE/postProcessing/,
  grainVolume/<t0>/volFieldValue.dat       volIntegrate(alpha.grains)
  <outlet>Flux/<t0>/surfaceFieldValue.dat  sum(alphaPhi0.grains) sum(phi)
(the names the silo tutorials use; restarts add folders <t0>, later ones
win where times overlap), and reports

  Q_hat = Q/sqrt(g d^5), Q the grain volume rate through a slab of
  thickness d (the mesh is one grain diameter thick) or, for an
  axisymmetric silo (siloDict geometry axisymmetric), out of the whole
  cylinder: the wedge's rate times pi/sin(angle/2) (docs/units.md); Q from
  a least-squares line through the grain volume for t >= tSkip, with the
  standard error of the slope; the slopes of the window's two halves and
  a steadiness flag (they agree within --steady-tol); the mass balance
  max|V(t) + outflow(t) - V(0)|/V(0), with outflow the time integral of the
  grain flux the alpha equation used (alphaPhi0), which must close to 1e-6.

Default tSkip: the paper skips its first time unit, sqrt(15 d/g) = 3.873
in siloFoam's units (the paper's length unit is 15 d, docs/units.md).
"""

import argparse
import glob
import json
import math
import os
import sys

import numpy as np

from . import discretisation, silodict
from .fitwindow import FitWindowError, check_window
from .foamdict import read

PAPER_TIME_UNIT = math.sqrt(15.0)


class FlowRateError(RuntimeError):
    pass


def read_series(case, name):
    """Concatenate postProcessing/name/*/<file>.dat; later starts win."""
    folders = glob.glob(os.path.join(case, "postProcessing", name, "*"))
    if not folders:
        raise FlowRateError("no postProcessing/%s in %s" % (name, case))
    folders.sort(key=lambda f: float(os.path.basename(f)))
    data = None
    for folder in folders:
        files = sorted(glob.glob(os.path.join(folder, "*.dat")))
        if not files:
            continue
        arr = np.loadtxt(files[0], comments="#", ndmin=2)
        if arr.size == 0:
            continue
        if data is not None:
            data = data[data[:, 0] < arr[0, 0] - 1e-12]
            data = np.vstack([data, arr])
        else:
            data = arr
    if data is None:
        raise FlowRateError("postProcessing/%s holds no data" % name)
    return data


def case_units(case):
    """(d, g, rho_grain) from the case dictionaries."""
    tp = read(os.path.join(case, "constant", "transportProperties"))
    grains = tp[tp["phases"][0]]
    rho = float(grains["rho"])
    coeffs = grains.get(grains["transportModel"] + "Coeffs", grains)
    d = float(coeffs["d"])
    gval = read(os.path.join(case, "constant", "g"))["value"]
    g = math.sqrt(sum(float(x) ** 2 for x in gval))
    return d, g, rho


def fit_line(t, v):
    A = np.vstack([t, np.ones_like(t)]).T
    coef, res, _, _ = np.linalg.lstsq(A, v, rcond=None)
    n = len(t)
    resid = v - A @ coef
    s2 = float(resid @ resid) / max(n - 2, 1)
    se = math.sqrt(s2 / float(((t - t.mean()) ** 2).sum()))
    return coef[0], se


def analyse(case, outlets, t_skip=PAPER_TIME_UNIT, t_end=None,
            steady_tol=0.02):
    vol = read_series(case, "grainVolume")
    d, g, rho = case_units(case)
    t, V = vol[:, 0], vol[:, 1]
    flux = None
    for name in outlets:
        s = read_series(case, name + "Flux")
        if flux is None:
            tf, flux = s[:, 0], s[:, 1].copy()
        else:
            if len(s) != len(tf) or np.max(np.abs(s[:, 0] - tf)) > 1e-9:
                raise FlowRateError("outlet logs have different times")
            flux = flux + s[:, 1]
    geometry, factor = silodict.geometry_factor(case)
    scale = math.sqrt(g * d ** 5) / factor

    # Mass balance: V(t) + integral of outflow = V(0)
    balance = None
    if flux is not None:
        if len(tf) != len(t) or np.max(np.abs(tf - t)) > 1e-9:
            raise FlowRateError("grainVolume and outlet logs differ in time")
        dt = np.diff(np.concatenate([[t[0] - (t[1] - t[0])], t])) \
            if len(t) > 1 else np.zeros(1)
        # first logged step: its dt is not known from the log
        cum = np.cumsum(dt[1:] * flux[1:])
        V0 = V[0] + 0.0
        err = np.abs(V[1:] + cum - V0) / abs(V0)
        balance = float(err.max()) if len(err) else 0.0

    try:
        check_window(t_skip, t_end, float(t[-1]), "logged sample")
    except FitWindowError as err:
        raise FlowRateError("%s: %s" % (case, err)) from None
    t_end = t[-1] if t_end is None else t_end
    win = (t >= t_skip) & (t <= t_end)
    if win.sum() < 4:
        raise FlowRateError("fewer than 4 samples in the fit window "
                            "[%g, %g]" % (t_skip, t_end))
    tw, Vw = t[win], V[win]
    slope, se = fit_line(tw, Vw)
    half = len(tw) // 2
    s1, _ = fit_line(tw[:half], Vw[:half])
    s2, _ = fit_line(tw[half:], Vw[half:])
    Q = -slope
    result = {
        "case": os.path.abspath(case),
        "Q_hat": Q / scale,
        "Q_hat_stderr": se / scale,
        "mass_rate": rho * Q * factor,
        "window": [float(tw[0]), float(tw[-1])],
        "Q_hat_first_half": -s1 / scale,
        "Q_hat_second_half": -s2 / scale,
        "steady": bool(abs(s1 - s2) <= steady_tol * abs(slope)),
        "steady_tol": steady_tol,
        "mass_balance_rel_error": balance,
        "units": {"d": d, "g": g, "rho_grain": rho},
        "geometry": geometry,
        "geometry_factor": factor,
    }
    return result, (t, V, tf if flux is not None else None, flux)


def plot(result, series, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t, V, tf, flux = series
    rho = result["units"]["rho_grain"]
    scale = math.sqrt(result["units"]["g"] * result["units"]["d"] ** 5)
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].plot(t, rho * V, "k-", label="grain mass in silo")
    a, b = result["window"]
    slope = -result["Q_hat"] * scale
    m = (t >= a) & (t <= b)
    v0 = np.mean(V[m]) - slope * np.mean(t[m])
    ax[0].plot(t[m], rho * (v0 + slope * t[m]), "r--",
               label=r"fit, $\hat Q$ = %.3f $\pm$ %.3f"
               % (result["Q_hat"], result["Q_hat_stderr"]))
    ax[0].set_xlabel(r"$t/\sqrt{d/g}$")
    ax[0].set_ylabel(r"mass / ($\rho d^3$)")
    ax[0].legend()
    if flux is not None:
        ax[1].plot(tf, flux / scale, "b-", lw=0.5, label="outlet flux")
    ax[1].axhline(result["Q_hat"], color="r", ls="--", label="fit")
    ax[1].axvspan(a, b, color="0.9")
    ax[1].set_xlabel(r"$t/\sqrt{d/g}$")
    ax[1].set_ylabel(r"$\hat Q = Q/\sqrt{g d^5}$")
    ax[1].legend()
    if "discretisation_error" in result:
        fig.suptitle(r"$\pm$ statistical only; " + discretisation.describe(
            result["discretisation_error"]), fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="siloFlowRate",
        description="Flow rate Q_hat = Q/sqrt(g d^5) of a silo case")
    ap.add_argument("case", nargs="?", default=".")
    ap.add_argument("--outlets", default=None,
                    help="comma-separated outlet patches (default: every "
                    "postProcessing/*Flux log)")
    ap.add_argument("--skip", type=float, default=PAPER_TIME_UNIT,
                    help="start of the fit window (default sqrt(15) = "
                    "the paper's first time unit)")
    ap.add_argument("--end", type=float, default=None)
    ap.add_argument("--steady-tol", type=float, default=0.02)
    ap.add_argument("--plot", default="flowRate.png")
    ap.add_argument("--json", default="flowRate.json")
    a = ap.parse_args(argv)
    if a.outlets:
        outlets = a.outlets.split(",")
    else:
        outlets = sorted(os.path.basename(p)[:-4] for p in
                         glob.glob(os.path.join(a.case, "postProcessing",
                                                "*Flux")))
    try:
        res, series = analyse(a.case, outlets, a.skip, a.end, a.steady_tol)
    except (FlowRateError, OSError, KeyError, ValueError) as err:
        print("siloFlowRate: ERROR: %s" % err, file=sys.stderr)
        return 1
    res["outlets"] = outlets
    res["discretisation_error"] = discretisation.measured_error(a.case)
    with open(os.path.join(a.case, a.json), "w") as f:
        json.dump(res, f, indent=2)
    plot(res, series, os.path.join(a.case, a.plot))
    print("Q_hat = %.4f +- %.4f  (window %.3g..%.3g; halves %.4f / %.4f; "
          "%s)" % (res["Q_hat"], res["Q_hat_stderr"], res["window"][0],
                   res["window"][1], res["Q_hat_first_half"],
                   res["Q_hat_second_half"],
                   "steady" if res["steady"] else "NOT steady"))
    print("  (± is the fit's statistical error; %s)"
          % discretisation.describe(res["discretisation_error"]))
    if res["mass_balance_rel_error"] is not None:
        print("mass balance: max relative error %.3g"
              % res["mass_balance_rel_error"])
    print("wrote %s, %s" % (a.plot, a.json))
    return 0


if __name__ == "__main__":
    sys.exit(main())
