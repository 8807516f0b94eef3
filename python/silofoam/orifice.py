# SPDX-License-Identifier: GPL-3.0-or-later
"""Velocity and grain fraction across each orifice, and the Janda fit
(siloOrificeProfile).

    siloOrificeProfile CASE [--skip T] [--end T] [--outlets a,b]

The written times in the window [skip, end] are copied to
CASE/orificeProfile/ in ascii (casecopy.ascii_copy; the case is not
touched).  On each outlet patch (default: every patch whose name starts
with "outlet") the outflow velocity v = -U.e_y and alpha on the faces are
averaged over the window, and v is fitted with the self-similar profile of
Janda, Zuriguel and Maza (PRL 108, 248001, 2012):

    v(x) = v0 (1 - (2 (x - xc)/W)^2)^nu

with xc the centre and W the width of the opening (from its faces).
Reported per orifice: v0/sqrt(g d), v0/sqrt(g W), nu, each with its
standard error, and the RMS residual relative to v0.  (Janda et al. find
nu close to 1/2 and v0 = sqrt(gamma g W) in their 2-D silo.)

Writes CASE/orificeProfile.json and CASE/orificeProfile.png.
"""

import argparse
import json
import math
import os
import sys

import numpy as np

from .casecopy import CaseCopyError, ascii_copy, window_times
from .flowrate import PAPER_TIME_UNIT, case_units
from .foamfield import read_owner, read_patch_values, read_patches
from .silodict import require_planar

__all__ = ["janda", "fit_janda", "main"]


class OrificeProfileError(RuntimeError):
    pass


def janda(x, v0, nu, xc, width):
    """v0 (1 - (2(x - xc)/W)^2)^nu, 0 outside the opening."""
    s = 1 - (2 * (np.asarray(x, float) - xc) / width) ** 2
    return v0 * np.power(np.maximum(s, 0), nu)


def fit_janda(x, v, xc, width):
    """Fit v0 and nu at fixed centre and width: dict of v0, nu, their
    standard errors and the RMS residual over v0."""
    from scipy.optimize import curve_fit
    x, v = np.asarray(x, float), np.asarray(v, float)
    if len(x) < 3:
        raise OrificeProfileError("an orifice with %d faces: the fit needs "
                                  "at least 3" % len(x))
    popt, pcov = curve_fit(lambda xx, v0, nu: janda(xx, v0, nu, xc, width),
                           x, v, p0=[max(v.max(), 1e-12), 0.5],
                           bounds=([0, 0], [np.inf, 10]))
    err = np.sqrt(np.maximum(np.diag(pcov), 0))
    resid = v - janda(x, popt[0], popt[1], xc, width)
    return {"v0": float(popt[0]), "v0_stderr": float(err[0]),
            "nu": float(popt[1]), "nu_stderr": float(err[1]),
            "rms_residual_over_v0":
                float(np.sqrt(np.mean(resid ** 2)) / max(popt[0], 1e-300))}


def _opening(xf):
    """Centre and width of an opening from its face centres (uniform faces
    over the opening, as the silo meshes have)."""
    xs = np.sort(xf)
    if len(xs) < 2:
        raise OrificeProfileError("an orifice with fewer than 2 faces")
    pitch = (xs[-1] - xs[0]) / (len(xs) - 1)
    return 0.5 * (xs[0] + xs[-1]), xs[-1] - xs[0] + pitch


