# SPDX-License-Identifier: GPL-3.0-or-later
"""Set patch types in constant/polyMesh/boundary after a mesh conversion.

    python3 -m silofoam.patchtypes CASE frontAndBack=empty walls=wall

gmshToFoam makes every physical surface a plain patch; a 2-D case needs
its front and back 'empty' and its walls 'wall'.  A name that is not a
patch of the mesh is an error.
"""

import os
import re
import sys


def set_types(case, types):
    path = os.path.join(case, "constant", "polyMesh", "boundary")
    with open(path) as f:
        text = f.read()
    for name, ptype in types.items():
        pat = re.compile(r"(\n\s*%s\s*\n\s*\{)(.*?)(\})" % re.escape(name),
                         re.S)
        m = pat.search(text)
        if not m:
            raise KeyError("no patch '%s' in %s" % (name, path))
        body = re.sub(r"(\btype\s+)\w+;", r"\g<1>%s;" % ptype, m.group(2))
        body = re.sub(r"(\bphysicalType\s+)\w+;", r"\g<1>%s;" % ptype, body)
        body = re.sub(r"\n\s*inGroups[^;]*;", "", body)
        text = text[:m.start(2)] + body + text[m.end(2):]
    with open(path, "w") as f:
        f.write(text)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) < 2 or any("=" not in a for a in argv[1:]):
        print("usage: python3 -m silofoam.patchtypes CASE name=type ...",
              file=sys.stderr)
        return 2
    try:
        set_types(argv[0], dict(a.split("=", 1) for a in argv[1:]))
    except (KeyError, OSError) as err:
        print("patchtypes: ERROR: %s" % err, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
