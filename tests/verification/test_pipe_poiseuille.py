# SPDX-License-Identifier: GPL-3.0-or-later
"""Hagen-Poiseuille flow in a vertical pipe and in an annulus: the
axisymmetric wedge, and a 3-D sector of the same cells, against the
analytic profiles.

A pipe of radius R (or the annulus r_in < r < R, both walls no-slip),
periodic along its axis y (cyclic bottom and top), full of grains.
Gravity (0 -g 0) is applied as the explicit body force
(bodyForceDirection), and the pressure level is set high (pRefValue), so
mu(I) p/|gammaDot| exceeds etaMax everywhere and the grains are a
Newtonian fluid of viscosity etaMax.  Steady:

    u_y(r) = -(rho g / (4 etaMax)) (R^2 - r^2
             - (R^2 - r_in^2) ln(R/r)/ln(R/r_in))   (no log term: pipe)

Meshes (written here, blockMesh): NR cells across, NY along y, and in
azimuth either the wedge (one layer of 5 degrees, +-2.5, wedge front and
back) or a sector of 4 layers of 5 degrees (blocks side by side,
symmetryPlane sides).  On the pipe the cells on the axis are collapsed
hexahedra (prisms), as silomesh's.

Checks: RMS(u_y - u_exact) <= 1 % of the peak speed for the wedge pipe
(measured 0.18 %), the wedge annulus (0.59 %) and the sector annulus
(0.59 %, the wedge's to 1e-4): the wedge's hoop terms are those of the
3-D mesh.  The sector of the pipe itself is not a check: its 4 prisms
meeting on the axis make the guard stop it at t = 0.45 (|U| = 70 in an
axis cell), which is why the silo's wedge-against-sector comparison
disagrees (docs/numerics.md).
"""

import math
import os

import numpy as np
import pytest

from foamcase import read_internal_vector, run, write_dict, write_field
from solvercase import control, write_common

R = 4.0
LY = 2.0
NR = 16
NY = 4
ETA = 2.0           # etaMax: the fluid's viscosity (rho = 1)
P_LEVEL = 1e4       # pRefValue: mu p/|gammaDot| >> ETA
END = 15.0          # 10 times the slowest mode's decay time R^2/(2.405^2 nu)
LAYER = 5.0         # degrees per azimuthal cell


def pipe_block_mesh(layers, r_in):
    """blockMeshDict of the pipe (r_in = 0: the cells on the axis are
    collapsed hexahedra, as silomesh's) or the annulus r_in < r < R (an
    inner no-slip wall), with `layers` blocks side by side in azimuth
    (1: the wedge, +-LAYER/2 about z = 0)."""
    if layers == 1:
        angles = [-LAYER / 2, LAYER / 2]
    else:
        angles = [k * LAYER for k in range(layers + 1)]
    verts, index = [], {}
    for j, y in enumerate((0.0, LY)):
        for k, a in enumerate(angles):
            t = math.radians(a)
            for i, r in enumerate((r_in, R)):
                if i == 0 and r_in == 0 and k > 0:
                    index[i, k, j] = index[i, 0, j]     # the axis: one point
                    continue
                index[i, k, j] = len(verts)
                verts.append("(%.15g %r %.15g)" % (r * math.cos(t), y,
                                                   r * math.sin(t)))
    faces = {n: [] for n in ("wall", "inner", "bottom", "top", "side0",
                             "side1")}
    blocks = []
    for k in range(layers):
        def v(i, kk, j):
            return index[i, kk, j]
        # x: inner -> wall, y: up, z: from angle k to angle k + 1
        blocks.append("hex (%d %d %d %d %d %d %d %d) (%d %d 1) "
                      "simpleGrading (1 1 1)"
                      % (v(0, k, 0), v(1, k, 0), v(1, k, 1), v(0, k, 1),
                         v(0, k + 1, 0), v(1, k + 1, 0), v(1, k + 1, 1),
                         v(0, k + 1, 1), NR, NY))
        faces["wall"].append("(%d %d %d %d)" % (
            v(1, k, 0), v(1, k + 1, 0), v(1, k + 1, 1), v(1, k, 1)))
        faces["inner"].append("(%d %d %d %d)" % (
            v(0, k, 0), v(0, k, 1), v(0, k + 1, 1), v(0, k + 1, 0)))
        faces["bottom"].append("(%d %d %d %d)" % (
            v(0, k, 0), v(0, k + 1, 0), v(1, k + 1, 0), v(1, k, 0)))
        faces["top"].append("(%d %d %d %d)" % (
            v(0, k, 1), v(1, k, 1), v(1, k + 1, 1), v(0, k + 1, 1)))
        if k == 0:
            faces["side0"].append("(%d %d %d %d)" % (
                v(0, k, 0), v(1, k, 0), v(1, k, 1), v(0, k, 1)))
        if k == layers - 1:
            faces["side1"].append("(%d %d %d %d)" % (
                v(0, k + 1, 0), v(0, k + 1, 1), v(1, k + 1, 1),
                v(1, k + 1, 0)))
    side = "wedge" if layers == 1 else "symmetryPlane"
    types = [("wall", "wall", ""), ("inner", "wall", ""),
             ("bottom", "cyclic", "        neighbourPatch top;\n"),
             ("top", "cyclic", "        neighbourPatch bottom;\n"),
             ("side0", side, ""), ("side1", side, "")]
    if r_in == 0:
        types = [t for t in types if t[0] != "inner"]   # collapsed: axis
    boundary = "(\n" + "".join(
        "    %s\n    {\n        type %s;\n%s        faces (%s);\n    }\n"
        % (name, ptype, extra, " ".join(faces[name]))
        for name, ptype, extra in types) + ")"
    return {"scale": 1, "vertices": "(" + " ".join(verts) + ")",
            "blocks": "(" + " ".join(blocks) + ")", "edges": "()",
            "boundary": boundary,
            "defaultPatch": "{ name axis; type empty; }",
            "mergePatchPairs": "()"}