def analyse(case, skip=PAPER_TIME_UNIT, end=None, outlets=None):
    require_planar(case, "siloOrificeProfile (the planar Janda fit)")
    d, g, _ = case_units(case)
    times = window_times(case, skip, end)
    work = ascii_copy(case, times, os.path.join(case, "orificeProfile"))
    patches = read_patches(work)
    names = outlets or sorted(p for p in patches if p.startswith("outlet"))
    if not names:
        raise OrificeProfileError("no patch named outlet* in %s; give "
                                  "--outlets" % case)
    owner = read_owner(work)
    out = {"case": os.path.abspath(case), "times": [float(t) for t in times],
           "units": {"d": d, "g": g}, "orifices": {}}
    for name in names:
        if name not in patches:
            raise OrificeProfileError("no patch %s in %s (patches: %s)"
                                      % (name, case, ", ".join(patches)))
        start, n = patches[name]
        cells = owner[start:start + n]
        x = None
        v, a = [], []
        for t in times:
            cf = read_patch_values(os.path.join(work, t, "C"), name, cells,
                                   vector=True)
            x = cf[:, 0]
            v.append(-read_patch_values(os.path.join(work, t, "U"), name,
                                        cells, vector=True)[:, 1])
            a.append(read_patch_values(os.path.join(work, t, "alpha.grains"),
                                       name, cells))
        v, a = np.mean(v, axis=0), np.mean(a, axis=0)
        order = np.argsort(x)
        x, v, a = x[order], v[order], a[order]
        xc, width = _opening(x)
        fit = fit_janda(x, v, xc, width)
        fit["v0_over_sqrt_gd"] = fit["v0"] / math.sqrt(g * d)
        fit["v0_over_sqrt_gW"] = fit["v0"] / math.sqrt(g * width)
        out["orifices"][name] = {"centre": xc, "width": width,
                                 "x": x.tolist(), "v": v.tolist(),
                                 "alpha": a.tolist(), "janda": fit}
    return out


def plot(result, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    u = result["units"]
    fig, ax = plt.subplots(1, 2, figsize=(9, 4))
    for name, o in result["orifices"].items():
        x = np.array(o["x"])
        s = 2 * (x - o["centre"]) / o["width"]
        f = o["janda"]
        v = np.array(o["v"]) / math.sqrt(u["g"] * u["d"])
        line, = ax[0].plot(s, v, "o", ms=4, label=name)
        xx = np.linspace(-1, 1, 201)
        ax[0].plot(xx, janda(xx, f["v0_over_sqrt_gd"], f["nu"], 0, 2), "-",
                   color=line.get_color(),
                   label=r"Janda: $v_0$ = %.3g, $\nu$ = %.3g"
                   % (f["v0_over_sqrt_gd"], f["nu"]))
        ax[1].plot(s, o["alpha"], "o-", ms=4, color=line.get_color(),
                   label=name)
    ax[0].set_xlabel(r"$2(x - x_c)/W$")
    ax[0].set_ylabel(r"$v/\sqrt{g d}$")
    ax[0].legend(fontsize=8)
    ax[1].set_xlabel(r"$2(x - x_c)/W$")
    ax[1].set_ylabel(r"$\alpha$ (grain fraction)")
    ax[1].set_ylim(0, 1.05)
    fig.suptitle("orifice profiles, t = %g ... %g"
                 % (result["times"][0], result["times"][-1]), fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="siloOrificeProfile",
        description="Velocity and grain fraction across the orifices, and "
        "the Janda self-similar fit")
    ap.add_argument("case", nargs="?", default=".")
    ap.add_argument("--skip", type=float, default=PAPER_TIME_UNIT,
                    help="start of the averaging window (default sqrt(15), "
                    "as siloFlowRate)")
    ap.add_argument("--end", type=float, default=None)
    ap.add_argument("--outlets", default=None,
                    help="comma-separated outlet patches (default outlet*)")
    a = ap.parse_args(argv)
    try:
        res = analyse(a.case, a.skip, a.end,
                      a.outlets.split(",") if a.outlets else None)
    except (OrificeProfileError, CaseCopyError, OSError, KeyError,
            ValueError, RuntimeError) as err:
        print("siloOrificeProfile: ERROR: %s" % err, file=sys.stderr)
        return 1
    with open(os.path.join(a.case, "orificeProfile.json"), "w") as f:
        json.dump(res, f, indent=1)
    plot(res, os.path.join(a.case, "orificeProfile.png"))
    for name, o in res["orifices"].items():
        f = o["janda"]
        print("%s (W = %.4g, %d faces): v0 = %.4g +- %.2g sqrt(g d) "
              "= %.3g sqrt(g W), nu = %.3f +- %.3f, rms residual %.3f v0"
              % (name, o["width"], len(o["x"]), f["v0_over_sqrt_gd"],
                 f["v0_stderr"] / math.sqrt(res["units"]["g"]
                                            * res["units"]["d"]),
                 f["v0_over_sqrt_gW"], f["nu"], f["nu_stderr"],
                 f["rms_residual_over_v0"]))
    print("wrote orificeProfile.png, orificeProfile.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
