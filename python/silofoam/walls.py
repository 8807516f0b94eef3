# SPDX-License-Identifier: GPL-3.0-or-later
"""Wall loads of a silo run and their Janssen fit (siloWallLoads).

    siloWallLoads CASE [--skip T] [--end T]

The written times in the window [skip, end] are copied to CASE/wallLoads/
in ascii (casecopy.ascii_copy; the case is not touched).  On the vertical
side walls (the wall faces at the smallest and the largest x) at each
time:

* normal stress sigma_n = p on the wall face (the total pressure; the
  viscous normal stress 2 eta du_n/dn vanishes on a no-slip wall);
* shear stress tau = mu u_y,P/delta, with mu = alpha rho_g nu1 the grain
  viscosity of the wall cell, u_y,P its vertical velocity and delta its
  distance to the wall; tau > 0 when the grains drag the wall down;
* depth z = h - y below the grain surface h at that wall (where the wall
  cells' alpha crosses 0.5).

The profiles are averaged over the window on a common depth grid (the
surface falls during discharge), the two walls together, and fitted with
Janssen's law in its planar form for a slab of width D (two walls, wall
friction mu_w, stress ratio K = sigma_n/sigma_v):

    sigma_n(z) = (s/kappa) (1 - exp(-kappa z)),
    s = K rho_g g,  kappa = 2 K mu_w / D

(a column that carries no load on its walls is kappa -> 0, sigma_n = s z:
the form is written so that the fit stays well posed there).  Reported:
K mu_w = kappa D/2 and K, each with its standard error, mu_w = K mu_w/K,
the mobilised friction tau/sigma_n, and sigma_n against the lithostatic
rho_g g z.  Hele-Shaw front/back friction, where switched on, carries part
of the weight too; the fitted K mu_w then includes it.

Writes CASE/wallLoads.json and CASE/wallLoads.png.
"""

import argparse
import json
import os
import sys

import numpy as np

from .casecopy import (CaseCopyError, ascii_copy, wall_patches,
                       window_times)
from .flowrate import PAPER_TIME_UNIT, case_units
from .foamfield import (read_internal_scalar, read_internal_vector,
                        read_owner, read_patch_values, read_patches)
from .silodict import require_planar

__all__ = ["janssen", "fit_janssen", "side_wall_profiles", "main"]


class WallLoadsError(RuntimeError):
    pass


def janssen(z, s, kappa):
    """Planar Janssen sigma_n(z) = (s/kappa)(1 - exp(-kappa z)); s z at
    kappa = 0."""
    z = np.asarray(z, dtype=float)
    kz = kappa * z
    with np.errstate(divide="ignore", invalid="ignore"):
        f = np.where(np.abs(kz) > 1e-8, -np.expm1(-kz) / np.where(
            kappa == 0, 1, kappa), z * (1 - 0.5 * kz))
    return s * f


def fit_janssen(z, sigma, width, rho_g, g):
    """Least-squares Janssen fit of sigma_n(z): dict with s, kappa, K,
    K_mu_w, mu_w, their standard errors and the relative RMS residual."""
    from scipy.optimize import curve_fit
    z = np.asarray(z, float)
    sigma = np.asarray(sigma, float)
    if len(z) < 4:
        raise WallLoadsError("fewer than 4 points for the Janssen fit")
    s0 = max(np.polyfit(z, sigma, 1)[0], 1e-12)
    popt, pcov = curve_fit(janssen, z, sigma, p0=[s0, 0.0])
    s, kappa = (float(v) for v in popt)
    err = np.sqrt(np.maximum(np.diag(pcov), 0))
    resid = sigma - janssen(z, s, kappa)
    scale = rho_g * g
    K = s / scale
    k_mu = kappa * width / 2
    return {
        "s": s, "kappa": kappa,
        "K": K, "K_stderr": float(err[0]) / scale,
        "K_mu_w": k_mu, "K_mu_w_stderr": float(err[1]) * width / 2,
        "mu_w": k_mu / K if K else float("nan"),
        "rms_rel_residual": float(np.sqrt(np.mean(resid ** 2))
                                  / max(np.sqrt(np.mean(sigma ** 2)), 1e-300)),
    }


