# SPDX-License-Identifier: GPL-3.0-or-later
"""Nedderman-Tuzun kinematic model fitted to a simulated silo.

The kinematic model (paper Eqs. kinematic1hole and kinematic2hole) treats
each orifice as a point source on the floor y = 0:

    v(x, y) = -sum_i Q_i / sqrt(4 pi B y) exp(-(x - x_i)^2 / (4 B y))

with x_i the orifice centres (for two orifices of width W and edge-to-edge
gap L: the silo axis +- (L/2 + W/2)), Q_i the flow rate of each orifice
(volume per unit time and unit thickness, i.e. the 2-D area flux) and B a
diffusion length.  The integral of v over an unbounded line is -sum Q_i at
every height.

This tool samples the vertical velocity U_y of a case on horizontal lines
(OpenFOAM's ``sets`` function object run by ``postProcess``), then fits by
least squares

* one global B (and Q, unless --fix-Q gives it) over all heights,
* B per height with that Q, to show how B drifts with height,
* for two orifices also B and Q on the lowest height only ("fitted near the
  bottom only"),

and reports the RMS misfit per height and the ratio of the simulated to
the model peak velocity (below 1: the mu(I) profile is flatter), in JSON
and as a paper-style plot (lines: model, points: simulation).  Only the grain region is used (alpha
>= 0.5 on the sampled line).

Why Python on sampled data: the model is a closed form, the fit is a small
least-squares problem (scipy), and sampling with the standard ``sets``
function object works on any case, serial or reconstructed.

    python3 -m silofoam.kinematic CASE [CASE ...] [--heights 10,20,40,80]

Lengths in d, velocities in sqrt(g d) (docs/units.md).
"""

import argparse
import glob
import json
import math
import os
import subprocess
import sys

import numpy as np

from .silodict import GeometryError, read_silo_dict

__all__ = ["KinematicError", "velocity", "fit", "sample_case", "main"]


class KinematicError(ValueError):
    """Bad input to the kinematic model; the message names it."""


def velocity(x, y, B, Q, centres):
    """Vertical velocity of the kinematic model (negative = downward)."""
    if not B > 0:
        raise KinematicError("kinematic model: B = %r; allowed: (0, inf)"
                             % (B,))
    y = np.asarray(y, dtype=float)
    if np.any(y <= 0):
        raise KinematicError("kinematic model: heights must be above the "
                             "floor (y > 0); got min %g" % np.min(y))
    x = np.asarray(x, dtype=float)
    v = np.zeros(np.broadcast(x, y).shape)
    for xc in centres:
        v = v - Q / np.sqrt(4 * math.pi * B * y) * np.exp(
            -(x - xc) ** 2 / (4 * B * y))
    return v


def fit(x, y, v, centres, B0=1.0, Q0=None, fix_Q=None):
    """Least-squares B (and Q) of the kinematic model to samples v(x, y).

    Returns (B, Q, rms).  With fix_Q, Q is held at that value."""
    from scipy.optimize import least_squares
    x, y, v = (np.asarray(a, dtype=float) for a in (x, y, v))
    if Q0 is None:
        # the integral of v across the lowest line estimates sum Q
        Q0 = max(-np.trapz(v, x) / len(centres), 1e-12) if len(
            set(y)) == 1 else 1.0
    if fix_Q is None:
        res = least_squares(
            lambda p: velocity(x, y, math.exp(p[0]), p[1], centres) - v,
            [math.log(B0), Q0], xtol=1e-15, ftol=1e-15, gtol=1e-15)
        B, Q = math.exp(res.x[0]), res.x[1]
    else:
        res = least_squares(
            lambda p: velocity(x, y, math.exp(p[0]), fix_Q, centres) - v,
            [math.log(B0)], xtol=1e-15, ftol=1e-15, gtol=1e-15)
        B, Q = math.exp(res.x[0]), fix_Q
    rms = float(np.sqrt(np.mean(res.fun ** 2)))
    return B, Q, rms


