# SPDX-License-Identifier: GPL-3.0-or-later
"""Pictures of a silo run without ParaView (siloSnapshot).

    siloSnapshot CASE [TIME] [--threshold U_STAG] [--wall-depth DEPTH]

TIME (default: the latest) is copied to CASE/snapshot/ and advanced by one
step there with the grain model's writeFields on (casecopy.one_step; the
case's own results are not touched), so the pictures show the fields the
solver computes.  PNGs written into CASE:

* ``snapshot_speed.png``: |U|/sqrt(g d) in the grains, with the free
  surface (the alpha = 0.5 contour);
* ``snapshot_inertialNumber.png``: log10 I in the grains;
* ``snapshot_stagnant.png``: the stagnant zones, |U| < U_STAG sqrt(g d)
  (default 0.01), and the moving cells whose viscosity sits at etaMax
  (the creeping plug of the capped bulk);
* ``snapshot_fluidity.png``: log10(g/g_loc), nonlocalFluidity only.

On a conical hopper (siloDict hopperHalfAngle) it also classifies the
flow from the speed near the cone wall (cone_wall_flow): **mass flow**
when, on at least MASS_FLOW_FRACTION of the cone wall, the grains
WALL_DEPTH inside the wall (along its normal) move at no less than
WALL_RATIO times the centreline speed at that height, **funnel flow**
otherwise.  The speed is interpolated there between the cell centres and
the wall, so the criterion does not move with the mesh (the wall cells'
own speed goes to zero with the cell size on a noSlip wall).

Grain cells are those with alpha >= 0.5.  A structured mesh (uniform or
graded blockMesh silo) is drawn cell by cell; any other mesh (the gmsh
hopper) is drawn on a triangulation of its cell centres.  The tool also
writes CASE/CASE.foam, so ``paraview CASE/CASE.foam`` opens the case at
once, and prints the stagnant fraction of the grain area, the largest
speed and the median I.
"""

import argparse
import os
import sys

import numpy as np

from .casecopy import CaseCopyError, latest_time, one_step, time_dirs
from .flowrate import case_units
from .foamfield import read_internal_scalar, read_internal_vector

__all__ = ["main", "stagnant_fraction", "write_foam_file", "cone_wall_flow"]

#: default threshold of the stagnant zones, in sqrt(g d)
STAGNANT_SPEED = 0.01
#: the mass-flow criterion of cone_wall_flow: the depth inside the cone
#: wall (d, along its normal) where the speed is taken, its ratio to the
#: centreline speed at that height, and the share of the cone wall that
#: must reach the ratio
WALL_DEPTH = 2.0
WALL_RATIO = 0.1
MASS_FLOW_FRACTION = 0.9


def cone_wall_flow(C, speed, alpha, wall_faces, wall_speed, angle,
                   cone_height, depth=WALL_DEPTH):
    """Mass or funnel flow of a conical hopper of half-angle ``angle``
    (degrees): for each face of the wall below the top of the cone
    (centres ``wall_faces``, speeds ``wall_speed``: zero on a noSlip
    wall), the speed at ``depth`` inside the wall along its normal over
    the speed on the axis at that height.  Both are interpolated
    linearly in (r, y) between the cell centres and the wall faces; a
    point in the air (alpha < 0.5 in its nearest cell) is not counted.
    Returns dict(ratio_median, ratio_min, y_min (where the ratio is least),
    fraction (of the counted faces at >= WALL_RATIO), kind)."""
    from scipy.interpolate import LinearNDInterpolator, NearestNDInterpolator
    r = np.hypot(C[:, 0], C[:, 2])
    rf = np.hypot(wall_faces[:, 0], wall_faces[:, 2])
    yf = wall_faces[:, 1]
    on_cone = yf <= cone_height
    theta = np.radians(angle)
    rt = rf[on_cone] - depth * np.cos(theta)
    yt = yf[on_cone] + depth * np.sin(theta)
    # the cells mirrored through the axis (the speed is even in r), so
    # that r = 0 lies inside the interpolation's hull at every height
    points = np.vstack([np.column_stack([r, C[:, 1]]),
                        np.column_stack([-r, C[:, 1]]),
                        np.column_stack([rf, yf])])
    interp = LinearNDInterpolator(
        points, np.concatenate([speed, speed, wall_speed]))
    grain = NearestNDInterpolator(np.column_stack([r, C[:, 1]]),
                                  alpha)(rt, yt) >= 0.5
    at_depth = interp(rt, yt)
    at_axis = interp(np.zeros(len(yt)), yt)
    keep = grain & np.isfinite(at_depth) & (at_axis > 0)
    if not keep.any():
        raise ValueError("no grains %g d inside the cone wall" % depth)
    ratio = at_depth[keep] / at_axis[keep]
    fraction = float(np.mean(ratio >= WALL_RATIO))
    return dict(ratio_median=float(np.median(ratio)),
                ratio_min=float(ratio.min()),
                y_min=float(yt[keep][ratio.argmin()]), fraction=fraction,
                kind="mass flow" if fraction >= MASS_FLOW_FRACTION
                else "funnel flow")