def _surface_height(y, alpha):
    """Height where alpha along a wall column crosses 0.5 (from above)."""
    order = np.argsort(y)
    y, a = y[order], alpha[order]
    full = np.nonzero(a >= 0.5)[0]
    if not len(full):
        return float("nan")
    i = full[-1]
    if i + 1 >= len(y):
        return float(y[i])
    # linear crossing between cell i (alpha >= 0.5) and i+1 (< 0.5)
    return float(y[i] + (a[i] - 0.5) / (a[i] - a[i + 1]) * (y[i + 1] - y[i]))


def side_wall_profiles(work, t, rho_g):
    """Per side wall at time t: dict side -> (z, sigma_n, tau), and the
    silo width (x extent of the wall faces)."""
    patches = read_patches(work)
    owner = read_owner(work)
    walls = wall_patches(work)
    if not walls:
        raise WallLoadsError("%s has no patch of type wall" % work)
    C = read_internal_vector(os.path.join(work, t, "C"))
    alpha = read_internal_scalar(os.path.join(work, t, "alpha.grains"))
    U = read_internal_vector(os.path.join(work, t, "U"))
    nu = read_internal_scalar(os.path.join(work, t, "nu1"))
    if len(nu) == 1:
        nu = np.full(len(C), nu[0])
    fc, cf, p = [], [], []
    for w in walls:
        start, n = patches[w]
        cells = owner[start:start + n]
        fc.append(cells)
        cf.append(read_patch_values(os.path.join(work, t, "C"), w, cells,
                                    vector=True))
        p.append(read_patch_values(os.path.join(work, t, "p"), w, cells))
    fc, cf, p = np.concatenate(fc), np.concatenate(cf), np.concatenate(p)
    xmin, xmax = cf[:, 0].min(), cf[:, 0].max()
    tol = 1e-6 * max(xmax - xmin, 1.0)
    out = {}
    for side, x0 in (("left", xmin), ("right", xmax)):
        on = np.abs(cf[:, 0] - x0) < tol
        if on.sum() < 4:
            raise WallLoadsError("the %s wall (x = %g) has %d faces: not a "
                                 "vertical side wall" % (side, x0, on.sum()))
        cells = fc[on]
        y = cf[on, 1]
        h = _surface_height(C[cells, 1], alpha[cells])
        delta = np.abs(C[cells, 0] - x0)
        mu = np.clip(alpha[cells], 0, 1) * rho_g * nu[cells]
        tau = -mu * U[cells, 1] / delta
        keep = y < h
        order = np.argsort(-y[keep])
        out[side] = (h - y[keep][order], p[on][keep][order],
                     tau[keep][order])
    return out, xmax - xmin


def average_profiles(profiles, dz):
    """Mean of (z, sigma, tau) profiles on the grid 0, dz, ... up to the
    shallowest profile's deepest point."""
    zmax = min(z.max() for z, _, _ in profiles)
    zmin = max(z.min() for z, _, _ in profiles)
    grid = np.arange(zmin, zmax + 1e-12, dz)
    if len(grid) < 4:
        raise WallLoadsError("the wall profiles overlap over fewer than 4 "
                             "points")
    sig = np.mean([np.interp(grid, z, s) for z, s, _ in profiles], axis=0)
    tau = np.mean([np.interp(grid, z, tt) for z, _, tt in profiles], axis=0)
    return grid, sig, tau


