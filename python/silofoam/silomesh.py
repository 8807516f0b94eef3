# SPDX-License-Identifier: GPL-3.0-or-later
"""Mesh a silo case from ``system/siloDict``: the mesh dictionaries and
setFieldsDict.

The geometry and its conventions: silofoam.silogeometry; the siloDict's
entries: silofoam.silodict; the files: silofoam.meshwriters.

A preset fixes the mesh (silodict.PRESETS) and the numerics: the time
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

import os
import sys

from . import meshwriters, presets
from .foamdict import FoamDictError
from .hopperadvice import hopper_warnings
from .silodict import read_silo_dict
from .silogeometry import GeometryError, MAX_CELLS, MIN_CELL_SIZE

__all__ = ["write_mesh_dicts", "run_mesh_commands", "main"]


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
    files = [("setFieldsDict", meshwriters.set_fields_dict(geo))] \
        + meshwriters.mesh_files(geo)
    for name, text in files:
        with open(os.path.join(case, "system", name), "w") as f:
            f.write(text)
    return geo


def run_mesh_commands(case, geo):
    """Run geo's mesh utilities in the case, each logged to
    log.<utility>; the first that fails stops (returns its exit code)."""
    import subprocess
    for name, cmd in meshwriters.mesh_commands(geo):
        with open(os.path.join(case, "log." + name), "w") as log:
            rc = subprocess.call(cmd, shell=True, cwd=case, stdout=log,
                                 stderr=subprocess.STDOUT)
        if rc:
            print("silomesh: ERROR: %s failed (exit %d); see %s"
                  % (cmd, rc, os.path.join(case, "log." + name)),
                  file=sys.stderr)
            return rc
    return 0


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
          % "; ".join(cmd for _, cmd in meshwriters.mesh_commands(geo)))
    if geo.hopper is not None:
        for line in hopper_warnings(case, geo):
            print("silomesh: WARNING: " + line)
    if mesh:
        return run_mesh_commands(case, geo)
    return 0


if __name__ == "__main__":
    sys.exit(main())