def write_foam_file(case):
    """An empty CASE/CASE.foam, which ParaView's reader opens."""
    name = os.path.basename(os.path.abspath(case))
    path = os.path.join(case, name + ".foam")
    open(path, "a").close()
    return path


def stagnant_fraction(speed, alpha, volume, threshold):
    """Fraction of the grain volume (alpha >= 0.5) moving slower than
    threshold."""
    grain = alpha >= 0.5
    if not grain.any():
        return float("nan")
    slow = grain & (speed < threshold)
    return float(volume[slow].sum() / volume[grain].sum())


def _levels(v, tol):
    """Distinct values of v, merging those closer than tol; and the level
    index of each entry."""
    order = np.argsort(v)
    sv = v[order]
    new = np.concatenate([[True], np.diff(sv) > tol])
    idx = np.empty(len(v), dtype=int)
    idx[order] = np.cumsum(new) - 1
    return sv[new], idx


def _structured(C):
    """(xs, ys, ix, iy) if the cell centres form a tensor-product grid (the
    blockMesh silos), else None."""
    tol = 1e-6 * max(np.ptp(C[:, 0]), np.ptp(C[:, 1]), 1.0)
    xs, ix = _levels(C[:, 0], tol)
    ys, iy = _levels(C[:, 1], tol)
    if len(xs) * len(ys) != len(C):
        return None
    return xs, ys, ix, iy