def analyse(case, skip=PAPER_TIME_UNIT, end=None):
    require_planar(case, "siloWallLoads (the planar Janssen fit)")
    d, g, rho_g = case_units(case)
    times = window_times(case, skip, end)
    work = ascii_copy(case, times, os.path.join(case, "wallLoads"))
    profiles, width = [], None
    for t in times:
        sides, width = side_wall_profiles(work, t, rho_g)
        profiles.extend(sides.values())
    dz = min(np.min(np.abs(np.diff(z))) for z, _, _ in profiles)
    z, sig, tau = average_profiles(profiles, max(dz, 1e-9))
    fit = fit_janssen(z, sig, width, rho_g, g)
    deep = z > 0.1 * z.max()
    litho = rho_g * g * z
    result = {
        "case": os.path.abspath(case),
        "times": [float(t) for t in times],
        "width": width,
        "units": {"d": d, "g": g, "rho_grain": rho_g},
        "janssen": fit,
        "mobilised_friction_median": float(np.median(tau[deep] / sig[deep])),
        "sigma_n_over_lithostatic_at_bottom": float(sig[-1] / litho[-1]),
        "profile": {"z": z.tolist(), "sigma_n": sig.tolist(),
                    "tau": tau.tolist()},
    }
    return result


def plot(result, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    pr = result["profile"]
    z, sig, tau = (np.array(pr[k]) for k in ("z", "sigma_n", "tau"))
    fit = result["janssen"]
    u = result["units"]
    scale = u["rho_grain"] * u["g"] * u["d"]
    fig, ax = plt.subplots(1, 2, figsize=(9, 4.5), sharey=True)
    ax[0].plot(sig / scale, z, "k.", ms=3, label="siloFoam, side walls")
    ax[0].plot(janssen(z, fit["s"], fit["kappa"]) / scale, z, "r-",
               label=r"Janssen: $K\mu_w$ = %.3g, K = %.3g"
               % (fit["K_mu_w"], fit["K"]))
    ax[0].plot(z / u["d"], z, "b--", lw=0.8, label=r"lithostatic $\rho g z$")
    ax[0].set_xlabel(r"$\sigma_n/(\rho_g g d)$")
    ax[0].set_ylabel("depth z/d")
    ax[0].invert_yaxis()
    ax[0].legend(fontsize=8)
    ax[1].plot(tau / scale, z, "k.", ms=3)
    ax[1].set_xlabel(r"$\tau/(\rho_g g d)$ (> 0: grains drag the wall down)")
    fig.suptitle("wall loads, t = %g ... %g" % (result["times"][0],
                                                result["times"][-1]),
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="siloWallLoads",
        description="Side-wall normal and shear stress of a silo run and "
        "their Janssen fit")
    ap.add_argument("case", nargs="?", default=".")
    ap.add_argument("--skip", type=float, default=PAPER_TIME_UNIT,
                    help="start of the averaging window (default sqrt(15), "
                    "as siloFlowRate)")
    ap.add_argument("--end", type=float, default=None)
    a = ap.parse_args(argv)
    try:
        res = analyse(a.case, a.skip, a.end)
    except (WallLoadsError, CaseCopyError, OSError, KeyError,
            ValueError) as err:
        print("siloWallLoads: ERROR: %s" % err, file=sys.stderr)
        return 1
    with open(os.path.join(a.case, "wallLoads.json"), "w") as f:
        json.dump(res, f, indent=1)
    plot(res, os.path.join(a.case, "wallLoads.png"))
    j = res["janssen"]
    print("Janssen (planar, side walls, %d times in %g ... %g): "
          "K mu_w = %.4g +- %.2g, K = %.4g +- %.2g, mu_w = %.3g "
          "(rms residual %.2g)"
          % (len(res["times"]), res["times"][0], res["times"][-1],
             j["K_mu_w"], j["K_mu_w_stderr"], j["K"], j["K_stderr"],
             j["mu_w"], j["rms_rel_residual"]))
    if j["K_mu_w"] < 0:
        print("note: K mu_w < 0: sigma_n(z) grows faster than linearly, "
              "which Janssen's law (constant K and mu_w) cannot describe; "
              "see the profile in wallLoads.png")
    print("mobilised wall friction tau/sigma_n (median) %.3g; sigma_n at "
          "the bottom / lithostatic %.3f"
          % (res["mobilised_friction_median"],
             res["sigma_n_over_lithostatic_at_bottom"]))
    print("wrote wallLoads.png, wallLoads.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
