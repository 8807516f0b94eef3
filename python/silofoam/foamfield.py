"""Read the internal field of an ascii OpenFOAM volField (uniform or list)."""

import re

import numpy as np

__all__ = ["read_internal_scalar", "read_internal_vector"]


def read_internal_scalar(path):
    """Cell values of an ascii volScalarField (length 1 if uniform)."""
    return _read_internal(path, vector=False)


def read_internal_vector(path):
    """Cell values of an ascii volVectorField, shape (n, 3)."""
    return _read_internal(path, vector=True)


def _read_internal(path, vector):
    with open(path) as f:
        text = f.read()
    i = text.index("internalField")
    rest = text[i + len("internalField"):].lstrip()
    if rest.startswith("uniform"):
        val = rest[len("uniform"):].split(";")[0].strip()
        if vector:
            return np.array([[float(x) for x in val.strip("()").split()]])
        return np.array([float(val)])
    # nonuniform List<...> N ( ... ), on one line or many
    j = rest.index("(")
    end = rest.index(";", j)
    k = rest.rfind(")", j, end)         # the list's closing bracket
    body = rest[j + 1:k]
    if vector:
        return np.array([[float(x) for x in r.split()]
                         for r in re.findall(r"\(([^()]*)\)", body)])
    return np.array([float(x) for x in body.split()])