class _Canvas:
    """Draws cell values of a 2-D case (x, y), masked outside the grains."""

    def __init__(self, C, alpha):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import matplotlib.tri as mtri
        self.plt = plt
        self.mtri = mtri
        self.C = C
        self.alpha = alpha
        grid = _structured(C)
        self.grid = None if grid is None else grid[:2]
        if grid is None:
            self.tri = mtri.Triangulation(C[:, 0], C[:, 1])
            # drop the triangles that bridge a concave boundary
            p = C[self.tri.triangles, :2]
            edge = np.max([np.hypot(*(p[:, i] - p[:, (i + 1) % 3]).T)
                           for i in range(3)], axis=0)
            self.tri.set_mask(edge > 4 * np.median(edge))
        else:
            self.ix, self.iy = grid[2], grid[3]

    def _gridded(self, v):
        xs, ys = self.grid
        g = np.full((len(ys), len(xs)), np.nan)
        g[self.iy, self.ix] = v
        return g

    def draw(self, values, path, title, label, cmap="viridis", vmin=None,
             vmax=None, surface="k", ticks=None):
        fig, ax = self.plt.subplots(figsize=(6, 5.2))
        v = np.where(self.alpha >= 0.5, values, np.nan)
        if self.grid is not None:
            xs, ys = self.grid
            im = ax.pcolormesh(xs, ys, np.ma.masked_invalid(self._gridded(v)),
                               shading="nearest",
                               cmap=cmap, vmin=vmin, vmax=vmax)
            if surface:
                ax.contour(xs, ys, self._gridded(self.alpha), levels=[0.5],
                           colors=surface, linewidths=0.8)
        else:
            # triangles with a corner outside the grains are not drawn
            outside = ~(self.alpha >= 0.5)[self.tri.triangles].all(axis=1)
            mask = outside if self.tri.mask is None else \
                (outside | self.tri.mask)
            tri = self.mtri.Triangulation(self.tri.x, self.tri.y,
                                          self.tri.triangles, mask=mask)
            im = ax.tripcolor(tri, np.nan_to_num(v), cmap=cmap, vmin=vmin,
                              vmax=vmax, shading="gouraud")
            if surface:
                # the air is left blank here: a dark line on white
                ax.tricontour(self.tri, self.alpha, levels=[0.5],
                              colors="k", linewidths=0.8)
        bar = fig.colorbar(im, ax=ax, label=label)
        if ticks:
            bar.set_ticks(list(ticks))
            bar.set_ticklabels(list(ticks.values()))
        ax.set_aspect("equal")
        ax.set_xlabel("x/d")
        ax.set_ylabel("y/d")
        ax.set_title(title, fontsize=10)
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        self.plt.close(fig)


def _field(work, t, name, required=True):
    path = os.path.join(work, t, name)
    if not os.path.isfile(path):
        if required:
            raise SystemExit("siloSnapshot: %s was not written" % path)
        return None
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="siloSnapshot", description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("time", nargs="?", help="time directory (default: latest)")
    ap.add_argument("--threshold", type=float, default=STAGNANT_SPEED,
                    help="stagnant below this |U|/sqrt(g d) (default %g)"
                    % STAGNANT_SPEED)
    ap.add_argument("--wall-depth", type=float, default=WALL_DEPTH,
                    help="conical hopper: classify the flow from the speed "
                    "this far inside the cone wall, in d (default %g)"
                    % WALL_DEPTH)
    args = ap.parse_args(argv)
    case = args.case
    if not args.threshold > 0:
        raise SystemExit("siloSnapshot: --threshold %g: must be > 0"
                         % args.threshold)
    if not args.wall_depth > 0:
        raise SystemExit("siloSnapshot: --wall-depth %g: must be > 0"
                         % args.wall_depth)
    try:
        times = time_dirs(case)
        t0 = args.time if args.time is not None else latest_time(case)
        if t0 not in times:
            raise SystemExit("siloSnapshot: %s has no time %s; it has: %s"
                             % (case, t0, " ".join(times) or "none after 0"))
        work = os.path.join(case, "snapshot")
        t = one_step(case, t0, work)
    except CaseCopyError as err:
        raise SystemExit("siloSnapshot: %s" % err)

    d, g, _ = case_units(case)
    C = read_internal_vector(_field(work, t, "C"))
    V = read_internal_scalar(_field(work, t, "V"))
    if len(V) == 1:
        V = np.full(len(C), V[0])
    alpha = read_internal_scalar(_field(work, t, "alpha.grains"))
    U = read_internal_vector(_field(work, t, "U"))
    speed = np.linalg.norm(U, axis=1) / np.sqrt(g * d)
    I = read_internal_scalar(_field(work, t, "I"))
    capped_path = _field(work, t, "etaCapped", False)
    name = os.path.basename(os.path.abspath(case))
    title = "%s, t = %s" % (name, t0)
    canvas = _Canvas(C, alpha)
    written = []

    p = os.path.join(case, "snapshot_speed.png")
    canvas.draw(np.log10(np.maximum(speed, 1e-12)), p,
                title + ": speed and free surface",
                r"$\log_{10}(|U|/\sqrt{g d})$", cmap="magma", vmin=-4,
                vmax=max(0.5, float(np.log10(max(speed.max(), 1e-12)))),
                surface="w")
    written.append(p)

    p = os.path.join(case, "snapshot_inertialNumber.png")
    canvas.draw(np.log10(np.maximum(I, 1e-12)), p, title + ": inertial number",
                r"$\log_{10} I$", vmin=-6, vmax=0)
    written.append(p)

    # 0 flowing, 1 viscosity at etaMax but moving (a creeping plug),
    # 2 stagnant: slower than the threshold
    slow = speed < args.threshold
    zones = np.zeros(len(speed))
    ticks = {0: "flowing"}
    if capped_path:
        zones[read_internal_scalar(capped_path) > 0.5] = 1
        ticks[1] = "eta = etaMax, moving"
    zones[slow] = 2
    ticks[2] = "|U| < %g (stagnant)" % args.threshold
    from matplotlib.colors import ListedColormap
    p = os.path.join(case, "snapshot_stagnant.png")
    canvas.draw(zones, p, title + ": stagnant zones", "",
                cmap=ListedColormap(["#f4e9c8", "#6b9ac4", "#1b2a49"]),
                vmin=-0.5, vmax=2.5, ticks=ticks)
    written.append(p)

    ratio = _field(work, t, "fluidityRatio.grains", False)
    if ratio:
        r = read_internal_scalar(ratio)
        if len(r) == 1:
            r = np.full(len(alpha), r[0])
        p = os.path.join(case, "snapshot_fluidity.png")
        canvas.draw(np.log10(np.maximum(r, 1e-300)), p,
                    title + ": nonlocal fluidity", r"$\log_{10}(g/g_{loc})$",
                    cmap="coolwarm")
        written.append(p)

    foam = write_foam_file(case)
    grain = alpha >= 0.5
    print("stagnant (|U| < %g sqrt(g d)): %.1f %% of the grain area"
          % (args.threshold, 100 * stagnant_fraction(speed, alpha, V,
                                                       args.threshold)))
    print("largest |U|/sqrt(g d) %.3g, median I in the grains %.3g"
          % (speed[grain].max() if grain.any() else float("nan"),
             float(np.median(I[grain])) if grain.any() else float("nan")))
    _print_cone_wall_flow(case, work, t, C, speed, alpha, (d, g),
                          args.wall_depth)
    for p in written + [foam]:
        print("wrote %s" % p)
    return 0


