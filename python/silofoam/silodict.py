# SPDX-License-Identifier: GPL-3.0-or-later
"""The siloDict schema: its entries, the presets' meshes, and the reader.

``read_silo_dict(case)`` checks ``system/siloDict`` (every entry known,
the mandatory ones given, one resolution, the mesh guard) and returns
its SiloGeometry; ``geometry_factor`` and ``require_planar`` tell the
post-processing tools which geometry a case has.  The numerics of a
preset are not here: silofoam.presets."""

import math
import os

from .foamdict import FoamDictError, read
from .silogeometry import (GRADED_KEYS, GeometryError, MAX_CELLS,
                           MIN_CELL_SIZE, MeshLimits, SiloGeometry,
                           WEDGE_ANGLE)

__all__ = ["KEYS", "PRESETS", "GRADED_PRESET", "GeometryError",
           "read_silo_dict", "resolution", "mesh_limits",
           "geometry_factor", "require_planar"]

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
