# SPDX-License-Identifier: GPL-3.0-or-later
"""Change a silo case's numerics: its preset, or one entry.

The one writer of a case's numerical entries (the sweeps, the tests and
the benchmarks use it):

* ``set_preset(case, name)``: siloDict's ``preset`` (the mesh) and the
  three ``#include`` lines of controlDict, fvSolution and fvSchemes (the
  numerics, silofoam.presets) together; ``set_numerics`` the includes
  alone and ``set_scheme`` a scheme's, for an explicit mesh;
* ``set_entries(case, file, entries)``: entries replaced where the
  case's ``system/<file>`` gives them on a line of their own, the others
  appended after everything else, so that they win over the preset's
  (OpenFOAM's default input mode merges a sub-dictionary given again and
  replaces any other entry given again).

Run as ``python3 -m silofoam.case CASE --preset NAME`` to switch a case,
``--scheme SCHEME`` to give an explicit mesh a scheme's numerics, or
``--set FILE KEY[/KEY...] VALUE`` to set one entry
(``--set fvSolution PIMPLE/nOuterCorrectors 16``).
"""

import os
import re
import sys

from . import presets
from .foamdict import FoamDictError, parse, read

__all__ = ["set_preset", "set_numerics", "set_scheme", "set_conical_hopper",
           "set_entries", "replace_entry", "format_entries"]

#: the comment above each block set_entries appends
MARK = "// set by silofoam.case"
#: a conical hopper's numerics (set_conical_hopper)
HOPPER_INCLUDE = '#include "$SILOFOAM_DIR/etc/caseDicts/conicalHopper/%s"'


