# SPDX-License-Identifier: GPL-3.0-or-later
"""Map of the nonlocal influence g/g_loc over a silo (the paper's figure).

    python3 -m silofoam.fluiditymap CASE

CASE must use transportModel nonlocalFluidity.  Its latest time is copied
to CASE/fluidityMap/, where granularInterFoam advances one step with
writeFields on and ascii output (casecopy.one_step; the original case is
not touched), so that the model writes fluidityRatio.grains = g/g_loc.
The tool then plots log10(g/g_loc) over the grain cells (alpha >= 0.5) to
CASE/fluidityRatio.png and prints the median ratio in three zones: the
bulk (y > 40 d), near the orifices (within 2 W of an orifice centre, y <
W) and between the orifices (y < W, more than W/2 from both centres, for
two orifices).
"""

import glob
import os
import re
import sys

import numpy as np

from .casecopy import CaseCopyError, latest_time, one_step
from .foamfield import read_internal_scalar, read_internal_vector
from .silodict import read_silo_dict


def zones(case, C, ratio, alpha):
    geo = read_silo_dict(case, check_size=False)
    x, y = C[:, 0], C[:, 1]
    grain = alpha >= 0.5
    centres = [0.5 * (a + b) for _, a, b in geo.openings]
    near = np.zeros_like(grain)
    for xc in centres:
        near |= (np.abs(x - xc) < 2 * geo.w) & (y < geo.w)
    out = {"bulk (y > 40 d)": grain & (y > 40),
           "near the orifices": grain & near}
    if len(centres) == 2:
        between = (y < geo.w) & (x > centres[0] + geo.w / 2) & \
            (x < centres[1] - geo.w / 2)
        out["between the orifices"] = grain & between
    return {k: float(np.median(ratio[m])) if m.any() else float("nan")
            for k, m in out.items()}


def plot(C, ratio, alpha, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    xs, ys = np.unique(np.round(C[:, 0], 9)), np.unique(np.round(C[:, 1], 9))
    grid = np.full((len(ys), len(xs)), np.nan)
    ix = np.searchsorted(xs, np.round(C[:, 0], 9))
    iy = np.searchsorted(ys, np.round(C[:, 1], 9))
    val = np.where(alpha >= 0.5, np.log10(np.maximum(ratio, 1e-300)), np.nan)
    grid[iy, ix] = val
    fig, ax = plt.subplots(figsize=(6, 5.2))
    im = ax.pcolormesh(xs, ys, grid, shading="nearest", cmap="viridis")
    fig.colorbar(im, ax=ax, label=r"$\log_{10}(g/g_{loc})$")
    ax.set_aspect("equal")
    ax.set_xlabel("x/d")
    ax.set_ylabel("y/d")
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    case = argv[0]
    tp = os.path.join(case, "constant", "transportProperties")
    if not os.path.isfile(tp) or not re.search(
            r"transportModel\s+nonlocalFluidity;", open(tp).read()):
        raise SystemExit("fluiditymap: %s does not use nonlocalFluidity"
                         % case)
    work = os.path.join(case, "fluidityMap")
    try:
        t = one_step(case, latest_time(case), work)
    except CaseCopyError as err:
        raise SystemExit("fluiditymap: %s" % err)
    C = read_internal_vector(os.path.join(work, t, "C"))
    alpha = read_internal_scalar(os.path.join(work, t, "alpha.grains"))
    files = glob.glob(os.path.join(work, t, "fluidityRatio.*"))
    if not files:
        raise SystemExit("fluiditymap: no fluidityRatio written in %s"
                         % os.path.join(work, t))
    ratio = read_internal_scalar(files[0])
    if ratio.size == 1:
        ratio = np.full(len(alpha), ratio[0])
    png = os.path.join(case, "fluidityRatio.png")
    plot(C, ratio, alpha, png, "%s, t = %s" % (os.path.basename(
        os.path.abspath(case)), t))
    for k, v in zones(case, C, ratio, alpha).items():
        print("median g/g_loc %-22s %.3g" % (k, v))
    print("wrote %s" % png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
