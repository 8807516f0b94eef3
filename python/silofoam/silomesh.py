"""Silo geometry from ``system/siloDict``: writes blockMeshDict and setFieldsDict.

Conventions (docs/units.md):

* lengths are in grain diameters d; the silo is one cell column of
  thickness d in z, so OpenFOAM's volume flux is Q for a slab of thickness d
* x runs from 0 to siloWidth, y from 0 (the floor) to siloHeight
* one orifice: centred, width W, patch ``outlet``
* two orifices: L is the **edge-to-edge gap** between them, centred on the
  silo axis; patches ``outletLeft`` and ``outletRight``.  L = 0 is a single
  opening of width 2W, still split into the two patches at the axis
* every orifice edge must fall on a cell face: W/dx and L/(2 dx) must be
  whole numbers, dx = siloWidth/cellsAcross.  The fill height is rounded to
  the nearest cell face and the value used is printed.

Resolution: either ``preset coarse|standard|fine`` or an explicit
``cellsAcross N`` (exactly one of the two).  A preset fixes N and the
time-step controls; silomesh writes them to ``system/presetControls``,
which the tutorials' controlDict includes.  With ``cellsAcross`` the
standard controls are written.  Measured Q-hat and wall time of each
preset: tutorials/silo/README.md.

Run as ``python3 -m silofoam.silomesh CASE`` (the tutorials' Allrun does).
"""

import math
import os
import sys

from .foamdict import FoamDictError, read

__all__ = ["SiloGeometry", "GeometryError", "read_silo_dict", "write_case_dicts"]

KEYS = {
    "siloWidth": "silo width (d)",
    "siloHeight": "silo height (d)",
    "fillHeight": "initial fill height of grains (d)",
    "nOrifices": "1 or 2",
    "orificeWidth": "W, width of each orifice (d)",
    "separation": "L, edge-to-edge gap of the two orifices (d)",
    "cellsAcross": "N, cells across the silo width",
    "preset": "coarse, standard or fine (sets N and the time-step controls)",
}

#: Resolution presets: cells across the silo and the time-step controls
#: (docs/numerics.md).  With the paper's W = 9.375 d the orifice is 6, 8
#: and 12 cells wide; below about 6 cells it stays on the creeping branch.
PRESETS = {
    "coarse": dict(cellsAcross=96, maxCo=0.5, maxViscousNo=10),
    "standard": dict(cellsAcross=128, maxCo=0.5, maxViscousNo=5),
    "fine": dict(cellsAcross=192, maxCo=0.5, maxViscousNo=5),
}
CONTROLS = ("maxCo", "maxViscousNo")

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  siloFoam: written by silofoam.silomesh from system/siloDict; do not edit
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""


class GeometryError(ValueError):
    """A silo that cannot be built; the message names the entry."""


def _whole(value, what):
    n = round(value)
    if abs(value - n) > 1e-9 * max(1.0, abs(value)):
        raise GeometryError(what % value)
    return int(n)


