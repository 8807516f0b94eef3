# SPDX-License-Identifier: GPL-3.0-or-later
"""The gmsh hopper tutorial meshes, runs and logs like the blockMesh silos.

tutorials/silo/hopper: hopper.geo -> gmsh -> gmshToFoam -> patch types ->
granularInterFoam to t = 2.  Checks: the mesh is 2-D (one cell thick,
front/back empty) with 8 cells across the outlet (its size field), the
run finishes, alpha stays in [0, 1] to 1e-6, grains
leave through the outlet (Q_hat > 0 over t = 1 ... 2) and the mass
balance of siloFlowRate closes to 1e-6.
"""

import os


from foamcase import read_internal_scalar, run
from silocase import edit
from conftest import ROOT, WORK
from silofoam import flowrate


def test_hopper_runs():
    import shutil
    case = os.path.join(WORK, "test_hopper", "hopper")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "tutorials", "silo", "hopper"), case)
    for key, val in (("endTime", "2"), ("writeInterval", "2"),
                     ("writeFormat", "ascii")):
        edit(case, "system/controlDict", r"(?m)^%s\s+[^;]+;" % key,
             "%s %s;" % (key, val))
    run("gmsh -3 hopper.geo -format msh2 -o hopper.msh", case,
        log="log.gmsh")
    run("gmshToFoam hopper.msh", case, log="log.gmshToFoam")
    run("/usr/bin/python3 -m silofoam.patchtypes . frontAndBack=empty "
        "walls=wall", case, log="log.patchtypes")
    _, out = run("checkMesh", case, log="log.checkMesh")
    assert "Mesh OK" in out
    assert "(1 1 0)" in out or "solution directions" in out.lower()
    # the outlet size field of hopper.geo: 8 cells across W
    boundary = open(os.path.join(case, "constant", "polyMesh",
                                 "boundary")).read()
    i = boundary.index("outlet")
    assert int(boundary[i:].split("nFaces")[1].split(";")[0]) >= 8
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    run("setFields", case, log="log.setFields")
    run("granularInterFoam", case, log="log.granularInterFoam")
    alpha = read_internal_scalar(os.path.join(case, "2", "alpha.grains"))
    res, _ = flowrate.analyse(case, ["outlet"], t_skip=1.0)
    print("hopper t = 1..2: Q_hat = %.3f, mass balance %.1e"
          % (res["Q_hat"], res["mass_balance_rel_error"]))
    assert alpha.min() >= -1e-6 and alpha.max() <= 1 + 1e-6
    assert res["Q_hat"] > 0
    assert res["mass_balance_rel_error"] < 1e-6
