# SPDX-License-Identifier: GPL-3.0-or-later
"""The axisymmetric wedge against a 3-D quarter cylinder with an O-grid
axis (cylinders and conical hoppers, verification item 3).

A small cylinder: D_s = 12 d, H = 24 d, fill 21.75 d, a centred orifice
D = 6 d, medium friction, the converged scheme's controls at dx = 0.75 d
(cellsAcross 16: 4 cells across the orifice radius), t = 0 ... 3 from
rest.  The wedge is silomesh's; the quarter cylinder is tests/ogrid.py's
O-grid (no collapsed cell on the axis; symmetry planes at x = 0 and
z = 0).  The whole cylinder's grain outflow is the wedge's times
pi/sin(2.5 deg), or 4 times the quarter's.

Checks:
* the two outflow rates over t = 1.5 ... 3 agree within 6 % (measured
  4.2 %, the quarter higher).  That is within the discretisation error:
  over t = 1.5 ... 6 they differ by 2-4 % at dx = 0.75 and 4-9 % at
  dx = 0.5, while each mesh's own rate changes by 8-20 % between the two
  (docs/numerics.md "The wedge against an O-grid quarter cylinder"), and
  within the O-grid's own error (Hagen-Poiseuille on it: 7.8 % RMS,
  against 0.18 % on the wedge).  The sectors with prisms on the axis
  (extrudeMesh, blockMesh) gave 33 ... 63 % of the wedge's, so the check
  can fail;
* the quarter stays axisymmetric in the grains: the azimuthal velocity is
  below 3 % of the peak speed (measured 1.3 %; the air above the surface
  swirls more) and the vertical velocity of the outer ring's cells at one
  height and radius spreads over less than 2 % of the peak speed across
  the azimuth (measured 0.6 %; the prism-axis sector: 40 %).
"""

import math
import os
import re
import shutil

import numpy as np
import pytest

from conftest import ROOT
from foamcase import read_internal_scalar, read_internal_vector, run
from ogrid import quarter_block_mesh
from silofoam import case as silofoam_case, flowrate, silogeometry

R, RO, H, FILL, DX, END = 6.0, 3.0, 24.0, 21.75, 0.75, 3


def make_case(path, mesh):
    shutil.copytree(os.path.join(ROOT, "tutorials", "silo", "cylinder"), path)
    silo = os.path.join(path, "system", "siloDict")
    with open(silo) as f:
        text = f.read()
    for key, value in (("siloWidth", 2 * R), ("siloHeight", H),
                       ("fillHeight", FILL), ("orificeWidth", 2 * RO)):
        text = re.sub(r"(?m)^%s\s+[^;]+;" % key, "%s %g;" % (key, value),
                      text)
    text = re.sub(r"(?m)^preset\s+[^;]+;", "cellsAcross %d;"
                  % round(2 * R / DX), text)
    with open(silo, "w") as f:
        f.write(text)
    silofoam_case.set_scheme(path, "converged")
    run("/usr/bin/python3 -m silofoam.silomesh .", path, log="log.silomesh")
    if mesh == "quarter":
        with open(os.path.join(path, "system", "blockMeshDict"), "w") as f:
            f.write(quarter_block_mesh(R, RO, H, DX)[0])
        # flowrate would scale by the wedge's factor: the quarter's rates
        # are read directly below
        os.remove(silo)
    control = os.path.join(path, "system", "controlDict")
    with open(control) as f:
        text = f.read()
    for key, value in (("endTime", END), ("writeInterval", END),
                       ("writeFormat", "ascii")):
        text = re.sub(r"(?m)^%s\s+[^;]+;" % key, "%s %s;" % (key, value),
                      text)
    with open(control, "w") as f:
        f.write(text)
    run("blockMesh", path, log="log.blockMesh")
    _, out = run("checkMesh", path, log="log.checkMesh")
    assert "Mesh OK." in out
    shutil.copytree(os.path.join(path, "0.orig"), os.path.join(path, "0"))
    run("setFields", path, log="log.setFields")
    run("granularInterFoam", path, log="log.granularInterFoam")


def outflow_rate(case, factor, t0=1.5, t1=END):
    """The whole cylinder's grain outflow rate over [t0, t1] (a line
    through the grain volume)."""
    V = flowrate.read_series(case, "grainVolume")
    w = (V[:, 0] >= t0 - 1e-9) & (V[:, 0] <= t1 + 1e-9)
    return -np.polyfit(V[w, 0], V[w, 1], 1)[0] * factor


def test_wedge_and_quarter_cylinder_agree(case_dir):
    wedge = os.path.join(case_dir, "wedge")
    quarter = os.path.join(case_dir, "quarter")
    make_case(wedge, "wedge")
    make_case(quarter, "quarter")
    half = math.radians(silogeometry.WEDGE_ANGLE / 2)
    qw = outflow_rate(wedge, math.pi / math.sin(half))
    qq = outflow_rate(quarter, 4.0)
    print("outflow over t = 1.5 ... %g: wedge %.3f, quarter x 4 %.3f "
          "(%+.2f %%)" % (END, qw, qq, 100 * (qq / qw - 1)))
    assert qq == pytest.approx(qw, rel=0.06)

    # axisymmetry of the quarter: swirl and the azimuthal spread of u_y
    run("postProcess -func writeCellCentres -time %g" % END, quarter,
        log="log.writeCellCentres")
    U = read_internal_vector(os.path.join(quarter, str(END), "U"))
    C = read_internal_vector(os.path.join(quarter, str(END), "C"))
    r = np.hypot(C[:, 0], C[:, 2])
    phi = np.arctan2(C[:, 2], C[:, 0])
    u_phi = -U[:, 0] * np.sin(phi) + U[:, 2] * np.cos(phi)
    alpha = read_internal_scalar(os.path.join(quarter, str(END),
                                              "alpha.grains"))
    grains = alpha > 0.5        # the air above the surface swirls more
    U, C, r, u_phi = U[grains], C[grains], r[grains], u_phi[grains]
    peak = np.abs(U).max()
    swirl = np.abs(u_phi).max() / peak
    # the outer ring's cells, grouped by height and radius
    ring = r > RO + 1e-6
    keys = np.round(C[ring, 1], 6), np.round(r[ring], 6)
    spread = 0.0
    for y, rr in set(zip(*keys)):
        sel = (keys[0] == y) & (keys[1] == rr)
        if sel.sum() > 1:
            uy = U[ring][sel, 1]
            spread = max(spread, uy.max() - uy.min())
    print("quarter at t = %g: peak |U| %.3f, max |u_phi|/peak %.2e, "
          "azimuthal spread of u_y in the outer ring %.2e of the peak"
          % (END, peak, swirl, spread / peak))
    assert swirl < 0.03
    assert spread / peak < 0.02
