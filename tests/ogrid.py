# SPDX-License-Identifier: GPL-3.0-or-later
"""A quarter cylinder on an O-grid, for checks of the axisymmetric wedge
against a 3-D mesh with an axis (tests/verification/test_wedge_sector.py).

The quarter x >= 0, z >= 0 about the y axis: a square core of side
core*R_o (k x k cells), a ring from the core to the orifice circle r = R_o
(m1 radial cells) and a ring from there to the wall r = R (m2), each ring
two blocks of 45 degrees (k cells each in azimuth); NY cells up.  No cell
touches the axis with a collapsed face, unlike the sectors of blockMesh
or extrudeMesh (whose prisms meet on the axis, docs/numerics.md "The
wedge against a 3-D sector").  Patches: outlet (the bottom for r < R_o),
walls (the rest of the bottom and the side), atmosphere (the top) and
the two symmetry planes symmetryX (x = 0) and symmetryZ (z = 0).  The
full cylinder's rates are 4 times the quarter's.
"""

import math

__all__ = ["quarter_block_mesh"]


def quarter_block_mesh(R, Ro, H, dx, core=0.55):
    """(blockMeshDict text, (k, m1, m2, ny)) of the quarter cylinder with
    cells of about dx: k per 45 degrees (the mean of the arcs at R_o and
    R), m1 = (R_o - core R_o)/dx, m2 = (R - R_o)/dx, ny = H/dx."""
    a = core * Ro
    k = max(2, int(round(math.pi * (Ro + R) / 2 / 4 / dx)))
    m1 = max(1, int(round((Ro - a) / dx)))
    m2 = max(1, int(round((R - Ro) / dx)))
    ny = int(round(H / dx))
    c = 1 / math.sqrt(2)
    base = {"P0": (0, 0), "P1": (a, 0), "P2": (a, a), "P3": (0, a),
            "Q1": (Ro, 0), "Q2": (Ro * c, Ro * c), "Q3": (0, Ro),
            "S1": (R, 0), "S2": (R * c, R * c), "S3": (0, R)}
    idx, verts = {}, []
    for lev, y in enumerate((0.0, H)):
        for name, (x, z) in base.items():
            idx[name, lev] = len(verts)
            verts.append("    (%.12g %.12g %.12g)" % (x, y, z))
    # (corners in x-z, cells along corner 0 -> 1, cells along 1 -> 2)
    blocks = {"core": (["P0", "P1", "P2", "P3"], k, k),
              "ring1a": (["P1", "Q1", "Q2", "P2"], m1, k),
              "ring1b": (["P3", "P2", "Q2", "Q3"], k, m1),
              "ring2a": (["Q1", "S1", "S2", "Q2"], m2, k),
              "ring2b": (["Q3", "Q2", "S2", "S3"], k, m2)}
    hexes = []
    for corners, n1, n2 in blocks.values():
        p = [base[v] for v in corners]
        e1 = (p[1][0] - p[0][0], p[1][1] - p[0][1])
        e2 = (p[3][0] - p[0][0], p[3][1] - p[0][1])
        # right-handed with the third direction +y: (e1 x e2).y > 0,
        # (x1, 0, z1) x (x2, 0, z2) has y = z1 x2 - x1 z2
        if e1[1] * e2[0] - e1[0] * e2[1] < 0:
            corners = [corners[0], corners[3], corners[2], corners[1]]
            n1, n2 = n2, n1
        ids = [idx[v, 0] for v in corners] + [idx[v, 1] for v in corners]
        hexes.append("    hex (%s) (%d %d %d) simpleGrading (1 1 1)"
                     % (" ".join(map(str, ids)), n1, n2, ny))
    edges = []
    for lev, y in enumerate((0.0, H)):
        for r, (p0, p1), mid in ((Ro, ("Q1", "Q2"), 22.5),
                                 (Ro, ("Q2", "Q3"), 67.5),
                                 (R, ("S1", "S2"), 22.5),
                                 (R, ("S2", "S3"), 67.5)):
            m = math.radians(mid)
            edges.append("    arc %d %d (%.12g %.12g %.12g)"
                         % (idx[p0, lev], idx[p1, lev], r * math.cos(m), y,
                            r * math.sin(m)))

    def side(v0, v1):
        return "(%d %d %d %d)" % (idx[v0, 0], idx[v1, 0], idx[v1, 1],
                                  idx[v0, 1])

    def cap(block, lev):
        return "(%s)" % " ".join(str(idx[v, lev])
                                 for v in blocks[block][0])

    patches = [
        ("outlet", "patch", [cap(b, 0) for b in ("core", "ring1a",
                                                 "ring1b")]),
        ("walls", "wall", [cap("ring2a", 0), cap("ring2b", 0),
                           side("S1", "S2"), side("S2", "S3")]),
        ("atmosphere", "patch", [cap(b, 1) for b in blocks]),
        ("symmetryZ", "symmetryPlane", [side("P0", "P1"), side("P1", "Q1"),
                                        side("Q1", "S1")]),
        ("symmetryX", "symmetryPlane", [side("P3", "P0"), side("Q3", "P3"),
                                        side("S3", "Q3")]),
    ]
    out = ["FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
           "    class       dictionary;\n    object      blockMeshDict;\n}\n"
           "scale 1;\n\nvertices\n(\n", "\n".join(verts),
           "\n);\n\nblocks\n(\n", "\n".join(hexes), "\n);\n\nedges\n(\n",
           "\n".join(edges), "\n);\n\nboundary\n(\n"]
    for name, ptype, faces in patches:
        out.append("    %s\n    {\n        type %s;\n        faces\n"
                   "        (\n%s\n        );\n    }\n"
                   % (name, ptype, "\n".join("            " + f
                                             for f in faces)))
    out.append(");\n\nmergePatchPairs ();\n")
    return "".join(out), (k, m1, m2, ny)
