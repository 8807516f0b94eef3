# SPDX-License-Identifier: GPL-3.0-or-later
"""The conical hopper's structured (r, y) half-section, for gmshToFoam.

silomesh's ``hopperMesh structured`` (the default for hoppers) writes
``system/hopper.msh`` from ``cone_grid``; gmshToFoam reads it and
extrudeMesh rotates its front into the wedge, as for the gmsh route.

The grid (docs/numerics.md "The conical hopper", 2026-12-20):

* n cells across the orifice radius R_o, the orifice edge on a face;
* in the cone, point rows on circular arcs about the cone's apex
  (0, -R_o/tan(theta)) at radii rho_k = rho_0 q^k, rho_0 = R_o/sin(theta),
  their points at the angles psi = i theta/n from the axis: the cells are
  spherical-grid cells, orthogonal, square for q = 1 + theta/n, and
  their size grows with the distance from the apex (as the cone's
  radius);
* the lowest rows blend from the flat orifice row (y = 0) to the arcs
  (a smooth step over n/3 rows at the axis, one row at the cone wall),
  so the lowest cells are about the orifice's R_o/n squares and the
  lip cell's unavoidable skew (its corner is 180 - theta degrees) is
  shared between its row and column faces;
* above the cone, n columns up the cylinder: the rows relax linearly
  from the cone's top arc to the flat top at siloHeight, the columns from
  the arc's radii to the uniform R i/n.

Every row ends on the cone wall or the side wall, so the mesh's outline
is the exact hopper.  Lengths in d; x is the radius, z the unit depth
gmshToFoam needs (extrudeMesh replaces it).
"""

import math

__all__ = ["cone_grid", "hopper_msh"]


def _smoothstep(t):
    t = min(1.0, max(0.0, t))
    return t * t * (3.0 - 2.0 * t)


def cone_grid(Ro, R, H, angle, n):
    """Rows of (r, y) points from the orifice (y = 0) to the top (y = H),
    each n + 1 points from the axis to the wall: (rows, cone layers)."""
    if not (0 < Ro < R and n >= 1 and 0 < angle < 90):
        raise ValueError("cone_grid: need 0 < Ro < R, n >= 1 and "
                         "0 < angle < 90 degrees (Ro %g, R %g, n %d, "
                         "angle %g)" % (Ro, R, n, angle))
    th = math.radians(angle)
    rho0 = Ro / math.sin(th)
    m = max(1, int(round(math.log(R / Ro) / math.log(1 + th / n))))
    q = (R / Ro) ** (1.0 / m)
    y_apex = -Ro / math.tan(th)
    cone = (R - Ro) / math.tan(th)
    if cone >= H:
        raise ValueError("cone_grid: the cone (%g d) is not below the top "
                         "(%g d)" % (cone, H))
    def ramp(i):
        # rows from the flat orifice row to the arcs: over n/3 rows at
        # the axis, one at the wall (the lip cell's non-orthogonality
        # shared between its row and column faces)
        return 1.0 + (n / 3.0 - 1.0) * (1.0 - i / float(n))

    rows = []
    for k in range(m + 1):
        rho = rho0 * q ** k
        r_wall, y = rho * math.sin(th), (rho - rho0) * math.cos(th)
        row = []
        for i in range(n + 1):
            s = _smoothstep(k / ramp(i))
            flat = (r_wall * i / n, y)
            psi = th * i / n
            arc = (rho * math.sin(psi), y_apex + rho * math.cos(psi))
            row.append((flat[0] + s * (arc[0] - flat[0]),
                        flat[1] + s * (arc[1] - flat[1])))
        row[-1] = (r_wall, y)               # exactly on the cone wall
        rows.append(row)
    rows[-1][-1] = (R, cone)
    top = rows[-1]
    nc = max(1, int(round((H - cone) / (R / n))))
    for j in range(1, nc + 1):
        t = j / float(nc)
        y_flat = cone + (H - cone) * t
        rows.append([(r0 + t * (R * i / n - r0), y_flat + (1 - t) * (y0 - cone))
                     for i, (r0, y0) in enumerate(top)])
    return rows, m


#: msh2 physical groups: (dimension, tag, name)
_GROUPS = [(2, 1, "front"), (2, 2, "back"), (2, 3, "outlet"),
           (2, 4, "walls"), (2, 5, "atmosphere"), (2, 6, "axis"),
           (3, 7, "section")]


def hopper_msh(rows, header):
    """gmsh msh2 text of the rows extruded one unit in z: hexahedra and
    the boundary quadrilaterals of the patches in _GROUPS."""
    n = len(rows[0]) - 1
    nj = len(rows)

    def node(i, j, k):
        return 1 + 2 * (j * (n + 1) + i) + k

    out = [header, "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n",
           "%d\n" % len(_GROUPS)]
    out += ['%d %d "%s"\n' % g for g in _GROUPS]
    out.append("$EndPhysicalNames\n$Nodes\n%d\n" % (2 * nj * (n + 1)))
    for j, row in enumerate(rows):
        for i, (r, y) in enumerate(row):
            for k in (0, 1):
                out.append("%d %.12g %.12g %d\n" % (node(i, j, k), r, y, k))
    out.append("$EndNodes\n")
    elements = []

    def quad(tag, a, b, c, d):
        elements.append((3, tag, (a, b, c, d)))

    for j in range(nj - 1):
        for i in range(n):
            elements.append((5, 7, tuple(
                node(i + di, j + dj, k) for k in (0, 1)
                for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)))))
            quad(1, node(i, j, 0), node(i, j + 1, 0), node(i + 1, j + 1, 0),
                 node(i + 1, j, 0))
            quad(2, node(i, j, 1), node(i + 1, j, 1), node(i + 1, j + 1, 1),
                 node(i, j + 1, 1))
        quad(4, node(n, j, 0), node(n, j + 1, 0), node(n, j + 1, 1),
             node(n, j, 1))
        quad(6, node(0, j, 0), node(0, j, 1), node(0, j + 1, 1),
             node(0, j + 1, 0))
    for i in range(n):
        quad(3, node(i, 0, 0), node(i + 1, 0, 0), node(i + 1, 0, 1),
             node(i, 0, 1))
        quad(5, node(i, nj - 1, 0), node(i, nj - 1, 1),
             node(i + 1, nj - 1, 1), node(i + 1, nj - 1, 0))
    out.append("$Elements\n%d\n" % len(elements))
    for e, (etype, tag, nodes) in enumerate(elements, 1):
        out.append("%d %d 2 %d %d %s\n" % (e, etype, tag, tag,
                                           " ".join(map(str, nodes))))
    out.append("$EndElements\n")
    return "".join(out)
