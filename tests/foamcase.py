# SPDX-License-Identifier: GPL-3.0-or-later
"""Write small OpenFOAM cases for the tests from Python dictionaries.

A value is written as: dict -> sub-dictionary, list/tuple -> ( ... ),
str -> as is (so "uniform 0" or "(0 -1 0)" pass through), numbers -> repr.
"""

import os
import subprocess

from silofoam.foamfield import read_internal_scalar, read_internal_vector  # noqa: F401

HEADER = """FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    object      %s;
}
"""


def _fmt(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (list, tuple)):
        return "(" + " ".join(_fmt(x) for x in v) + ")"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def _body(d, indent=0):
    pad = " " * indent
    out = []
    for k, v in d.items():
        if isinstance(v, dict):
            out.append("%s%s\n%s{\n%s%s}\n" % (pad, k, pad,
                                             _body(v, indent + 4), pad))
        else:
            out.append("%s%s %s;\n" % (pad, k, _fmt(v)))
    return "".join(out)


def write_dict(path, d, cls="dictionary"):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(HEADER % (cls, os.path.basename(path)))
        f.write(_body(d))


def write_field(path, cls, dims, internal, boundary):
    write_dict(path, {"dimensions": dims, "internalField": internal,
                      "boundaryField": boundary}, cls=cls)


def run(cmd, cwd, log=None, check=True, timeout=1800):
    """Run an OpenFOAM command in cwd; return (returncode, output)."""
    proc = subprocess.run(cmd, cwd=cwd, shell=isinstance(cmd, str),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, timeout=timeout)
    if log:
        with open(os.path.join(cwd, log), "w") as f:
            f.write(proc.stdout)
    if check and proc.returncode != 0:
        raise RuntimeError("%s failed (exit %d) in %s:\n%s"
                           % (cmd, proc.returncode, cwd, proc.stdout[-3000:]))
    return proc.returncode, proc.stdout


def block_box(nx, ny, nz, lx, ly, lz, patches):
    """blockMeshDict for one box block; patches maps name -> (type, faces)
    with faces named among xmin xmax ymin ymax zmin zmax."""
    faces = {"xmin": "(0 4 7 3)", "xmax": "(1 2 6 5)",
             "ymin": "(0 1 5 4)", "ymax": "(3 7 6 2)",
             "zmin": "(0 3 2 1)", "zmax": "(4 5 6 7)"}
    boundary = []
    for name, (ptype, names, extra) in patches.items():
        entry = {"type": ptype}
        entry.update(extra)
        entry["faces"] = "(" + " ".join(faces[n] for n in names) + ")"
        boundary.append((name, entry))
    return {
        "scale": 1,
        "vertices": "((0 0 0) (%g 0 0) (%g %g 0) (0 %g 0) (0 0 %g) (%g 0 %g)"
                    " (%g %g %g) (0 %g %g))"
                    % (lx, lx, ly, ly, lz, lx, lz, lx, ly, lz, ly, lz),
        "blocks": "(hex (0 1 2 3 4 5 6 7) (%d %d %d) simpleGrading (1 1 1))"
                  % (nx, ny, nz),
        "edges": "()",
        "boundary": "(\n" + "".join(
            "    %s\n    {\n%s    }\n" % (n, _body(e, 8))
            for n, e in boundary) + ")",
        "mergePatchPairs": "()",
    }