SAMPLE_DICT = """FoamFile
{
    version 2.0; format ascii; class dictionary; object kinematicSample;
}
functions
{
    kinematicSample
    {
        type            sets;
        libs            ("libsampling.so");
        interpolationScheme cell;
        setFormat       raw;
        fields          (U alpha.grains);
        sets
        (
%s        );
    }
}
"""


def sample_case(case, heights, time=None):
    """Sample U and alpha.grains on horizontal lines of a case.

    Returns the geometry and {height: (x, v, alpha)}."""
    try:
        geo = read_silo_dict(case, check_size=False)
    except GeometryError as err:
        raise KinematicError(str(err)) from None
    for h in heights:
        if not 0 < h < geo.H:
            raise KinematicError(
                "height %g d is outside the silo: allowed (0, %g)"
                % (h, geo.H))
    lines = "".join(
        "            y%g { type uniform; axis x; start (%r %r 0.5); "
        "end (%r %r 0.5); nPoints %d; }\n"
        % (h, 0.5 * geo.dx, h, geo.W - 0.5 * geo.dx, h, geo.N)
        for h in heights)
    path = os.path.join(case, "system", "kinematicSample")
    with open(path, "w") as f:
        f.write(SAMPLE_DICT % lines)
    sel = ["-latestTime"] if time is None else ["-time", str(time)]
    out = subprocess.run(["postProcess", "-dict", "system/kinematicSample",
                          "-fields", "(U alpha.grains)"] + sel, cwd=case, stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True)
    if out.returncode:
        raise KinematicError("postProcess failed in %s:\n%s"
                             % (case, out.stdout[-2000:]))
    top = os.path.join(case, "postProcessing", "kinematicSample")
    tdirs = glob.glob(os.path.join(top, "*"))
    if not tdirs:
        raise KinematicError("postProcess wrote no samples in %s:\n%s"
                             % (case, out.stdout[-2000:]))
    tdir = max(tdirs, key=lambda p: float(os.path.basename(p)))
    data = {}
    for h in heights:
        fu = glob.glob(os.path.join(tdir, "y%g_*U*.xy" % h))
        fa = glob.glob(os.path.join(tdir, "y%g_*alpha*.xy" % h))
        if not fu:
            raise KinematicError("no sampled U for height %g in %s"
                                 % (h, tdir))
        u = np.loadtxt(fu[0])
        a = np.loadtxt(fa[0])[:, 1] if fa else np.ones(len(u))
        if u.shape[1] == 5 and fa and fu[0] == fa[0]:
            a = u[:, 1]
            u = u[:, [0, 2, 3, 4]]
        data[h] = (u[:, 0], u[:, 2], a)
    return geo, data, os.path.basename(tdir)


def centres_of(geo):
    return [0.5 * (a + b) for _, a, b in geo.openings]


def analyse(case, heights, fix_Q=None, time=None):
    geo, data, tname = sample_case(case, heights, time)
    centres = centres_of(geo)
    X, Y, V = [], [], []
    for h in heights:
        x, v, a = data[h]
        m = a >= 0.5
        X.append(x[m]), Y.append(np.full(m.sum(), h)), V.append(v[m])
    X, Y, V = (np.concatenate(z) for z in (X, Y, V))
    if len(V) < 3:
        raise KinematicError("%s: fewer than 3 grain samples on the lines"
                             % case)
    B, Q, rms = fit(X, Y, V, centres, B0=1.0, Q0=None if fix_Q is None
                    else fix_Q, fix_Q=fix_Q)
    per = []
    for h in heights:
        m = Y == h
        Bh, _, rh = fit(X[m], Y[m], V[m], centres, B0=B, fix_Q=Q)
        rg = float(np.sqrt(np.mean((velocity(X[m], Y[m], B, Q, centres)
                                    - V[m]) ** 2)))
        vmax = float(np.max(np.abs(V[m])))
        xs = np.linspace(X[m].min(), X[m].max(), 2001)
        vmod = float(np.max(np.abs(velocity(xs, h, B, Q, centres))))
        per.append({"height": h, "B_height": Bh, "rms_global_B": rg,
                    "rms_own_B": rh, "max_abs_v": vmax,
                    "peak_ratio": vmax / vmod})
    result = {"case": os.path.abspath(case), "time": tname,
              "n_orifices": geo.n, "centres": centres, "B": B, "Q": Q,
              "rms": rms, "fix_Q": fix_Q, "heights": per}
    if geo.n == 2:
        h0 = min(heights)
        m = Y == h0
        Bb, Qb, rb = fit(X[m], Y[m], V[m], centres, B0=B, Q0=Q)
        result["bottom_fit"] = {"height": h0, "B": Bb, "Q": Qb, "rms": rb}
    return result, (X, Y, V)


