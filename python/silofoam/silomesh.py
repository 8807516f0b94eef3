# SPDX-License-Identifier: GPL-3.0-or-later
"""Silo geometry from ``system/siloDict``: mesh dictionaries, setFieldsDict.

Conventions (docs/units.md):

* lengths are in grain diameters d; the silo is one cell column of
  thickness d in z, so OpenFOAM's volume flux is Q for a slab of thickness d
* x runs from 0 to siloWidth, y from 0 (the floor) to siloHeight
* one orifice: centred, width W, patch ``outlet``
* two orifices: L is the **edge-to-edge gap** between them, centred on the
  silo axis; patches ``outletLeft`` and ``outletRight``.  L = 0 is a single
  opening of width 2W, still split into the two patches at the axis
* every orifice edge must fall on a cell face: W/dx and L/(2 dx) must be
  whole numbers, dx = siloWidth/cellsAcross (graded: L/dx_o, dx_o =
  W/orificeCells).  The fill height is rounded to the nearest cell face and
  the value used is printed.

Axisymmetric silos (``geometry axisymmetric;``, default ``planar``): a
cylinder of diameter ``siloWidth`` with one centred circular orifice of
diameter ``orificeWidth``, meshed as a wedge of WEDGE_ANGLE degrees about
the y axis (x is the radius r, from 0 to siloWidth/2).  The cells next to
the axis are prisms (blockMesh collapses their axis face: no patch, no
zero-volume cell); the patches are ``walls`` (side wall and floor),
``outlet``, ``atmosphere`` and the wedge patches ``front`` and ``back``.
The cell size is that of the planar silo with the same resolution
entries (cellsAcross counts cells across the diameter, orificeCells
across the orifice diameter; both must be even).  The flow rate of the
whole cylinder is pi/sin(WEDGE_ANGLE/2) times the wedge's (a cell spans
the chord, not the arc; docs/units.md).

Conical hoppers (``hopperHalfAngle theta;``, axisymmetric only): the
cylinder's lower part becomes a cone of half-angle theta (from the
axis) that narrows to the orifice; the vertical wall starts where the
cone reaches the silo diameter.  A cone does not fit silomesh's
tensor-product blocks, so silomesh writes the (r, y) half-section
instead of blockMeshDict, by ``hopperMesh``: ``structured`` (default,
conemesh.py): ``system/hopper.msh``, the orifice radius in
dx_o = W/orificeCells cells, rows on arcs about the cone's apex whose
cells grow with the distance from it, n columns up the cylinder (the
other graded entries do not apply); ``gmsh``: ``system/hopper.geo``,
quadrilaterals with the preset's cell sizes (dx_o over the orifice and
``refinementMargin`` around it, growing linearly to ``bulkCellSize``
over the length a geometric growth by ``expansionRatio`` would take).
gmshToFoam reads either, and extrudeMesh (``system/extrudeMeshDict``)
rotates it into the same wedge, collapsing the axis edges into prisms.
``mesh_commands`` lists the utilities.
Their numerics differ from a preset's in two entries, which the case
includes from ``etc/caseDicts/conicalHopper/`` after the preset: the exact
wall traction (viscousTranspose ``wallTraction zero``; without it the
converged scheme diverges at the cone wall) and ``ddtFluxCorrection full``
(without it the 30-degree hopper's flow rate followed the time step by
tens of per cent); silomesh warns where a hopper case lacks them.
Their flow rates are not yet resolution-independent (docs/numerics.md
"The conical hopper"); silomesh says so when it writes one.

Resolution: a ``preset`` name, an explicit uniform ``cellsAcross N``, or
an explicit graded mesh (exactly one of the three; a graded preset may
take ``orificeCells n`` beside it: its scheme and time stepping with n
cells across each orifice, for a resolution pair):

* uniform: square cells dx = siloWidth/cellsAcross everywhere;
* graded (``orificeCells``, ``bulkCellSize``, ``refinementMargin``,
  ``expansionRatio``): square cells dx_o = W/orificeCells over the
  openings, ``refinementMargin`` beyond them on both sides and above the
  floor; outside that region the cell size grows geometrically, by at most
  ``expansionRatio`` from one cell to the next, to about ``bulkCellSize``,
  in x and in y separately (a tensor-product multi-block blockMesh:
  all hexahedra, no hanging faces; docs/numerics.md "Orifice-resolving
  meshes").

A preset fixes the mesh (``PRESETS`` below) and the numerics: the time
stepping, the coupling and the face viscosity, which are the dictionaries
``etc/caseDicts/presets/<name>/{controlDict,fvSolution,fvSchemes}`` that
the case includes at the top of its own (silofoam.presets).  silomesh
checks that a siloDict's preset and the included one are the same, and
writes the mesh dictionaries and setFieldsDict only.
Measured Q-hat and wall time of each preset: tutorials/silo/README.md.

The mesh guard: before it builds or writes anything, silomesh works out
the mesh's cell count and smallest cell from the entries and refuses more
than ``maxCells`` (MAX_CELLS) cells or a cell below ``minCellSize``
(MIN_CELL_SIZE d); both are optional siloDict entries, and
``--max-cells``/``--min-cell-size`` on the command line override them.

Run as ``python3 -m silofoam.silomesh CASE`` (the tutorials' Allrun does);
``--mesh`` also runs the mesh utilities (the sweeps use it).
"""

import math
import os
import re
import sys

from .conemesh import cone_grid, hopper_msh
from . import presets
from .foamdict import FoamDictError, parse, read

__all__ = ["SiloGeometry", "GeometryError", "read_silo_dict",
           "write_mesh_dicts",
           "geometry_factor", "require_planar"]

#: The mesh guard: silomesh refuses, before it writes or builds anything
#: at scale, a mesh of more than MAX_CELLS cells or with a cell smaller
#: than MIN_CELL_SIZE d (a typo such as 'orificeCells 10000000;' would
#: otherwise have blockMesh fill the machine's memory).  siloDict's
#: maxCells and minCellSize, or silomesh's --max-cells and
#: --min-cell-size, move the limits.
MAX_CELLS = 2e6
MIN_CELL_SIZE = 0.01

KEYS = {
    "siloWidth": "silo width (d)",
    "siloHeight": "silo height (d)",
    "fillHeight": "initial fill height of grains (d)",
    "nOrifices": "1 or 2",
    "orificeWidth": "W, width of each orifice (d)",
    "separation": "L, edge-to-edge gap of the two orifices (d)",
    "cellsAcross": "N, cells across the silo width (uniform mesh)",
    "orificeCells": "graded mesh: cells across each orifice",
    "bulkCellSize": "graded mesh: cell size far from the orifices (d)",
    "refinementMargin": "graded mesh: width of the fine region beyond the "
                        "openings and above the floor (d)",
    "expansionRatio": "graded mesh: largest size ratio of neighbour cells",
    "preset": "fast, courant32, accurate, courant48, converged8, "
              "converged16, coarse, standard, fine, graded8 or graded16 "
              "(the mesh; the case's controlDict, fvSolution and fvSchemes "
              "include the same preset's numerics)",
    "geometry": "planar (default; a slab of thickness d) or axisymmetric "
                "(a cylinder on a wedge mesh)",
    "hopperHalfAngle": "geometry axisymmetric: a conical hopper of this "
                       "half-angle from the axis (degrees, 5 ... 60) "
                       "above the orifice",
    "hopperMesh": "with hopperHalfAngle: structured (default; a "
                  "spherical-grid cone written as system/hopper.msh) or "
                  "gmsh (system/hopper.geo, unstructured above the lip)",
    "maxCells": "the largest mesh silomesh writes (default %g cells; a "
                "larger one is refused before anything is written)"
                % MAX_CELLS,
    "minCellSize": "the smallest cell silomesh writes (d; default %g)"
                   % MIN_CELL_SIZE,
}
GRADED_KEYS = ("orificeCells", "bulkCellSize", "refinementMargin",
               "expansionRatio")