def _print_cone_wall_flow(case, work, t, C, speed, alpha, units, depth):
    """The mass/funnel-flow line of a conical hopper (nothing otherwise);
    units: (d, g) of the case, speed already over sqrt(g d)."""
    from .foamfield import read_owner, read_patch_values, read_patches
    from .silodict import GeometryError, read_silo_dict
    try:
        geo = read_silo_dict(case, check_size=False)
    except GeometryError:
        return
    if geo.hopper is None:
        return
    start, n = read_patches(work)["walls"]
    cells = read_owner(work)[start:start + n]
    d, g = units
    faces = read_patch_values(_field(work, t, "C"), "walls", cells,
                              vector=True)
    wall_speed = np.linalg.norm(read_patch_values(
        _field(work, t, "U"), "walls", cells, vector=True),
        axis=1) / np.sqrt(g * d)
    res = cone_wall_flow(C / d, speed, alpha, faces / d, wall_speed,
                         geo.hopper["angle"], geo.hopper["coneHeight"] / d,
                         depth)
    print("cone wall (half-angle %g): on %.0f %% of it the grains %g d "
          "inside move at >= %g of the centreline speed (median ratio "
          "%.3g, least %.3g at y = %.1f d): %s (criterion: >= %.0f %%)"
          % (geo.hopper["angle"], 100 * res["fraction"], depth, WALL_RATIO,
             res["ratio_median"], res["ratio_min"], res["y_min"],
             res["kind"], 100 * MASS_FLOW_FRACTION))


if __name__ == "__main__":
    sys.exit(main())