def plot(result, samples, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    X, Y, V = samples
    fig, ax = plt.subplots(figsize=(7, 4.5))
    xs = np.linspace(X.min(), X.max(), 400)
    for i, h in enumerate(sorted(set(Y))):
        c = "C%d" % i
        m = Y == h
        ax.plot(X[m], V[m], "o", ms=3, color=c, label="y = %g d" % h)
        ax.plot(xs, velocity(xs, h, result["B"], result["Q"],
                             result["centres"]), "-", color=c)
        if "bottom_fit" in result and h == result["bottom_fit"]["height"]:
            bf = result["bottom_fit"]
            ax.plot(xs, velocity(xs, h, bf["B"], bf["Q"], result["centres"]),
                    "k:", label="fitted at y = %g d only" % h)
    ax.set_xlabel("x/d")
    ax.set_ylabel(r"$v/\sqrt{gd}$")
    ax.set_title("kinematic model (lines, B = %.2f d) vs mu(I) (points)"
                 % result["B"])
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="silofoam.kinematic",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("cases", nargs="+")
    ap.add_argument("--heights", default="10,20,40,60,80",
                    help="comma-separated heights above the floor (d)")
    ap.add_argument("--fix-Q", type=float, default=None,
                    help="hold Q (per orifice, area flux) instead of "
                    "fitting it")
    ap.add_argument("--time", default=None, help="time (default latest)")
    a = ap.parse_args(argv)
    try:
        heights = [float(h) for h in a.heights.split(",")]
    except ValueError:
        print("kinematic: ERROR: --heights %r is not a list of numbers"
              % a.heights, file=sys.stderr)
        return 1
    if a.fix_Q is not None and not a.fix_Q > 0:
        print("kinematic: ERROR: --fix-Q %g; allowed: (0, inf)" % a.fix_Q,
              file=sys.stderr)
        return 1
    status = 0
    for case in a.cases:
        try:
            result, samples = analyse(case, heights, a.fix_Q, a.time)
        except KinematicError as err:
            print("kinematic: ERROR: %s" % err, file=sys.stderr)
            status = 1
            continue
        with open(os.path.join(case, "kinematic.json"), "w") as f:
            json.dump(result, f, indent=2)
        plot(result, samples, os.path.join(case, "kinematic.png"))
        print("%s (t = %s): B = %.3f d, Q = %.3f per orifice, RMS misfit "
              "%.4f" % (case, result["time"], result["B"], result["Q"],
                        result["rms"]))
        for r in result["heights"]:
            print("  y = %6g d: B(y) = %.3f d, RMS (global B) %.4f, "
                  "RMS (own B) %.4f, max|v| %.4f, peak sim/model %.2f"
                  % (r["height"], r["B_height"], r["rms_global_B"],
                     r["rms_own_B"], r["max_abs_v"], r["peak_ratio"]))
        if "bottom_fit" in result:
            bf = result["bottom_fit"]
            print("  fitted at y = %g d only: B = %.3f d, Q = %.3f, RMS "
                  "%.4f" % (bf["height"], bf["B"], bf["Q"], bf["rms"]))
        print("  wrote %s, %s" % (os.path.join(case, "kinematic.json"),
                                  os.path.join(case, "kinematic.png")))
    return status


if __name__ == "__main__":
    sys.exit(main())