#: The mesh half of each preset (docs/numerics.md, docs/accuracy.md); its
#: numerics are the dictionaries etc/caseDicts/presets/<name>/ that the
#: case's controlDict, fvSolution and fvSchemes include (silofoam.presets).
#: fast (16 cells across an orifice), courant32 (32) and accurate (40,
#: with 8 outer iterations per step instead of 4), all graded with the
#: courant scheme, are the ones to use; their measured errors and wall
#: times are in discretisation.MEASURED and tutorials/silo/README.md.
#: courant48 (the accurate of 2026-12-15: 48 cells, 4 outer iterations),
#: converged8 and converged16 (the fast and accurate presets until
#: 2026-12-15: the converged scheme at a fixed dt) and the viscous-limit
#: presets stay selectable for comparison; the axisymmetric tutorials and
#: their references use converged8.  With the paper's W = 9.375 d the
#: uniform presets put 6, 8 and 12 cells across an orifice; below about 6
#: cells it stays on the creeping branch.
#: The graded presets refine only around the openings (n cells across
#: each orifice, bulk cells of 3.125 d, a margin of 9.375 d, expansion
#: 1.15): graded8 gives the standard preset's answer in a third of its
#: time, graded16 halves its error (docs/numerics.md "Orifice-resolving
#: meshes").
GRADED_PRESET = dict(bulkCellSize=3.125, refinementMargin=9.375,
                     expansionRatio=1.15)
PRESETS = {
    "fast": dict(graded=dict(GRADED_PRESET, orificeCells=16)),
    "courant32": dict(graded=dict(GRADED_PRESET, orificeCells=32)),
    "accurate": dict(graded=dict(GRADED_PRESET, orificeCells=40)),
    "courant48": dict(graded=dict(GRADED_PRESET, orificeCells=48)),
    "converged8": dict(graded=dict(GRADED_PRESET, orificeCells=8)),
    "converged16": dict(graded=dict(GRADED_PRESET, orificeCells=16)),
    "coarse": dict(cellsAcross=96),
    "standard": dict(cellsAcross=128),
    "fine": dict(cellsAcross=192),
    "graded8": dict(graded=dict(GRADED_PRESET, orificeCells=8)),
    "graded16": dict(graded=dict(GRADED_PRESET, orificeCells=16)),
}
#: siloDict entries that were numerics and where they are set now
MOVED = {
    "scheme": "a case's numerics are the preset it includes: the "
              "#include lines at the top of system/controlDict, fvSolution "
              "and fvSchemes (etc/caseDicts/presets/<name>/; a scheme's "
              "own files are etc/caseDicts/schemes/<scheme>/)",
    "nOuterCorrectors": "system/fvSolution: PIMPLE { nOuterCorrectors N; } "
                        "below the preset's #include",
    "maxDeltaT": "system/controlDict: maxDeltaT DT; below the preset's "
                 "#include",
    "ddtFluxCorrection": "system/fvSolution: PIMPLE { ddtFluxCorrection "
                         "standard|full|none; } below the preset's #include",
}
#: Opening angle of the axisymmetric wedge (degrees)
WEDGE_ANGLE = 5.0
GEOMETRIES = ("planar", "axisymmetric")
#: Allowed hopper half-angles (degrees from the axis)
HOPPER_ANGLES = (5.0, 60.0)
#: How a conical hopper is meshed (conemesh.py, or gmsh from HOPPER_GEO)
HOPPER_MESHES = ("structured", "gmsh")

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


#: The conical hopper's half-section for gmsh (silomesh fills it in)
HOPPER_GEO = """// siloFoam: written by silofoam.silomesh from system/siloDict; do not edit
// Conical hopper, half-angle %(angle)g degrees: the (r, y) half-section
// (x = r), lengths in d.  extrudeMesh rotates its front into the wedge.
// Surface 1, the lip block: a structured (transfinite) trapezoid from the
// orifice up to where the cone's radius has doubled, its cells growing
// with the radius.  Surface 2, the rest: quadrilaterals sized by the
// field below.
Point(1) = {0, 0, 0};
Point(2) = {%(Ro).12g, 0, 0};
Point(3) = {%(R).12g, %(cone).12g, 0};
Point(4) = {%(R).12g, %(H).12g, 0};
Point(5) = {0, %(H).12g, 0};
Point(6) = {%(rLip).12g, %(hLip).12g, 0};
Point(7) = {0, %(hLip).12g, 0};
Line(1) = {1, 2};   // outlet
Line(2) = {2, 6};   // cone, lip block
Line(3) = {6, 3};   // cone
Line(4) = {3, 4};   // side wall
Line(5) = {4, 5};   // atmosphere
Line(6) = {5, 7};   // axis
Line(7) = {7, 1};   // axis, lip block
Line(8) = {6, 7};   // top of the lip block
Curve Loop(1) = {1, 2, 8, 7};
Plane Surface(1) = {1};
Curve Loop(2) = {-8, 3, 4, 5, 6};
Plane Surface(2) = {2};
// the orifice radius in a whole number of cells (its edge on a face)
Transfinite Curve{1, 8} = %(nO)d;
Transfinite Curve{2} = %(nLip)d Using Progression %(qLip).12g;
Transfinite Curve{7} = %(nLip)d Using Progression %(qLipInv).12g;
Transfinite Surface{1};
// dx_o within the refinement margin of the orifice, growing linearly
// to the bulk size
Field[1] = Distance;
Field[1].CurvesList = {1};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = %(lcO).12g;
Field[2].SizeMax = %(lc).12g;
Field[2].DistMin = %(dmin).12g;
Field[2].DistMax = %(dmax).12g;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.RecombinationAlgorithm = 1;
Recombine Surface {1, 2};
ext[] = Extrude {0, 0, 1} { Surface{1, 2}; Layers{1}; Recombine; };
// ext[]: surface 1's top, volume, sides (curves 1, 2, 8, 7), then
// surface 2's top, volume, sides (curves -8, 3, 4, 5, 6)
Physical Surface("front") = {1, 2};
Physical Surface("back") = {ext[0], ext[6]};
Physical Surface("outlet") = {ext[2]};
Physical Surface("walls") = {ext[3], ext[9], ext[10]};
Physical Surface("atmosphere") = {ext[11]};
Physical Surface("axis") = {ext[5], ext[12]};
Physical Volume("section") = {ext[1], ext[7]};
"""

#: extrudeMesh: the gmsh section's front patch rotated by +-angle/2 about
#: the y axis (one layer: the wedge symmetric about z = 0, as blockMesh's)
EXTRUDE_WEDGE = """constructFrom   patch;
sourceCase      "$FOAM_CASE";
sourcePatches   (front);
exposedPatchName back;
flipNormals     false;
extrudeModel    wedge;
nLayers         1;
expansionRatio  1;
sectorCoeffs
{
    point       (0 0 0);
    axis        (0 1 0);
    angle       %g;
}
mergeFaces      false;
// collapse the edges on the axis: the cells there become prisms
mergeTol        1e-6;
"""


class GeometryError(ValueError):
    """A silo that cannot be built; the message names the entry."""


def _whole(value, what):
    n = round(value)
    if abs(value - n) > 1e-9 * max(1.0, abs(value)):
        raise GeometryError(what % value)
    return int(n)


