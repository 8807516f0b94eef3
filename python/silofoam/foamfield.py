# SPDX-License-Identifier: GPL-3.0-or-later
"""Read ascii OpenFOAM fields and the mesh addressing they need.

* ``read_internal_scalar`` / ``read_internal_vector``: cell values of a
  volField (uniform or list);
* ``read_patches``: name -> (startFace, nFaces) from polyMesh/boundary;
* ``read_owner``: the owner cell of every face (polyMesh/owner);
* ``read_patch_values``: a field's values on one patch: its ``value``
  entry where the patch writes one, else (zeroGradient and the like) the
  values of the cells next to the patch (noSlip: zero);

The files must be ascii (``foamFormatConvert`` converts a binary case).
"""

import os
import re

import numpy as np

__all__ = ["read_internal_scalar", "read_internal_vector", "read_patches",
           "read_owner", "read_patch_values"]


def read_internal_scalar(path):
    """Cell values of an ascii volScalarField (length 1 if uniform)."""
    return _read_internal(path, vector=False)


def read_internal_vector(path):
    """Cell values of an ascii volVectorField, shape (n, 3)."""
    return _read_internal(path, vector=True)


def _parse_values(rest, vector):
    """The values of 'uniform X;' or 'nonuniform List<T> N (...)' at the
    start of rest."""
    rest = rest.lstrip()
    if rest.startswith("uniform"):
        val = rest[len("uniform"):].split(";")[0].strip()
        if vector:
            return np.array([[float(x) for x in val.strip("()").split()]])
        return np.array([float(val)])
    # nonuniform List<...> N{value}: N equal values, written compactly
    m = re.match(r"nonuniform\s+List<\w+>\s+(\d+)\s*\{([^}]*)\}", rest)
    if m:
        n, val = int(m.group(1)), m.group(2).strip()
        if vector:
            return np.tile([float(x) for x in val.strip("()").split()],
                           (n, 1))
        return np.full(n, float(val))
    # nonuniform List<...> N ( ... ), on one line or many
    j = rest.index("(")
    end = rest.index(";", j)
    k = rest.rfind(")", j, end)         # the list's closing bracket
    body = rest[j + 1:k]
    if vector:
        return np.array([[float(x) for x in r.split()]
                         for r in re.findall(r"\(([^()]*)\)", body)])
    return np.array([float(x) for x in body.split()])


def _read_internal(path, vector):
    with open(path) as f:
        text = f.read()
    i = text.index("internalField")
    return _parse_values(text[i + len("internalField"):], vector)


def _strip_header(text):
    """The text after the FoamFile header dictionary."""
    i = text.find("FoamFile")
    if i < 0:
        return text
    return text[text.index("}", i) + 1:]


def read_patches(case):
    """name -> (startFace, nFaces) of constant/polyMesh/boundary."""
    path = os.path.join(case, "constant", "polyMesh", "boundary")
    with open(path) as f:
        text = _strip_header(f.read())
    out = {}
    for m in re.finditer(r"(\w+)\s*\{([^{}]*)\}", text):
        body = m.group(2)
        n = re.search(r"nFaces\s+(\d+);", body)
        s = re.search(r"startFace\s+(\d+);", body)
        if n and s:
            out[m.group(1)] = (int(s.group(1)), int(n.group(1)))
    return out


def read_owner(case):
    """Owner cell of every face, constant/polyMesh/owner."""
    path = os.path.join(case, "constant", "polyMesh", "owner")
    with open(path) as f:
        text = _strip_header(f.read())
    j = text.index("(")
    k = text.rindex(")")
    return np.array(text[j + 1:k].split(), dtype=int)


def _patch_block(text, patch):
    """The text inside ``patch { ... }`` of the field's boundaryField, or
    None if the field names no such patch."""
    i = text.index("boundaryField")
    m = re.search(r"\n\s*%s\s*\n\s*\{" % re.escape(patch), text[i:])
    if not m:
        return None
    start = i + m.end()
    depth, k = 1, start
    while depth:
        c = text[k]
        depth += (c == "{") - (c == "}")
        k += 1
    return text[start:k - 1]


def read_patch_values(path, patch, face_cells, vector=False):
    """Values of the field in file ``path`` on ``patch``: its ``value``
    entry, zero on a noSlip patch (which writes none), or the cells next
    to it (``face_cells``) if it has none."""
    with open(path) as f:
        text = f.read()
    block = _patch_block(text, patch)
    if block is not None:
        v = re.search(r"(?m)^\s*value\s", block)
        if v:
            vals = _parse_values(block[v.end():], vector)
            if len(vals) == 1 and len(face_cells) != 1:
                vals = np.repeat(vals, len(face_cells), axis=0)
            return vals
        if re.search(r"(?m)^\s*type\s+noSlip\s*;", block):
            return np.zeros((len(face_cells), 3) if vector
                            else len(face_cells))
    internal = _read_internal(path, vector)
    if len(internal) == 1:
        return np.repeat(internal, len(face_cells), axis=0)
    return internal[face_cells]
