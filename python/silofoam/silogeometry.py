# SPDX-License-Identifier: GPL-3.0-or-later
"""The silo's geometry and mesh resolution: a checked value object.

SiloGeometry holds a silo read from ``system/siloDict``
(silofoam.silodict.read_silo_dict): its size, its orifices, its cells
and faces; silofoam.meshwriters turns it into mesh dictionaries, and
the post-processing tools read it.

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
"""

import math

__all__ = ["GeometryError", "MeshLimits", "SiloGeometry", "WEDGE_ANGLE",
           "GRADED_KEYS", "MAX_CELLS", "MIN_CELL_SIZE"]

#: The mesh guard: silomesh refuses, before it writes or builds anything
#: at scale, a mesh of more than MAX_CELLS cells or with a cell smaller
#: than MIN_CELL_SIZE d (a typo such as 'orificeCells 10000000;' would
#: otherwise have blockMesh fill the machine's memory).  siloDict's
#: maxCells and minCellSize, or silomesh's --max-cells and
#: --min-cell-size, move the limits.
MAX_CELLS = 2e6
MIN_CELL_SIZE = 0.01

#: Opening angle of the axisymmetric wedge (degrees)
WEDGE_ANGLE = 5.0
GEOMETRIES = ("planar", "axisymmetric")
#: Allowed hopper half-angles (degrees from the axis)
HOPPER_ANGLES = (5.0, 60.0)
#: How a conical hopper is meshed (conemesh.py, or gmsh from HOPPER_GEO)
HOPPER_MESHES = ("structured", "gmsh")


#: The entries of an explicit graded mesh
GRADED_KEYS = ("orificeCells", "bulkCellSize", "refinementMargin",
               "expansionRatio")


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

    def vertices(self, xs, ys):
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

    def cone_cells(self):
        """Cells across the orifice radius of a structured hopper."""
        return _whole(self.w / 2 / self.dxOrifice, self.source + ": orifice "
                      "radius/dx_o = %g is not a whole number of cells")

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