def _integral(value):
    """An integral float (1e9, as a dictionary may write 1000000000) as
    an int; anything else as it is."""
    if isinstance(value, float) and math.isfinite(value) \
            and value.is_integer():
        return int(value)
    return value


def _round_up(x):
    """x rounded up to two significant digits (a limit that admits x)."""
    e = 10.0 ** (math.floor(math.log10(x)) - 1)
    return math.ceil(x / e - 1e-9) * e


def _round_down(x):
    """x rounded down to one significant digit."""
    e = 10.0 ** math.floor(math.log10(x))
    return math.floor(x / e + 1e-9) * e


class MeshLimits:
    """The mesh guard's limits: at most max_cells cells, none smaller than
    min_cell_size d; origin says where each was set, for the message."""

    def __init__(self, max_cells=MAX_CELLS, min_cell_size=MIN_CELL_SIZE):
        self.max_cells = max_cells
        self.min_cell_size = min_cell_size
        self.origin = {"max_cells": "silomesh's default",
                       "min_cell_size": "silomesh's default"}


def _graded_run(dx0, dx1, ratio):
    """Cells growing geometrically from next to a cell of size dx0 up to
    about dx1, each at most ``ratio`` times its neighbour: (n, r, length)
    with sizes dx0 r, dx0 r^2, ..., dx0 r^n = dx1."""
    if dx1 <= dx0 * (1 + 1e-9):
        return 0, 1.0, 0.0
    n = int(math.ceil(math.log(dx1 / dx0) / math.log(ratio) - 1e-9))
    r = (dx1 / dx0) ** (1.0 / n)
    return n, r, dx0 * r * (r ** n - 1) / (r - 1)