def _write(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


#: The numerics of an explicit mesh (siloDict cellsAcross or the graded
#: entries) by scheme: the preset whose files it includes
SCHEME_PRESETS = {"viscousLimit": "standard", "converged": "converged8",
                  "courant": "fast"}
#: maxCo (and maxAlphaCo) of the courant scheme on a uniform mesh: at 0.5
#: the 192-cell silo stops with grains in a top corner (docs/numerics.md
#: "2026-12-19")
UNIFORM_COURANT_MAXCO = 0.25


def set_preset(case, name):
    """Switch the case to preset <name>: siloDict's 'preset' line (where
    it has one) and the preset #include of each of the three
    dictionaries (each must have one)."""
    _check_name(name)
    edits = []
    silo = os.path.join(case, "system", "siloDict")
    if os.path.exists(silo):
        with open(silo) as f:
            text = f.read()
        text, n = re.subn(r"(?m)^(\s*preset\s+)[A-Za-z0-9_]+(\s*;)",
                          r"\g<1>%s\g<2>" % name, text, count=1)
        if n:
            edits.append((silo, text))
    for path, text in edits + _numerics_edits(case, name):
        _write(path, text)


def set_numerics(case, name):
    """Include preset <name>'s numerics (its three dictionaries) and
    leave the siloDict alone: for an explicit mesh."""
    _check_name(name)
    for path, text in _numerics_edits(case, name):
        _write(path, text)


def set_scheme(case, scheme, uniform=None):
    """An explicit mesh's numerics by scheme (SCHEME_PRESETS), with
    UNIFORM_COURANT_MAXCO for the courant scheme on a uniform mesh
    (uniform None: the siloDict's mesh is uniform if it has cellsAcross)."""
    if uniform is None:
        uniform = "cellsAcross" in read(os.path.join(case, "system",
                                                     "siloDict"))
    if scheme not in SCHEME_PRESETS:
        raise presets.PresetError("scheme '%s'; allowed: %s"
                                  % (scheme, ", ".join(SCHEME_PRESETS)))
    set_numerics(case, SCHEME_PRESETS[scheme])
    if scheme == "courant" and uniform:
        set_entries(case, "controlDict",
                    {"maxCo": UNIFORM_COURANT_MAXCO,
                     "maxAlphaCo": UNIFORM_COURANT_MAXCO})


def set_conical_hopper(case):
    """Include what a conical hopper changes in a preset's numerics
    (etc/caseDicts/conicalHopper: the zero wall traction and the full
    flux correction) at the end of fvSolution and fvSchemes, for a
    hopper made from a case without them."""
    for file in ("fvSolution", "fvSchemes"):
        path = os.path.join(case, "system", file)
        with open(path) as f:
            text = f.read()
        if "/conicalHopper/%s\"" % file in text:
            continue
        _write(path, text.rstrip("\n") + "\n\n%s\n%s\n" % (
            MARK, HOPPER_INCLUDE % file))


def _check_name(name):
    if name not in presets.names():
        raise presets.PresetError("preset '%s'; allowed: %s"
                                  % (name, ", ".join(presets.names())))


def _numerics_edits(case, name):
    edits = []
    for file in presets.FILES:
        path = os.path.join(case, "system", file)
        with open(path) as f:
            text = f.read()
        text, n = re.subn(r'(#include\s+"[^"]*/presets/)[^/"]+(/%s")' % file,
                          r"\g<1>%s\g<2>" % name, text)
        if not n:
            raise presets.PresetError(
                "%s includes no preset: write %s at its top" % (
                    path, presets.include_line(name, file)))
        edits.append((path, text))
    return edits


def format_entries(entries, indent=0):
    """OpenFOAM text of a {key: value or {key: ...}} mapping."""
    pad = " " * indent
    out = ""
    for k, v in entries.items():
        if isinstance(v, dict):
            out += "%s%s\n%s{\n%s%s}\n" % (pad, k, pad,
                                           format_entries(v, indent + 4), pad)
        else:
            if isinstance(v, bool):
                v = "yes" if v else "no"
            elif isinstance(v, (list, tuple)):
                v = " ".join(str(x) for x in v)
            out += "%s%-19s %s;\n" % (pad, k, v)
    return out


def set_entries(case, file, entries):
    """Set entries ({key: value or {key: ...}}) in system/<file>: a
    top-level entry the file gives once on a line of its own is replaced
    there; the others are appended after its includes and its own entries,
    so that they win.  Nothing is written if the result does not read
    (FoamDictError)."""
    path = os.path.join(case, "system", file)
    with open(path) as f:
        text = f.read()
    rest = {}
    for k, v in entries.items():
        # a top-level entry the file gives once, on a line of its own, is
        # replaced where it stands
        line = format_entries({k: v}).rstrip("\n")
        pattern = r"(?m)^%s\s+[^;{}\n]*;" % re.escape(k)
        if not isinstance(v, dict) and len(re.findall(pattern, text)) == 1:
            text = re.sub(pattern, lambda m: line, text)
        else:
            rest[k] = v
    if rest:
        if not text.endswith("\n"):
            text += "\n"
        text += "\n%s\n%s" % (MARK, format_entries(rest))
    parse(text, base=os.path.dirname(os.path.abspath(path)))
    _write(path, text)


def replace_entry(case, file, key, value):
    """Replace the top-level entry key of system/<file> as a whole
    (OpenFOAM's '#remove key', then the new entry, at the end): where
    set_entries would merge a sub-dictionary, e.g. viscousTranspose
    { type none; } in place of the preset's model."""
    path = os.path.join(case, "system", file)
    with open(path) as f:
        text = f.read()
    if not text.endswith("\n"):
        text += "\n"
    text += "\n%s\n#remove %s\n%s" % (MARK, key, format_entries({key: value}))
    parse(text, base=os.path.dirname(os.path.abspath(path)))
    _write(path, text)


def _nested(keys, value):
    d = value
    for k in reversed(keys.split("/")):
        d = {k: d}
    return d


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    usage = ("usage: python3 -m silofoam.case CASE --preset NAME\n"
             "       python3 -m silofoam.case CASE --scheme SCHEME\n"
             "       python3 -m silofoam.case CASE --set FILE KEY[/KEY...] "
             "VALUE")
    try:
        if len(argv) == 3 and argv[1] == "--preset":
            set_preset(argv[0], argv[2])
        elif len(argv) == 3 and argv[1] == "--scheme":
            set_scheme(argv[0], argv[2])
        elif len(argv) == 5 and argv[1] == "--set":
            if argv[2] not in ("controlDict", "fvSolution", "fvSchemes"):
                print("silofoam.case: ERROR: --set %s: allowed: controlDict, "
                      "fvSolution, fvSchemes" % argv[2], file=sys.stderr)
                return 2
            set_entries(argv[0], argv[2], _nested(argv[3], argv[4]))
        else:
            print(usage, file=sys.stderr)
            return 2
    except (OSError, FoamDictError, presets.PresetError) as err:
        print("silofoam.case: ERROR: %s" % err, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
