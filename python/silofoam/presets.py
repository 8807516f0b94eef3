# SPDX-License-Identifier: GPL-3.0-or-later
"""The numerics presets: plain dictionaries a case includes.

A preset's numerics live in ``etc/caseDicts/presets/<name>/``: its
``controlDict`` (maxCo, maxAlphaCo, maxDeltaT, maxViscousNo), its
``fvSolution`` (PIMPLE and, for the courant scheme, the momentum
solvers) and its ``fvSchemes`` (the face viscosity ``interpolate(muEff)``
and the ``viscousTranspose`` model).  The preset files include their
scheme's, ``etc/caseDicts/schemes/<scheme>/``.  A case includes each
file at the top of its own dictionary of the same name, so that an entry
the case gives below wins::

    #include "$SILOFOAM_DIR/etc/caseDicts/presets/fast/fvSolution"

The preset's mesh is ``system/siloDict``'s ``preset`` entry
(silofoam.silodict).  A case whose siloDict names a preset must include
that preset's three files; ``check`` says which line to change.  This
module reads; silofoam.case writes.
"""

import os
import re

from .foamdict import FoamDictError, read, strip_comments

__all__ = ["CASE_DICTS", "FILES", "PresetError", "names", "path",
           "include_line", "included", "check", "numerics", "case_numerics",
           "scheme", "changed", "face_viscosity"]

#: etc/caseDicts of the tree this package belongs to
CASE_DICTS = os.path.normpath(os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc",
    "caseDicts"))
#: the case dictionaries a preset has a part of
FILES = ("controlDict", "fvSolution", "fvSchemes")
_INCLUDE = re.compile(r'#include\s+"([^"]*)"')
_PRESET = re.compile(r"(?:^|/)presets/([^/]+)/([^/]+)$")


class PresetError(ValueError):
    """A case whose included preset is missing, unknown or not its
    siloDict's."""


def names():
    """The presets there are (the folders of etc/caseDicts/presets)."""
    root = os.path.join(CASE_DICTS, "presets")
    return tuple(sorted(n for n in os.listdir(root)
                        if os.path.isdir(os.path.join(root, n))))


def path(name, file):
    """etc/caseDicts/presets/<name>/<file>."""
    return os.path.join(CASE_DICTS, "presets", name, file)


def include_line(name, file):
    """The line a case's <file> includes preset <name> with."""
    return '#include "$SILOFOAM_DIR/etc/caseDicts/presets/%s/%s"' % (
        name, file)


def included(case):
    """{file: the preset name its #include names, or None}, for the case's
    controlDict, fvSolution and fvSchemes."""
    out = {}
    for file in FILES:
        with open(os.path.join(case, "system", file)) as f:
            text = strip_comments(f.read())
        found = [m.group(1) for m in map(_PRESET.search,
                                         _INCLUDE.findall(text))
                 if m and m.group(2) == file]
        if len(set(found)) > 1:
            raise PresetError("system/%s includes the presets %s: include "
                              "one" % (file, " and ".join(found)))
        out[file] = found[0] if found else None
    return out


def check(case, silo_preset):
    """The one preset name the case's three dictionaries include (None if
    they include none).  With the siloDict's preset given, each must
    include it; a file that includes another preset, or none, is an
    error that names the line to write."""
    inc = included(case)
    known = names()
    for file, name in inc.items():
        if name is not None and name not in known:
            raise PresetError("system/%s includes preset '%s'; allowed: %s"
                              % (file, name, ", ".join(known)))
    if silo_preset is not None:
        for file, name in inc.items():
            if name != silo_preset:
                raise PresetError(
                    "system/siloDict has 'preset %s;' but system/%s %s: "
                    "the preset's numerics and its mesh go together; "
                    "write %s at the top of system/%s (or run 'python3 -m "
                    "silofoam.case %s --preset NAME' to switch all four)"
                    % (silo_preset, file,
                       "includes preset '%s'" % name if name
                       else "includes no preset", include_line(
                           silo_preset, file), file, case))
        return silo_preset
    given = set(inc.values()) - {None}
    if len(given) > 1:
        raise PresetError("the case's dictionaries include different "
                          "presets (%s)" % ", ".join(
                              "system/%s: %s" % kv for kv in inc.items()))
    return given.pop() if given else None


def numerics(name):
    """{file: the parsed dictionary} of preset <name>."""
    if name not in names():
        raise PresetError("preset '%s'; allowed: %s"
                          % (name, ", ".join(names())))
    return {file: read(path(name, file)) for file in FILES}


def case_numerics(case):
    """{file: the case's parsed dictionary, includes merged}."""
    return {file: read(os.path.join(case, "system", file)) for file in FILES}


def scheme(name):
    """The scheme folder preset <name>'s fvSolution includes."""
    with open(path(name, "fvSolution")) as f:
        m = re.search(r'#include\s+"\.\./\.\./schemes/([^/]+)/fvSolution"',
                      f.read())
    if not m:
        raise PresetError("%s includes no scheme" % path(name, "fvSolution"))
    return m.group(1)


def flatten(d, prefix=()):
    """[(path tuple, value)] of a parsed dictionary's leaves."""
    out = []
    for k, v in d.items():
        if isinstance(v, dict):
            out += flatten(v, prefix + (k,))
        else:
            out.append((prefix + (k,), v))
    return out


def lookup(d, keys):
    """d[k0][k1]... or None."""
    for k in keys:
        if not isinstance(d, dict) or k not in d:
            return None
        d = d[k]
    return d


def changed(case, name):
    """[(file, path, the case's value, the preset's)] of each preset entry
    the case overrides; empty when it runs the preset as it is."""
    try:
        own = case_numerics(case)
    except (OSError, FoamDictError) as err:
        raise PresetError(str(err)) from None
    out = []
    for file, d in numerics(name).items():
        for keys, value in flatten(d):
            got = lookup(own[file], keys)
            if not _same(got, value):
                out.append((file, "/".join(keys), got, value))
    return out


def _same(a, b):
    if isinstance(a, list) or isinstance(b, list):
        return str(a) == str(b)
    try:
        return float(a) == float(b)
    except (TypeError, ValueError):
        return str(a) == str(b)


def face_viscosity(name):
    """Preset <name>'s fvSchemes interpolate(muEff), as one string."""
    v = numerics(name)["fvSchemes"]["interpolationSchemes"][
        "interpolate(muEff)"]
    return " ".join(str(x) for x in v) if isinstance(v, list) else str(v)