class SiloGeometry:
    """A checked flat-bottomed silo with one or two orifices."""

    def __init__(self, siloWidth, siloHeight, fillHeight, nOrifices,
                 orificeWidth, cellsAcross, separation=None,
                 source="siloDict"):
        self.source = source
        num = {"siloWidth": siloWidth, "siloHeight": siloHeight,
               "fillHeight": fillHeight, "orificeWidth": orificeWidth,
               "cellsAcross": cellsAcross, "nOrifices": nOrifices}
        if separation is not None:
            num["separation"] = separation
        for k, v in num.items():
            if isinstance(v, bool) or not isinstance(v, (int, float)) \
                    or not math.isfinite(v):
                raise GeometryError("%s: entry '%s' = %r is not a number"
                                    % (source, k, v))
        self._positive("siloWidth", siloWidth)
        self._positive("siloHeight", siloHeight)
        self._positive("fillHeight", fillHeight)
        self._positive("orificeWidth", orificeWidth)
        if not isinstance(cellsAcross, int) or cellsAcross < 4:
            raise GeometryError(
                "%s: entry 'cellsAcross' = %r must be an integer >= 4"
                % (source, cellsAcross))
        if nOrifices not in (1, 2):
            raise GeometryError("%s: entry 'nOrifices' = %r; allowed: 1 or 2"
                                % (source, nOrifices))
        if fillHeight > siloHeight:
            raise GeometryError(
                "%s: entry 'fillHeight' = %g exceeds siloHeight = %g"
                % (source, fillHeight, siloHeight))

        self.W, self.H = float(siloWidth), float(siloHeight)
        self.w, self.n = float(orificeWidth), nOrifices
        self.N = cellsAcross
        self.dx = self.W / self.N
        self.L = None

        if nOrifices == 2:
            if separation is None:
                raise GeometryError("%s: entry 'separation' is required for "
                                    "nOrifices 2" % source)
            if separation < 0:
                raise GeometryError(
                    "%s: entry 'separation' = %g < 0; allowed: [0, %g]"
                    % (source, separation, self.W - 2 * self.w))
            self.L = float(separation)
            span = 2 * self.w + self.L
        else:
            if separation is not None:
                raise GeometryError("%s: entry 'separation' is only for "
                                    "nOrifices 2" % source)
            span = self.w
        if span >= self.W:
            raise GeometryError(
                "%s: the orifices (total span %g d) do not fit in the silo "
                "width %g d" % (source, span, self.W))

        self.ny = _whole(self.H / self.dx,
                         source + ": siloHeight/dx = %g is not a whole number "
                         "of cells (dx = siloWidth/cellsAcross)")
        self.nW = _whole(self.w / self.dx,
                         source + ": orificeWidth/dx = %g: the orifice edges "
                         "do not fall on cell faces; choose cellsAcross so "
                         "that orificeWidth is a whole number of cells")
        if self.nW < 1:
            raise GeometryError("%s: orificeWidth is less than one cell"
                                % source)
        c = self.W / 2
        if nOrifices == 1:
            _whole((c - self.w / 2) / self.dx,
                   source + ": orifice edge at %g cells is not on a cell "
                   "face; use an even number of cells across the orifice "
                   "or change cellsAcross")
            self.openings = [("outlet", c - self.w / 2, c + self.w / 2)]
        else:
            _whole(self.L / (2 * self.dx),
                   source + ": separation/(2 dx) = %g: the orifice edges do "
                   "not fall on cell faces; choose L as an even number of "
                   "cells")
            _whole(c / self.dx, source + ": silo axis at %g cells is not a "
                   "cell face; use an even cellsAcross")
            self.openings = [("outletLeft", c - self.L / 2 - self.w,
                              c - self.L / 2),
                             ("outletRight", c + self.L / 2,
                              c + self.L / 2 + self.w)]
        nFill = max(1, round(fillHeight / self.dx))
        self.fill = nFill * self.dx

    def _positive(self, key, value):
        if not value > 0:
            raise GeometryError("%s: entry '%s' = %g; allowed: (0, inf)"
                                % (self.source, key, value))

    # ------------------------------------------------------------------
    def breakpoints(self):
        xs = {0.0, self.W}
        for _, a, b in self.openings:
            xs.update((a, b))
        return sorted(xs)

    def patch_of_column(self, a, b):
        for name, lo, hi in self.openings:
            if lo - 1e-9 <= a and b <= hi + 1e-9:
                return name
        return "walls"

    def block_mesh_dict(self):
        xs = self.breakpoints()
        dz = 1.0    # one grain diameter thick: flux = Q of a slab of width d

        def v(i, j, k):
            return (2 * i + j) * 2 + k

        verts = []
        for x in xs:
            for y in (0.0, self.H):
                for z in (0.0, dz):
                    verts.append("    (%.12g %.12g %.12g)" % (x, y, z))
        blocks, patches = [], {}
        for i in range(len(xs) - 1):
            nx = _whole((xs[i + 1] - xs[i]) / self.dx,
                        "internal error: column of %g cells")
            blocks.append(
                "    hex (%d %d %d %d %d %d %d %d) (%d %d 1) simpleGrading "
                "(1 1 1)" % (v(i, 0, 0), v(i + 1, 0, 0), v(i + 1, 1, 0),
                             v(i, 1, 0), v(i, 0, 1), v(i + 1, 0, 1),
                             v(i + 1, 1, 1), v(i, 1, 1), nx, self.ny))
            bottom = "(%d %d %d %d)" % (v(i, 0, 0), v(i + 1, 0, 0),
                                        v(i + 1, 0, 1), v(i, 0, 1))
            patches.setdefault(self.patch_of_column(xs[i], xs[i + 1]),
                               []).append(bottom)
            patches.setdefault("atmosphere", []).append(
                "(%d %d %d %d)" % (v(i, 1, 0), v(i, 1, 1), v(i + 1, 1, 1),
                                   v(i + 1, 1, 0)))
            patches.setdefault("frontAndBack", []).extend([
                "(%d %d %d %d)" % (v(i, 0, 0), v(i, 1, 0), v(i + 1, 1, 0),
                                   v(i + 1, 0, 0)),
                "(%d %d %d %d)" % (v(i, 0, 1), v(i + 1, 0, 1),
                                   v(i + 1, 1, 1), v(i, 1, 1))])
        n = len(xs) - 1
        patches["walls"].extend([
            "(%d %d %d %d)" % (v(0, 0, 0), v(0, 0, 1), v(0, 1, 1),
                               v(0, 1, 0)),
            "(%d %d %d %d)" % (v(n, 0, 0), v(n, 1, 0), v(n, 1, 1),
                               v(n, 0, 1))])
        types = {"walls": "wall", "atmosphere": "patch",
                 "frontAndBack": "empty"}
        out = [HEADER % "blockMeshDict", "scale 1;\n\nvertices\n(\n"]
        out.append("\n".join(verts) + "\n);\n\nblocks\n(\n")
        out.append("\n".join(blocks) + "\n);\n\nedges ();\n\nboundary\n(\n")
        order = [o[0] for o in self.openings] + ["walls", "atmosphere",
                                                 "frontAndBack"]
        for name in order:
            out.append("    %s\n    {\n        type %s;\n        faces\n"
                       "        (\n%s\n        );\n    }\n"
                       % (name, types.get(name, "patch"),
                          "\n".join("            " + f
                                    for f in patches[name])))
        out.append(");\n\nmergePatchPairs ();\n")
        return "".join(out)

    def set_fields_dict(self):
        return (HEADER % "setFieldsDict" +
                "defaultFieldValues\n(\n    volScalarFieldValue alpha.grains 0\n);"
                "\n\nregions\n(\n    boxToCell\n    {\n"
                "        box (-1 -1 -1) (%.12g %.12g 2);\n"
                "        fieldValues\n        (\n"
                "            volScalarFieldValue alpha.grains 1\n"
                "        );\n    }\n);\n" % (self.W + 1, self.fill))

    def summary(self):
        s = ("silo %g d x %g d, %d x %d cells (dx = %g d), fill %g d, "
             % (self.W, self.H, self.N, self.ny, self.dx, self.fill))
        if self.n == 1:
            s += "one orifice W = %g d (%d cells)" % (self.w, self.nW)
        else:
            s += ("two orifices W = %g d (%d cells), gap L = %g d"
                  % (self.w, self.nW, self.L))
        return s

    def outlet_patches(self):
        return [o[0] for o in self.openings]