def u_exact(r, r_in):
    """Axial velocity of the pipe (r_in = 0) or the annulus, both walls
    no-slip, driven by g = 1 along -y, viscosity ETA (rho = 1)."""
    u = R ** 2 - r ** 2
    if r_in > 0:
        u -= (R ** 2 - r_in ** 2) * np.log(R / r) / math.log(R / r_in)
    return -u / (4 * ETA)


def make_pipe_case(path, layers, r_in):
    write_dict(os.path.join(path, "system", "blockMeshDict"),
               pipe_block_mesh(layers, r_in))
    write_dict(os.path.join(path, "system", "controlDict"),
               control(END, 1e-3, END, 0.05))
    coeffs = {"mu_s": 0.62, "dmu": 0.48, "I0": 0.6, "d": 1, "etaMax": ETA}
    write_common(path, (0.0, -1.0, 0.0), coeffs=coeffs,
                 granular={"bodyForceDirection": "(0 1 0)"},
                 pimple_extra={"pRefCell": 0, "pRefValue": P_LEVEL})
    cyc = {"type": "cyclic"}
    constraint = {"type": "wedge" if layers == 1 else "symmetryPlane"}
    empty = {"type": "empty"}

    def bc(wall):
        d = {"wall": wall, "bottom": cyc, "top": cyc,
             "side0": constraint, "side1": constraint, "axis": empty}
        if r_in > 0:
            d["inner"] = wall
        return d
    write_field(os.path.join(path, "0", "U"), "volVectorField",
                "[0 1 -1 0 0 0 0]", "uniform (0 0 0)",
                bc({"type": "noSlip"}))
    write_field(os.path.join(path, "0", "p_rgh"), "volScalarField",
                "[1 -1 -2 0 0 0 0]", "uniform %r" % P_LEVEL,
                bc({"type": "fixedFluxPressure", "value": "uniform %r"
                    % P_LEVEL}))
    write_field(os.path.join(path, "0", "alpha.grains"), "volScalarField",
                "[0 0 0 0 0 0 0]", "uniform 1",
                bc({"type": "zeroGradient"}))
    run("blockMesh", path, log="log.blockMesh")
    _, out = run("checkMesh", path, log="log.checkMesh")
    assert "Mesh OK." in out


@pytest.mark.parametrize("layers, r_in", [(1, 0.0), (1, 1.0), (4, 1.0)])
def test_pipe_poiseuille(case_dir, layers, r_in):
    make_pipe_case(case_dir, layers, r_in)
    run("granularInterFoam", case_dir, log="log.granularInterFoam")
    t = "%g" % END
    run("postProcess -func writeCellCentres -time %s" % t, case_dir,
        log="log.cellCentres")
    C = read_internal_vector(os.path.join(case_dir, t, "C"))
    U = read_internal_vector(os.path.join(case_dir, t, "U"))
    r = np.hypot(C[:, 0], C[:, 2])
    u_ex = u_exact(r, r_in)
    scale = np.abs(u_ex).max()
    err = U[:, 1] - u_ex
    rms = math.sqrt(np.mean(err ** 2)) / scale
    u_r = (U[:, 0] * C[:, 0] + U[:, 2] * C[:, 2]) / r
    print("%s, %s: RMS(u - u_exact) = %.3e of the peak speed %.3g, max "
          "%.3e; max |u_r| %.1e"
          % ("wedge" if layers == 1 else "sector of %d layers" % layers,
             "pipe" if r_in == 0 else "annulus r > %g" % r_in, rms, scale,
             np.abs(err).max() / scale, np.abs(u_r).max()))
    assert rms <= 0.01