class SiloGeometry:
    """A checked flat-bottomed silo with one or two orifices, meshed
    uniformly (cellsAcross) or graded towards the openings (graded)."""

    def __init__(self, siloWidth, siloHeight, fillHeight, nOrifices,
                 orificeWidth, cellsAcross=None, separation=None,
                 source="siloDict", graded=None, geometry="planar",
                 hopperHalfAngle=None, hopperMesh=None,
                 limits=MeshLimits(), preset=None):
        """limits: the mesh guard (MeshLimits; None: no guard, for a case
        that is meshed already); preset: the preset the resolution
        entries came from, for the guard's message."""
        self.source = source
        self.limits, self.preset = limits, preset
        cellsAcross = _integral(cellsAcross)
        if graded is not None:
            graded = dict(graded, orificeCells=_integral(
                graded.get("orificeCells")))
        if geometry not in GEOMETRIES:
            raise GeometryError("%s: entry 'geometry' = %r; allowed: %s"
                                % (source, geometry, ", ".join(GEOMETRIES)))
        self.axisymmetric = geometry == "axisymmetric"
        self.geometry = geometry
        num = {"siloWidth": siloWidth, "siloHeight": siloHeight,
               "fillHeight": fillHeight, "orificeWidth": orificeWidth,
               "nOrifices": nOrifices}
        if cellsAcross is not None:
            num["cellsAcross"] = cellsAcross
        if separation is not None:
            num["separation"] = separation
        if graded is not None:
            num.update(graded)
        if hopperHalfAngle is not None:
            num["hopperHalfAngle"] = hopperHalfAngle
        for k, v in num.items():
            if isinstance(v, bool) or not isinstance(v, (int, float)) \
                    or not math.isfinite(v):
                raise GeometryError("%s: entry '%s' = %r is not a number"
                                    % (source, k, v))
        if (cellsAcross is None) == (graded is None):
            raise GeometryError("%s: give either 'cellsAcross' (uniform) or "
                                "the graded entries %s" % (
                                    source, ", ".join(GRADED_KEYS)))
        self._positive("siloWidth", siloWidth)
        self._positive("siloHeight", siloHeight)
        self._positive("fillHeight", fillHeight)
        self._positive("orificeWidth", orificeWidth)
        if cellsAcross is not None and (not isinstance(cellsAcross, int)
                                        or cellsAcross < 4):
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
        self.L = None
        self.graded = dict(graded) if graded is not None else None
        self.hopper = None
        conical = hopperHalfAngle is not None     # meshed from the sizes alone
        if self.axisymmetric:
            self._axis_openings(separation, cellsAcross, graded)
        else:
            self._planar_openings(separation)
        if graded is None:
            self._uniform(cellsAcross)
        else:
            self._graded(check_fit=not conical, **graded)
        self.N = sum(s[2] for s in self.xsegs)      # cells across
        self.ny = sum(s[2] for s in self.ysegs)     # cells up
        # the guard, before any list of faces or points is built
        if conical:
            self._guard(*self._hopper_size(hopperHalfAngle, hopperMesh))
        else:
            self._guard(self.N * self.ny, "%d x %d" % (self.N, self.ny),
                        self.dxOrifice)
        faces = self.y_faces()
        nFill = min(range(1, len(faces)),
                    key=lambda j: abs(faces[j] - fillHeight))
        self.fill = faces[nFill]
        if conical:
            self._hopper(hopperHalfAngle, fillHeight, hopperMesh)
        elif hopperMesh is not None:
            raise GeometryError("%s: entry 'hopperMesh' is only for a "
                                "conical hopper (with 'hopperHalfAngle')"
                                % source)

    def _resolution_entries(self):
        """The siloDict entries that set the cell sizes, as a phrase."""
        if self.graded is None:
            text = "cellsAcross %.10g" % (2 * self.W / self.dx
                                       if self.axisymmetric
                                       else self.W / self.dx)
        else:
            text = ", ".join("%s %.10g" % (k, self.graded[k])
                             for k in GRADED_KEYS)
        if self.preset is not None:
            text += " (preset %s)" % self.preset
        return "%s, on a %g d x %g d silo" % (
            text, 2 * self.W if self.axisymmetric else self.W, self.H)

    def _guard(self, cells, shape, smallest):
        """GeometryError if the mesh would exceed the limits: called with
        its size worked out from the entries, before it is built."""
        lim = self.limits
        if lim is None:
            return
        size = ("dx = siloWidth/cellsAcross" if self.graded is None
                else "dx_o = orificeWidth/orificeCells")
        if cells > lim.max_cells:
            need = _round_up(cells)
            raise GeometryError(
                "%s: the mesh would have %.6g cells (%s), more than "
                "maxCells %g (%s); the cell sizes come from %s. Nothing "
                "was written. Use fewer cells, or raise the limit: "
                "'maxCells %g;' in the siloDict or silomesh --max-cells %g"
                % (self.source, cells, shape, lim.max_cells,
                   lim.origin["max_cells"],
                   self._resolution_entries(), need, need))
        if smallest < lim.min_cell_size:
            allow = _round_down(smallest)
            raise GeometryError(
                "%s: the smallest cell would be %.3g d (%s), smaller than "
                "minCellSize %g d (%s); the cell sizes come from %s. "
                "Nothing was written. Use larger cells, or lower the "
                "limit: 'minCellSize %g;' in the siloDict or silomesh "
                "--min-cell-size %g"
                % (self.source, smallest, size, lim.min_cell_size,
                   lim.origin["min_cell_size"], self._resolution_entries(),
                   allow, allow))

    def _hopper_size(self, angle, mesh):
        """(cells, shape, smallest cell) of a conical hopper's mesh,
        worked out without building it: the structured grid's layers
        (conemesh.cone_grid's counts), or for gmsh the graded cylinder
        of the same cell sizes, which holds the cone.  An angle or mesh
        that _hopper refuses gives the cylinder's count."""
        dxo = self.dxOrifice
        cylinder = (self.N * self.ny, "%d x %d" % (self.N, self.ny), dxo)
        if (mesh not in (None, "structured")
                or not HOPPER_ANGLES[0] <= angle <= HOPPER_ANGLES[1]
                or not 0 < self.w / 2 < self.W):
            return cylinder
        n = max(1, int(round(self.w / 2 / dxo)))
        th = math.radians(angle)
        cone_layers = max(1, int(round(math.log(2 * self.W / self.w)
                                       / math.log(1 + th / n))))
        cone = (self.W - self.w / 2) / math.tan(th)
        top_layers = max(1, int(round((self.H - cone) / (self.W / n))))
        return (n * (cone_layers + top_layers),
                "%d x %d" % (n, cone_layers + top_layers), dxo)

    def _hopper(self, angle, fillHeight, mesh):
        """The cone from the orifice edge (r = D/2, y = 0) to the side
        wall (r = D_s/2, y = coneHeight), meshed structured (conemesh)
        or by gmsh; the fill height is not rounded."""
        source = self.source
        mesh = HOPPER_MESHES[0] if mesh is None else mesh
        if mesh not in HOPPER_MESHES:
            raise GeometryError("%s: entry 'hopperMesh' = %r; allowed: %s"
                                % (source, mesh, ", ".join(HOPPER_MESHES)))
        if not self.axisymmetric:
            raise GeometryError(
                "%s: entry 'hopperHalfAngle' needs 'geometry axisymmetric' "
                "(a conical hopper; the planar hopper is the gmsh tutorial "
                "tutorials/silo/hopper)" % source)
        lo, hi = HOPPER_ANGLES
        if not lo <= angle <= hi:
            raise GeometryError(
                "%s: entry 'hopperHalfAngle' = %g; allowed: [%g, %g] degrees "
                "from the axis (above 60 the lip block is one flat layer "
                "and checkMesh finds a skewed face; 90 is the flat-bottomed "
                "cylinder: leave the entry out)" % (source, angle, lo, hi))
        if self.w >= self.W:
            raise GeometryError(
                "%s: a conical hopper needs siloWidth > 2 orificeWidth (its "
                "lip block reaches the radius D = %g d; the silo radius is "
                "%g d)" % (source, self.w, self.W))
        cone = (self.W - self.w / 2) / math.tan(math.radians(angle))
        if cone + self.dx > self.H:
            raise GeometryError(
                "%s: entry 'hopperHalfAngle' = %g: the cone is %g d high, "
                "more than siloHeight %g d less one bulk cell; raise "
                "siloHeight or hopperHalfAngle" % (source, angle, cone,
                                                   self.H))
        self.hopper = dict(angle=float(angle), coneHeight=cone, mesh=mesh)
        self.fill = float(fillHeight)

    def _planar_openings(self, separation):
        source = self.source
        if self.n == 2:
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
        c = self.W / 2
        if self.n == 1:
            self.openings = [("outlet", c - self.w / 2, c + self.w / 2)]
        else:
            self.openings = [("outletLeft", c - self.L / 2 - self.w,
                              c - self.L / 2),
                             ("outletRight", c + self.L / 2,
                              c + self.L / 2 + self.w)]

    def _axis_openings(self, separation, cellsAcross, graded):
        """The cylinder: x is the radius, from the axis to the side wall
        at siloWidth/2 (self.W is then the radius); the orifice covers
        r < orificeWidth/2."""
        source = self.source
        if self.n != 1 or separation is not None:
            raise GeometryError("%s: geometry axisymmetric has one centred "
                                "orifice: nOrifices must be 1, without "
                                "'separation'" % source)
        if self.w >= self.W:
            raise GeometryError(
                "%s: the orifice (diameter %g d) does not fit in the silo "
                "diameter %g d" % (source, self.w, self.W))
        across = cellsAcross if graded is None else graded["orificeCells"]
        key = "cellsAcross" if graded is None else "orificeCells"
        if isinstance(across, int) and across % 2:
            raise GeometryError(
                "%s: entry '%s' = %d must be even for geometry axisymmetric "
                "(it counts cells across the diameter; the mesh has half of "
                "them, from the axis out)" % (source, key, across))
        self.W = self.W / 2
        self.openings = [("outlet", 0.0, self.w / 2)]

    def _positive(self, key, value):
        if not value > 0:
            raise GeometryError("%s: entry '%s' = %g; allowed: (0, inf)"
                                % (self.source, key, value))

    def _uniform(self, cellsAcross):
        """Square cells dx = siloWidth/cellsAcross; x segments between the
        orifice edges."""
        source = self.source
        across = 2 * self.W if self.axisymmetric else self.W
        self.dx = self.dxOrifice = across / cellsAcross
        ny = _whole(self.H / self.dx,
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
        if self.axisymmetric:
            _whole(self.w / 2 / self.dx,
                   source + ": orifice radius/dx = %g: the orifice edge is not "
                   "on a cell face; use an even number of cells across the "
                   "orifice")
        elif self.n == 1:
            _whole((c - self.w / 2) / self.dx,
                   source + ": orifice edge at %g cells is not on a cell "
                   "face; use an even number of cells across the orifice "
                   "or change cellsAcross")
        else:
            _whole(self.L / (2 * self.dx),
                   source + ": separation/(2 dx) = %g: the orifice edges do "
                   "not fall on cell faces; choose L as an even number of "
                   "cells")
            _whole(c / self.dx, source + ": silo axis at %g cells is not a "
                   "cell face; use an even cellsAcross")
        xs = self.breakpoints()
        self.xsegs = [(a, b, _whole((b - a) / self.dx, "internal error: "
                                    "column of %g cells"), 1.0)
                      for a, b in zip(xs[:-1], xs[1:])]
        self.ysegs = [(0.0, self.H, ny, 1.0)]
        self.margin = self.growth = 0.0

    def _graded(self, orificeCells, bulkCellSize, refinementMargin,
                expansionRatio, check_fit=True):
        """Tensor-product grading: uniform dx_o over the openings plus the
        margin (in x) and up to the margin (in y), geometric growth by
        at most expansionRatio, then uniform cells of about bulkCellSize.
        check_fit False (a hopper is meshed from the sizes alone):
        the blocks need not fit."""
        source = self.source
        if not isinstance(orificeCells, int) or orificeCells < 2:
            raise GeometryError(
                "%s: entry 'orificeCells' = %r must be an integer >= 2"
                % (source, orificeCells))
        dxo = self.w / orificeCells
        if not dxo <= bulkCellSize <= min(self.W, self.H) / 4:
            raise GeometryError(
                "%s: entry 'bulkCellSize' = %g; allowed: [%g, %g] (from the "
                "orifice cell size W/orificeCells to a quarter of the silo)"
                % (source, bulkCellSize, dxo, min(self.W, self.H) / 4))
        if not 1 < expansionRatio <= 1.5:
            raise GeometryError(
                "%s: entry 'expansionRatio' = %g; allowed: (1, 1.5]"
                % (source, expansionRatio))
        if refinementMargin < 0:
            raise GeometryError(
                "%s: entry 'refinementMargin' = %g; allowed: [0, inf)"
                % (source, refinementMargin))
        self.dxOrifice = dxo
        self.dx = float(bulkCellSize)
        self.nW = orificeCells
        if self.n == 2:
            _whole(self.L / dxo, source + ": separation/dx_o = %g: the "
                   "orifice edges do not fall on cell faces; choose "
                   "orificeCells so that separation is a whole number of "
                   "orifice cells")
        nm = int(round(refinementMargin / dxo))
        margin = nm * dxo
        lo, hi = self.openings[0][1] - margin, self.openings[-1][2] + margin
        if self.axisymmetric:
            lo = 0.0            # the fine region starts at the axis
        ng, r, lg = _graded_run(dxo, self.dx, expansionRatio)
        self.margin, self.growth = margin, lg
        room = min(self.W - hi, self.H - margin,
                   self.W if self.axisymmetric else lo)
        if check_fit and room < lg + 0.5 * self.dx:
            raise GeometryError(
                "%s: the graded region does not fit: refinementMargin %g d "
                "plus %d growing cells (%g d) from dx_o = %g d to "
                "bulkCellSize %g d leave %g d to the wall or the top; reduce "
                "refinementMargin or bulkCellSize, or raise expansionRatio"
                % (source, margin, ng, lg, dxo, self.dx, room - lg))

        def bulk(a, b):
            return (a, b, max(1, int(round((b - a) / self.dx))), 1.0)

        # x: wall | bulk | growing | margin, openings, gaps, margin |
        #    growing | bulk | wall  (blockMesh grading: last/first cell)
        fine = [lo] + [b for b in self.breakpoints() if lo < b < hi] + [hi]
        x = []
        if not self.axisymmetric:
            x.append(bulk(0.0, lo - lg))
            if ng:
                x.append((lo - lg, lo, ng, r ** (1 - ng)))
        for a, b in zip(fine[:-1], fine[1:]):
            x.append((a, b, _whole((b - a) / dxo, "internal error: fine "
                                   "column of %g cells"), 1.0))
        if ng:
            x.append((hi, hi + lg, ng, r ** (ng - 1)))
        x.append(bulk(hi + lg, self.W))
        self.xsegs = [s for s in x if s[1] - s[0] > 1e-12]
        y = [(0.0, margin, nm, 1.0)] if nm else []
        if ng:
            y.append((margin, margin + lg, ng, r ** (ng - 1)))
        y.append(bulk(margin + lg, self.H))
        self.ysegs = y

    # ------------------------------------------------------------------
    def breakpoints(self):
        xs = {0.0, self.W}
        for _, a, b in self.openings:
            xs.update((a, b))
        return sorted(xs)

    @staticmethod
    def _faces(segs):
        out = [segs[0][0]]
        for a, b, n, e in segs:
            if e == 1.0:
                out += [a + (b - a) * (k + 1) / n for k in range(n)]
            else:
                r = e ** (1.0 / (n - 1))
                s0 = (b - a) * (r - 1) / (r ** n - 1)
                out += [a + s0 * (r ** (k + 1) - 1) / (r - 1)
                        for k in range(n)]
        return out

    def x_faces(self):
        """x of every cell face column, left to right."""
        return self._faces(self.xsegs)

    def y_faces(self):
        """y of every cell face row, floor to top."""
        return self._faces(self.ysegs)

    def n_cells(self):
        return self.N * self.ny

    def patch_of_column(self, a, b):
        for name, lo, hi in self.openings:
            if lo - 1e-9 <= a and b <= hi + 1e-9:
                return name
        return "walls"

    def _vertices(self, xs, ys):
        """The blockMesh points and their index (i, j, k) -> point, k = 0
        front, 1 back.  Planar: z = 0 and d (one grain diameter thick: the
        flux is Q of a slab of width d).  Axisymmetric: the point at
        radius r sits at (r cos(a/2), y, -+r sin(a/2)), a = WEDGE_ANGLE,
        and the two axis points are one, so the blocks next to the axis
        are collapsed hexahedra (prisms) without an axis face."""
        half = math.radians(WEDGE_ANGLE / 2)
        verts, index = [], {}
        for i, x in enumerate(xs):
            for j, y in enumerate(ys):
                for k in (0, 1):
                    if self.axisymmetric and i == 0 and k == 1:
                        index[i, j, k] = index[i, j, 0]
                        continue
                    index[i, j, k] = len(verts)
                    if self.axisymmetric:
                        p = (x * math.cos(half), y,
                             (2 * k - 1) * x * math.sin(half))
                    else:
                        p = (x, y, float(k))
                    verts.append("    (%.12g %.12g %.12g)" % p)
        return verts, index

    def block_mesh_dict(self):
        xs = [s[0] for s in self.xsegs] + [self.W]
        ys = [s[0] for s in self.ysegs] + [self.H]
        nvx, nvy = len(xs), len(ys)    # vertex columns and rows
        verts, index = self._vertices(xs, ys)

        def v(i, j, k):
            return index[i, j, k]

        # front and back: one empty patch (planar) or two wedges
        front, back = (("front", "back") if self.axisymmetric
                       else ("frontAndBack", "frontAndBack"))
        blocks, patches = [], {}
        for i, (xa, xb, ncx, ex) in enumerate(self.xsegs):
            for j, (_, _, ncy, ey) in enumerate(self.ysegs):
                blocks.append(
                    "    hex (%d %d %d %d %d %d %d %d) (%d %d 1) "
                    "simpleGrading (%.12g %.12g 1)"
                    % (v(i, j, 0), v(i + 1, j, 0), v(i + 1, j + 1, 0),
                       v(i, j + 1, 0), v(i, j, 1), v(i + 1, j, 1),
                       v(i + 1, j + 1, 1), v(i, j + 1, 1), ncx, ncy, ex, ey))
                patches.setdefault(front, []).append(
                    "(%d %d %d %d)" % (v(i, j, 0), v(i, j + 1, 0),
                                       v(i + 1, j + 1, 0), v(i + 1, j, 0)))
                patches.setdefault(back, []).append(
                    "(%d %d %d %d)" % (v(i, j, 1), v(i + 1, j, 1),
                                       v(i + 1, j + 1, 1), v(i, j + 1, 1)))
            patches.setdefault(self.patch_of_column(xa, xb), []).append(
                "(%d %d %d %d)" % (v(i, 0, 0), v(i + 1, 0, 0),
                                   v(i + 1, 0, 1), v(i, 0, 1)))
            patches.setdefault("atmosphere", []).append(
                "(%d %d %d %d)" % (v(i, nvy - 1, 0), v(i, nvy - 1, 1),
                                   v(i + 1, nvy - 1, 1), v(i + 1, nvy - 1, 0)))
        n = nvx - 1
        for j in range(nvy - 1):
            if not self.axisymmetric:       # the left wall (not the axis)
                patches.setdefault("walls", []).append(
                    "(%d %d %d %d)" % (v(0, j, 0), v(0, j, 1),
                                       v(0, j + 1, 1), v(0, j + 1, 0)))
            patches.setdefault("walls", []).append(
                "(%d %d %d %d)" % (v(n, j, 0), v(n, j + 1, 0),
                                   v(n, j + 1, 1), v(n, j, 1)))
        types = {"walls": "wall", "atmosphere": "patch",
                 "frontAndBack": "empty", "front": "wedge", "back": "wedge"}
        out = [HEADER % "blockMeshDict", "scale 1;\n\nvertices\n(\n"]
        out.append("\n".join(verts) + "\n);\n\nblocks\n(\n")
        out.append("\n".join(blocks) + "\n);\n\nedges ();\n\nboundary\n(\n")
        order = ([o[0] for o in self.openings] + ["walls", "atmosphere"]
                 + sorted({front, back}, key=(front, back).index))
        for name in order:
            out.append("    %s\n    {\n        type %s;\n        faces\n"
                       "        (\n%s\n        );\n    }\n"
                       % (name, types.get(name, "patch"),
                          "\n".join("            " + f
                                    for f in patches[name])))
        out.append(");\n\n")
        if self.axisymmetric:
            # the collapsed faces on the axis: none is left, the patch is
            # empty
            out.append("defaultPatch\n{\n    name axis;\n    type empty;\n}"
                       "\n\n")
        out.append("mergePatchPairs ();\n")
        return "".join(out)

    def hopper_geo(self):
        """gmsh input of the conical hopper's (r, y) half-section, one
        cell thick in z (extrudeMesh turns its front into the wedge)."""
        h = self.hopper
        Ro = self.w / 2
        # the lip block ends where the cone radius is 2 Ro; its layers
        # grow by q with the cell width (square cells: q = 1 + dx_o/hLip)
        hLip = Ro / math.tan(math.radians(h["angle"]))
        nLip = max(1, int(round(math.log(2) /
                                math.log(1 + self.dxOrifice / hLip))))
        q = 2 ** (1.0 / nLip)
        return HOPPER_GEO % dict(
            angle=h["angle"], R=self.W, H=self.H, Ro=Ro,
            cone=h["coneHeight"], lcO=self.dxOrifice, lc=self.dx,
            nO=int(round(Ro / self.dxOrifice)) + 1,
            rLip=2 * Ro, hLip=hLip, nLip=nLip + 1, qLip=q, qLipInv=1 / q,
            dmin=self.margin, dmax=self.margin + max(self.growth, 1e-6))

    def extrude_mesh_dict(self):
        return HEADER % "extrudeMeshDict" + EXTRUDE_WEDGE % WEDGE_ANGLE

    def cone_cells(self):
        """Cells across the orifice radius of a structured hopper."""
        return _whole(self.w / 2 / self.dxOrifice, self.source + ": orifice "
                      "radius/dx_o = %g is not a whole number of cells")

    def hopper_msh(self):
        """gmsh msh2 text of the structured hopper's half-section
        (conemesh.py), one unit thick in z."""
        rows, _ = cone_grid(self.w / 2, self.W, self.H, self.hopper["angle"],
                            self.cone_cells())
        return hopper_msh(rows, "$Comments\nsiloFoam: written by "
                          "silofoam.silomesh from system/siloDict; do not "
                          "edit\n$EndComments\n")

    def mesh_files(self):
        """(name, text) of the mesh dictionaries under system/."""
        if self.hopper is None:
            return [("blockMeshDict", self.block_mesh_dict())]
        if self.hopper["mesh"] == "structured":
            return [("hopper.msh", self.hopper_msh()),
                    ("extrudeMeshDict", self.extrude_mesh_dict())]
        return [("hopper.geo", self.hopper_geo()),
                ("extrudeMeshDict", self.extrude_mesh_dict())]

    def mesh_commands(self):
        """(log name, command) of the utilities that mesh the case, run in
        the case folder."""
        if self.hopper is None:
            return [("blockMesh", "blockMesh")]
        if self.hopper["mesh"] == "structured":
            convert = [("gmshToFoam", "gmshToFoam system/hopper.msh")]
        else:
            convert = [("gmsh", "gmsh -3 system/hopper.geo -format msh2 "
                        "-o hopper.msh"),
                       ("gmshToFoam", "gmshToFoam hopper.msh")]
        return convert + [
            ("extrudeMesh", "extrudeMesh"),
            ("patchtypes", "/usr/bin/python3 -m silofoam.patchtypes . "
             "front=wedge back=wedge walls=wall axis=empty")]

    def set_fields_dict(self):
        return (HEADER % "setFieldsDict" +
                "defaultFieldValues\n(\n    volScalarFieldValue alpha.grains 0\n);"
                "\n\nregions\n(\n    boxToCell\n    {\n"
                "        box (-1 -1 %.12g) (%.12g %.12g %.12g);\n"
                "        fieldValues\n        (\n"
                "            volScalarFieldValue alpha.grains 1\n"
                "        );\n    }\n);\n"
                % (-self.W - 1, self.W + 1, self.fill, self.W + 2))

    def summary(self):
        if self.hopper is not None:
            cells = ("structured cells of %g d at the orifice, growing "
                     "with the cone" % self.dxOrifice
                     if self.hopper["mesh"] == "structured" else
                     "gmsh cells of %g d at the orifice, %g d in the bulk"
                     % (self.dxOrifice, self.dx))
            return ("conical hopper, half-angle %g degrees (cone %g d high) "
                    "under a cylinder D_s = %g d x %g d, %g-degree wedge, "
                    "%s, fill %g d, orifice D = %g d (%d cells across its "
                    "radius)" % (self.hopper["angle"],
                                 self.hopper["coneHeight"], 2 * self.W,
                                 self.H, WEDGE_ANGLE, cells, self.fill, self.w,
                                 int(round(self.w / 2 / self.dxOrifice))))
        if self.axisymmetric:
            res = ("%d cells (dx = %g d)" % (self.n_cells(), self.dx)
                   if self.graded is None else
                   "graded %d cells (dx = %g d at the orifice, %g d in the "
                   "bulk)" % (self.n_cells(), self.dxOrifice, self.dx))
            return ("cylinder D_s = %g d x %g d, %g-degree wedge, %d x %d "
                    "cells, %s, fill %g d, orifice D = %g d (%d cells across "
                    "its radius)" % (2 * self.W, self.H, WEDGE_ANGLE, self.N,
                                     self.ny, res, self.fill, self.w,
                                     int(round(self.w / 2 / self.dxOrifice))))
        if self.graded is None:
            s = ("silo %g d x %g d, %d x %d cells (dx = %g d), fill %g d, "
                 % (self.W, self.H, self.N, self.ny, self.dx, self.fill))
        else:
            s = ("silo %g d x %g d, graded %d x %d cells (dx = %g d at the "
                 "orifices, %g d in the bulk, expansion <= %g), fill %g d, "
                 % (self.W, self.H, self.N, self.ny, self.dxOrifice, self.dx,
                    self.graded["expansionRatio"], self.fill))
        if self.n == 1:
            s += "one orifice W = %g d (%d cells)" % (self.w, self.nW)
        else:
            s += ("two orifices W = %g d (%d cells), gap L = %g d"
                  % (self.w, self.nW, self.L))
        return s

    def outlet_patches(self):
        return [o[0] for o in self.openings]


def geometry_factor(case):
    """(geometry, factor): the whole silo's volume per mesh volume, 1 for
    the planar slab, pi/sin(angle/2) for silomesh's axisymmetric wedge
    (its cells span 2 r sin(angle/2) of the circumference 2 pi r)."""
    try:
        silo = read(os.path.join(case, "system", "siloDict"))
    except (OSError, FoamDictError):
        return "planar", 1.0
    geometry = silo.get("geometry", "planar")
    if geometry == "axisymmetric":
        half = math.radians(WEDGE_ANGLE / 2)
        return geometry, math.pi / math.sin(half)
    return geometry, 1.0


def require_planar(case, what):
    """ValueError unless the case is a planar silo (or has no siloDict)."""
    geometry, _ = geometry_factor(case)
    if geometry != "planar":
        raise ValueError("%s is for planar silos; %s has geometry %s"
                         % (what, os.path.join(case, "system", "siloDict"),
                            geometry))


def _limit(value, key, where):
    """A guard limit as given: maxCells in [1, inf), minCellSize in
    (0, inf); GeometryError naming where it came from otherwise."""
    ok = (not isinstance(value, bool) and isinstance(value, (int, float))
          and math.isfinite(value)
          and (value >= 1 if key == "maxCells" else value > 0))
    if not ok:
        raise GeometryError("%s: entry '%s' = %r; allowed: %s" % (
            where, key, value,
            "[1, inf)" if key == "maxCells" else "(0, inf) d"))
    return value


def mesh_limits(d, path, max_cells=None, min_cell_size=None):
    """The guard's limits: silomesh's defaults, a siloDict's maxCells and
    minCellSize over them, the command line's over those."""
    limits = MeshLimits()
    for key, attr, cli, option in (
            ("maxCells", "max_cells", max_cells, "--max-cells"),
            ("minCellSize", "min_cell_size", min_cell_size,
             "--min-cell-size")):
        if cli is not None:
            setattr(limits, attr, _limit(cli, key, "silomesh " + option))
            limits.origin[attr] = "set by " + option
        elif key in d:
            setattr(limits, attr, _limit(d[key], key, path))
            limits.origin[attr] = "set in the siloDict"
    return limits


def read_silo_dict(case, limits=None, check_size=True):
    """The checked SiloGeometry of case/system/siloDict.  limits: the
    command line's (max_cells, min_cell_size), either None; check_size
    False skips the mesh guard, for a tool that reads a meshed case."""
    path = os.path.join(case, "system", "siloDict")
    try:
        d = read(path)
    except (OSError, FoamDictError) as err:
        raise GeometryError(str(err)) from None
    moved = sorted(set(d) & set(MOVED))
    if moved:
        raise GeometryError("%s: entry '%s' is a numerical choice and no "
                            "longer a siloDict entry: %s"
                            % (path, moved[0], MOVED[moved[0]]))
    unknown = sorted(set(d) - set(KEYS))
    if unknown:
        raise GeometryError("%s: unknown entry '%s'; allowed: %s"
                            % (path, unknown[0], ", ".join(sorted(KEYS))))
    for k in KEYS:
        if k not in d and k not in ("separation", "preset", "cellsAcross",
                                    "geometry", "hopperHalfAngle",
                                    "hopperMesh", "maxCells", "minCellSize") \
                and k not in GRADED_KEYS:
            raise GeometryError("%s: missing entry '%s' (%s)"
                                % (path, k, KEYS[k]))
    mesh = resolution(d, path)
    args = {k: d[k] for k in KEYS if k in d and k not in
            ("preset", "cellsAcross", "maxCells", "minCellSize")
            and k not in GRADED_KEYS}
    args["limits"] = (mesh_limits(d, path, *(limits or (None, None)))
                      if check_size else None)
    args["preset"] = d.get("preset")
    if "graded" in mesh:
        args["graded"] = mesh["graded"]
    else:
        args["cellsAcross"] = mesh["cellsAcross"]
    geo = SiloGeometry(source=path, **args)
    geo.label = mesh["preset"]
    return geo


def resolution(d, source="siloDict"):
    """The mesh of a siloDict: {'preset': its label, 'graded': {...}} or
    {'preset': ..., 'cellsAcross': N}; the label is the preset's name
    (with ', orificeCells n' where the siloDict changes it) or 'custom'
    for explicit entries."""
    given = [k for k in ("preset", "cellsAcross") if k in d]
    graded = [k for k in GRADED_KEYS if k in d]
    # a graded preset with its orifice resolution changed (resolution
    # pairs at one scheme): 'preset P; orificeCells n;'
    override = "preset" in d and graded == ["orificeCells"]
    if graded and not override:
        given.append("graded entries")
    if len(given) > 1:
        raise GeometryError("%s: give one of 'preset', 'cellsAcross' or the "
                            "graded entries (%s), not %s"
                            % (source, ", ".join(GRADED_KEYS),
                               " and ".join(given)))
    if "preset" in d:
        name = d["preset"]
        if name not in PRESETS:
            raise GeometryError("%s: entry 'preset' = %r; allowed: %s"
                                % (source, name, ", ".join(PRESETS)))
        if not override:
            return dict(PRESETS[name], preset=name)
        if "graded" not in PRESETS[name]:
            raise GeometryError("%s: entry 'orificeCells' with 'preset %s': "
                                "only a graded preset's orifice cells can be "
                                "changed (%s); %s is uniform" % (
                                    source, name, ", ".join(
                                        k for k, v in PRESETS.items()
                                        if "graded" in v), name))
        return dict(preset="%s, orificeCells %s" % (name, d["orificeCells"]),
                    graded=dict(PRESETS[name]["graded"],
                                orificeCells=d["orificeCells"]))
    if graded:
        missing = [k for k in GRADED_KEYS if k not in d]
        if missing:
            raise GeometryError("%s: graded mesh: missing entry '%s' (%s)"
                                % (source, missing[0], KEYS[missing[0]]))
        return dict(graded={k: d[k] for k in GRADED_KEYS}, preset="custom")
    if "cellsAcross" not in d:
        raise GeometryError("%s: missing entry 'preset' (%s), 'cellsAcross' "
                            "(%s) or the graded entries (%s)"
                            % (source, KEYS["preset"], KEYS["cellsAcross"],
                               ", ".join(GRADED_KEYS)))
    return dict(cellsAcross=d["cellsAcross"], preset="custom")


def write_mesh_dicts(case, limits=None):
    """Write the mesh dictionaries and setFieldsDict of
    case/system/siloDict, after checking that the case includes the
    numerics of the siloDict's preset (silofoam.presets); nothing when
    either is refused.  limits: as read_silo_dict's."""
    geo = read_silo_dict(case, limits)
    try:
        presets.check(case, geo.preset)
    except (OSError, presets.PresetError, FoamDictError) as err:
        raise GeometryError(str(err)) from None
    files = [("setFieldsDict", geo.set_fields_dict())] + geo.mesh_files()
    for name, text in files:
        with open(os.path.join(case, "system", name), "w") as f:
            f.write(text)
    return geo


def run_mesh_commands(case, geo):
    """Run geo's mesh utilities in the case, each logged to
    log.<utility>; the first that fails stops (returns its exit code)."""
    import subprocess
    for name, cmd in geo.mesh_commands():
        with open(os.path.join(case, "log." + name), "w") as log:
            rc = subprocess.call(cmd, shell=True, cwd=case, stdout=log,
                                 stderr=subprocess.STDOUT)
        if rc:
            print("silomesh: ERROR: %s failed (exit %d); see %s"
                  % (cmd, rc, os.path.join(case, "log." + name)),
                  file=sys.stderr)
            return rc
    return 0


#: the conical hopper's outer loop (docs/numerics.md "2026-12-21"): the
#: lagged viscosity's fixed-point iteration circles unless the viscosity
#: is relaxed (fvSolution relaxationFactors/fields nu1) by at most
#: HOPPER_ETA_RELAXATION, and converges in HOPPER_OUTER_ITERATIONS
HOPPER_ETA_RELAXATION = 0.3
HOPPER_OUTER_ITERATIONS = 32
#: below this half-angle (degrees) the loop needs HOPPER_ETA_RELAXATION_STEEP
#: (measured at 15 degrees, where 0.3 still circles; the angles between 15
#: and 30 are not measured and get the stricter factor)
HOPPER_STEEP_ANGLE = 30.0
HOPPER_ETA_RELAXATION_STEEP = 0.2


def hopper_eta_relaxation(angle):
    """The weakest viscosity relaxation (the largest nu1 factor) under
    which a conical hopper of this half-angle's loop converged at 16
    cells across the orifice (at 15 degrees it did not with 32 or 48:
    docs/numerics.md "2026-12-21")."""
    return HOPPER_ETA_RELAXATION_STEEP if angle < HOPPER_STEEP_ANGLE \
        else HOPPER_ETA_RELAXATION


def viscosity_relaxation(fv_solution):
    """The grain viscosity's relaxation factor between outer iterations
    (an fvSolution's relaxationFactors/fields nu1; 1 where it has none).
    Only that block is read: the preset files it includes elsewhere need
    not exist yet."""
    with open(fv_solution) as f:
        m = re.search(r"(?ms)^relaxationFactors\s*\{.*?^\}", f.read())
    d = parse(m.group(0)) if m else {}
    return float(d.get("relaxationFactors", {}).get("fields", {}).get(
        "nu1", 1))


#: below this many cells across the orifice the face flux's pressure
#: smoothing chooses a conical hopper's state (docs/numerics.md "2026-12-20")
HOPPER_SMOOTHING_CELLS = 32


def hopper_warnings(case, geo):
    """What a conical hopper case should be told (docs/numerics.md "The
    conical hopper" and "2026-12-21"): its eta cap and outer
    iterations where they make the flow rate depend on the count, too few
    cells across the orifice for the flow rate to be the model's, and the
    flow rate's dependence on the time step and the cells."""
    lines = []
    cap = None
    try:
        tp = read(os.path.join(case, "constant", "transportProperties"))
        grains = tp[tp["phases"][0]]
        coeffs = grains.get(grains["transportModel"] + "Coeffs", grains)
        cap = coeffs.get("etaMaxCap", "min")
    except (OSError, FoamDictError, KeyError, IndexError, TypeError):
        pass
    if cap == "min":
        lines.append("etaMaxCap min on a conical hopper: its flow rate "
                     "then depends on the outer iterations' count (30 "
                     "degrees, 16 cells across the orifice: Q_hat 100.4, "
                     "146.0 and 94.3 with 4, 8 and 16); set 'etaMaxCap "
                     "harmonic;' in the grains' coefficients "
                     "(docs/numerics.md \"2026-12-20\", \"2026-12-20\")")
    eta = None
    try:
        eta = viscosity_relaxation(os.path.join(case, "system",
                                                "fvSolution"))
    except (OSError, FoamDictError, AttributeError, TypeError, ValueError):
        pass
    needed = hopper_eta_relaxation(geo.hopper["angle"])
    if eta is not None and eta > needed:
        lines.append("grain viscosity relaxation %g between outer "
                     "iterations on a %g-degree conical hopper: its lagged "
                     "viscosity then circles instead of converging, and "
                     "the flow rate follows the loop (30 degrees, 16 "
                     "cells, step 0.025: Q_hat 123.4 not relaxed with 8 "
                     "iterations, 167.4 with 0.5 and 16, 205.9 with 0.3 "
                     "and 32; below %g degrees 0.3 still circles: 15 "
                     "degrees 210.5 with 0.3, 255.0 with 0.2); set "
                     "'fields { nu1 %g; }' in fvSolution's "
                     "relaxationFactors (docs/numerics.md \"2026-12-21\")"
                     % (eta, geo.hopper["angle"], HOPPER_STEEP_ANGLE,
                        needed))
    try:
        own = presets.case_numerics(case)
    except (OSError, FoamDictError):
        own = {}
    pimple = own.get("fvSolution", {}).get("PIMPLE", {})
    transpose = own.get("fvSchemes", {}).get("viscousTranspose", {})
    outer = pimple.get("nOuterCorrectors", 1)
    if own and outer < HOPPER_OUTER_ITERATIONS:
        lines.append("%s outer iterations per step on a conical hopper: "
                     "with the viscosity relaxed by 0.3, 32 give Q_hat "
                     "205.9 and 64 give 206.3 (30 degrees, 16 cells); set "
                     "'nOuterCorrectors %d;' in fvSolution's PIMPLE"
                     % (outer, HOPPER_OUTER_ITERATIONS))
    if own and (transpose.get("wallTraction") != "zero"
                or pimple.get("ddtFluxCorrection") != "full"):
        lines.append("a conical hopper without its numerics (viscousTranspose "
                     "wallTraction %s, PIMPLE ddtFluxCorrection %s): include "
                     "$SILOFOAM_DIR/etc/caseDicts/conicalHopper/fvSchemes "
                     "and .../fvSolution after the preset (the "
                     "conicalHopper tutorial does; docs/numerics.md \"The "
                     "conical hopper\")" % (transpose.get("wallTraction"),
                                            pimple.get("ddtFluxCorrection")))
    cells = (geo.graded or {}).get("orificeCells")
    if cells is not None and cells < HOPPER_SMOOTHING_CELLS:
        lines.append("%d cells across the orifice of a conical hopper: "
                     "there the face flux's pressure smoothing chooses "
                     "between a flowing and a blocked, creeping orifice "
                     "(45 degrees, 16 cells, step 0.025, converged loops: "
                     "Q_hat 135.9 with the full flux correction, 101.1 "
                     "without it, 25.1 with U's relaxation factor 0.5); from "
                     "%d cells the corrections differ by a few per cent "
                     "(docs/numerics.md \"2026-12-20\")"
                     % (cells, HOPPER_SMOOTHING_CELLS))
    lines.append("conical hopper flow rates are not converged: with the "
                 "viscosity relaxed (0.3; 0.2 below 30 degrees) between 32 "
                 "outer iterations and the full flux correction, the "
                 "45-degree hopper (harmonic cap) gives Q_hat 211.5 and "
                 "221.7 with 32 and 48 cells across the orifice (+4.8 %), "
                 "the 60-degree one 195.6 and 209.3 (+7.0 %), the 30-degree "
                 "one 227.8 and 232.7 with 64 iterations (+2.1 %); "
                 "with 16 cells the 45- and 60-degree ones sit on other "
                 "branches (136.1, 21.4), and a 15-degree hopper's loop "
                 "converges with 16 cells only; compare cases at one mesh "
                 "and one time step only (docs/numerics.md \"2026-12-21\", "
                 "docs/hopper-table.md)")
    return lines


USAGE = """usage: python3 -m silofoam.silomesh CASE [--mesh]
                [--max-cells N] [--min-cell-size DX]
  --mesh: also run the mesh utilities (blockMesh, or gmsh, gmshToFoam,
          extrudeMesh and patchtypes for a hopper)
  --max-cells N, --min-cell-size DX: the mesh guard's limits (default
          %g cells and %g d; siloDict's maxCells and minCellSize)""" % (
    MAX_CELLS, MIN_CELL_SIZE)


def _parse_args(argv):
    """(case, mesh, (max_cells, min_cell_size)), or None for a bad line."""
    args, mesh, limits = [], False, {"--max-cells": None,
                                     "--min-cell-size": None}
    it = iter(argv)
    for a in it:
        if a == "--mesh":
            mesh = True
        elif a in limits:
            value = next(it, None)
            try:
                limits[a] = float(value)
            except (TypeError, ValueError):
                print("silomesh: ERROR: %s needs a number, not %r"
                      % (a, value), file=sys.stderr)
                return None
        else:
            args.append(a)
    if len(args) != 1:
        return None
    return args[0], mesh, (limits["--max-cells"], limits["--min-cell-size"])


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    parsed = _parse_args(argv)
    if parsed is None:
        print(USAGE, file=sys.stderr)
        return 2
    case, mesh, limits = parsed
    try:
        geo = write_mesh_dicts(case, limits)
    except GeometryError as err:
        print("silomesh: ERROR: %s" % err, file=sys.stderr)
        return 1
    print("silomesh: preset %s; %s"
          % (geo.label, geo.summary()))
    print("silomesh: mesh it with: %s"
          % "; ".join(cmd for _, cmd in geo.mesh_commands()))
    if geo.hopper is not None:
        for line in hopper_warnings(case, geo):
            print("silomesh: WARNING: " + line)
    if mesh:
        return run_mesh_commands(case, geo)
    return 0


if __name__ == "__main__":
    sys.exit(main())