def read_silo_dict(case):
    path = os.path.join(case, "system", "siloDict")
    try:
        d = read(path)
    except (OSError, FoamDictError) as err:
        raise GeometryError(str(err)) from None
    unknown = sorted(set(d) - set(KEYS))
    if unknown:
        raise GeometryError("%s: unknown entry '%s'; allowed: %s"
                            % (path, unknown[0], ", ".join(sorted(KEYS))))
    for k in KEYS:
        if k not in d and k not in ("separation", "preset", "cellsAcross"):
            raise GeometryError("%s: missing entry '%s' (%s)"
                                % (path, k, KEYS[k]))
    controls = resolution(d, path)
    args = {k: d[k] for k in KEYS if k in d and k != "preset"}
    args["cellsAcross"] = controls["cellsAcross"]
    geo = SiloGeometry(source=path, **args)
    geo.controls = controls
    return geo


def resolution(d, source="siloDict"):
    """The preset (or the explicit cellsAcross) of a siloDict: a dict with
    cellsAcross, the time-step controls and the preset's name."""
    if "preset" in d and "cellsAcross" in d:
        raise GeometryError("%s: give either 'preset' or 'cellsAcross', not "
                            "both" % source)
    if "preset" in d:
        name = d["preset"]
        if name not in PRESETS:
            raise GeometryError("%s: entry 'preset' = %r; allowed: %s"
                                % (source, name, ", ".join(PRESETS)))
        return dict(PRESETS[name], preset=name)
    if "cellsAcross" not in d:
        raise GeometryError("%s: missing entry 'preset' (%s) or "
                            "'cellsAcross' (%s)"
                            % (source, KEYS["preset"], KEYS["cellsAcross"]))
    return dict(PRESETS["standard"], cellsAcross=d["cellsAcross"],
                preset="custom")


def preset_controls(controls):
    """Text of system/presetControls (included by controlDict)."""
    lines = ["// preset %s: %d cells across the silo\n"
             % (controls["preset"], controls["cellsAcross"])]
    lines.append("maxCo           %g;\n" % controls["maxCo"])
    lines.append("maxAlphaCo      %g;\n" % controls["maxCo"])
    lines.append("// Viscous number nu dt/dx^2 (docs/numerics.md)\n")
    lines.append("maxViscousNo    %g;\n" % controls["maxViscousNo"])
    return HEADER % "presetControls" + "".join(lines)


def write_case_dicts(case):
    geo = read_silo_dict(case)
    with open(os.path.join(case, "system", "presetControls"), "w") as f:
        f.write(preset_controls(geo.controls))
    with open(os.path.join(case, "system", "blockMeshDict"), "w") as f:
        f.write(geo.block_mesh_dict())
    with open(os.path.join(case, "system", "setFieldsDict"), "w") as f:
        f.write(geo.set_fields_dict())
    return geo


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python3 -m silofoam.silomesh CASE", file=sys.stderr)
        return 2
    try:
        geo = write_case_dicts(argv[0])
    except GeometryError as err:
        print("silomesh: ERROR: %s" % err, file=sys.stderr)
        return 1
    print("silomesh: preset %s; %s"
          % (geo.controls["preset"], geo.summary()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
