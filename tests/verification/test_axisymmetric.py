# SPDX-License-Identifier: GPL-3.0-or-later
"""Axisymmetric (wedge) silos: the hoop strain, the mesh and what refuses.

1. The strain-rate invariant of mu(I) includes the hoop strain u_r/r.
   granularRheometer imposes the axisymmetric stretching flow
   U = a (-r/2, y, 0) (divergence-free in a cylinder) on silomesh's wedge,
   where the strain rate is diag(-1/2, 1, -1/2) a and |gammaDot| =
   sqrt(3) a; the model's nu must be the closed-form mu(I) viscosity at
   that rate within 0.05 % in the cells off the axis (measured 2e-4 next
   to the axis prisms, 1e-5 further out) and within 2 % in the prism cells
   on the axis (measured 1.5 % low: the Gauss gradient of the collapsed
   cell is first order there).  The same flow on the
   planar slab has no hoop strain, |gammaDot| = sqrt(5/2) a, and must give
   that instead: the two differ by 10 % in eta, so the check can fail.
2. silomesh's cylinder: checkMesh passes, the axis patch is empty (its
   faces collapse), the orifice edge lies on a face, every cell has a
   positive volume, and the wedge's volume times pi/sin(angle/2) is the
   cylinder's (to the cos(angle/2) of the wedge's chord).
3. Bad input: an unknown geometry, two orifices, an odd cell count across
   the diameter, and Hele-Shaw friction on the wedge are refused with the
   entry named.
4. Nonlocal fluidity and dilatancy run on the cylinder (t = 0 ... 1) with
   the grain mass balance closed to 1e-6.
5. Restart (exact) and 2 ranks (Q_hat within 0.5 %) on the wedge,
   t = 0 ... 1.
6. The conical hopper (silomesh hopperHalfAngle; the structured grid of
   conemesh.py or gmsh, then extrudeMesh): checkMesh passes on both
   meshes, the volume is the cone's plus the cylinder's, the orifice
   radius lies on a face; bad angles and an unknown hopperMesh are
   refused; on the gmsh mesh with transposeAtWalls zero it runs (Q_hat
   of the start-up within 1 % of its reference), with cellGradient the
   guard stops it at the cone wall; on the structured mesh the accurate
   preset passes the start where the gmsh mesh's axis cells stopped it
   in its first steps (2026-12-19), with Q_hat of the start-up within
   1 % of its reference.
"""

import math
import os
import re
import shutil

import numpy as np
import pytest

from conftest import MEDIUM, ROOT
from foamcase import (read_internal_scalar, read_internal_vector, run,
                      write_dict)
from silocase import edit
from unit.test_rheometer import make_rheometer_case
from silofoam import (case as silofoam_case, meshwriters, presets, silodict,
                      silogeometry)

A = 0.8         # stretch rate
P = 10.0        # pressure: I = sqrt(3) A / sqrt(P) = 0.44, below the cap
RHO = 1.0


def eta_closed_form(rate, p=P, c=MEDIUM):
    I = rate * c["d"] / math.sqrt(p / RHO)
    mu = c["mu_s"] + c["dmu"] / (c["I0"] / I + 1)
    return min(mu * p / rate, c["etaMax"])


def silo_dict(case, geometry="axisymmetric", extra=""):
    write_dict(os.path.join(case, "system", "siloDict"), {})
    with open(os.path.join(case, "system", "siloDict"), "a") as f:
        f.write("geometry %s;\nsiloWidth 8;\nsiloHeight 4;\nfillHeight 4;\n"
                "nOrifices 1;\norificeWidth 2;\ncellsAcross 8;\n%s"
                % (geometry, extra))


def rheometer_case(case, geometry):
    silo_dict(case, geometry)
    make_rheometer_case(
        case, coeffs=MEDIUM, rho=RHO,
        block_mesh=meshwriters.block_mesh_dict(
            silodict.read_silo_dict(case)),
        rheometer={"points": "((%r %r))" % (A, P),
                   "flow": "axisymmetricStretching", "write": "true"})
    run("granularRheometer", case, log="log.granularRheometer")
    return read_internal_scalar(os.path.join(case, "0", "nu.grains"))


@pytest.mark.parametrize("geometry, rate", [
    ("axisymmetric", math.sqrt(3.0) * A),     # with the hoop strain
    ("planar", math.sqrt(2.5) * A)])          # a slab has none
def test_shear_rate_includes_hoop_strain(case_dir, geometry, rate):
    nu = rheometer_case(case_dir, geometry)
    eta = eta_closed_form(rate)
    other = eta_closed_form(math.sqrt(5.5 - rate ** 2 / A ** 2) * A)
    run("postProcess -func writeCellCentres -time 0", case_dir,
        log="log.C")
    r = read_internal_vector(os.path.join(case_dir, "0", "C"))[:, 0]
    on_axis = r < r.min() + 1e-9        # the first cell column
    err = np.abs(nu * RHO / eta - 1)
    print("%s: eta %.6g .. %.6g, closed form %.6g (other geometry's %.6g);"
          " max relative error %.2e off the axis, %.2e on it"
          % (geometry, nu.min(), nu.max(), eta, other, err[~on_axis].max(),
             err[on_axis].max()))
    assert abs(other / eta - 1) > 0.05
    assert err[~on_axis].max() <= 5e-4
    assert err[on_axis].max() <= 0.02


def test_cylinder_mesh(case_dir):
    case = os.path.join(case_dir, "cyl")
    shutil.copytree(os.path.join(ROOT, "tutorials", "silo", "cylinder"), case)
    run("/usr/bin/python3 -m silofoam.silomesh .", case, log="log.silomesh")
    run("blockMesh", case, log="log.blockMesh")
    _, out = run("checkMesh", case, log="log.checkMesh")
    assert "Mesh OK." in out
    boundary = open(os.path.join(case, "constant", "polyMesh",
                                 "boundary")).read()
    axis = re.search(r"axis\s*\{([^}]*)\}", boundary).group(1)
    assert re.search(r"type\s+empty;", axis)
    assert re.search(r"nFaces\s+0;", axis)
    for name in ("front", "back"):
        block = re.search(r"\n\s*%s\s*\{([^}]*)\}" % name, boundary).group(1)
        assert re.search(r"type\s+wedge;", block)
    vol = re.search(r"Min volume = (\S+)\. Max volume = (\S+)\.\s+Total "
                    r"volume = (\S+)\.", out)
    assert float(vol.group(1)) > 0
    geo = silodict.read_silo_dict(case)
    _, factor = silodict.geometry_factor(case)
    half = math.radians(silogeometry.WEDGE_ANGLE / 2)
    full = math.pi * geo.W ** 2 * geo.H        # geo.W: the radius
    assert float(vol.group(3)) * factor == pytest.approx(
        full * math.cos(half), rel=1e-6)
    # the orifice edge: the outlet patch ends on a face at r = D/2
    faces = geo.x_faces()
    assert min(abs(np.array(faces) - geo.w / 2)) < 1e-9
    assert geo.patch_of_column(faces[0], faces[1]) == "outlet"


@pytest.mark.parametrize("extra, texts", [
    ("", None),
    ("geometry axisymmetrical;\n", ["geometry", "axisymmetrical",
                                     "planar, axisymmetric"]),
])
def test_geometry_entry(case_dir, extra, texts):
    os.makedirs(os.path.join(case_dir, "system"))
    with open(os.path.join(case_dir, "system", "siloDict"), "w") as f:
        f.write("siloWidth 8;\nsiloHeight 4;\nfillHeight 4;\nnOrifices 1;\n"
                "orificeWidth 2;\ncellsAcross 8;\n" + extra)
    if texts is None:
        assert silodict.read_silo_dict(case_dir).geometry == "planar"
        return
    with pytest.raises(silodict.GeometryError) as err:
        silodict.read_silo_dict(case_dir)
    for t in texts:
        assert t in str(err.value), t


def test_cylinder_refuses_two_orifices(case_dir):
    os.makedirs(os.path.join(case_dir, "system"))
    with open(os.path.join(case_dir, "system", "siloDict"), "w") as f:
        f.write("geometry axisymmetric;\nsiloWidth 8;\nsiloHeight 4;\n"
                "fillHeight 4;\nnOrifices 2;\nseparation 2;\n"
                "orificeWidth 2;\ncellsAcross 8;\n")
    with pytest.raises(silodict.GeometryError, match="nOrifices must be 1"):
        silodict.read_silo_dict(case_dir)


def test_cylinder_refuses_odd_cells(case_dir):
    os.makedirs(os.path.join(case_dir, "system"))
    with open(os.path.join(case_dir, "system", "siloDict"), "w") as f:
        f.write("geometry axisymmetric;\nsiloWidth 40;\nsiloHeight 40;\n"
                "fillHeight 30;\nnOrifices 1;\norificeWidth 5;\n"
                "orificeCells 5;\nbulkCellSize 2;\nrefinementMargin 2;\n"
                "expansionRatio 1.2;\n")
    with pytest.raises(silodict.GeometryError,
                       match="'orificeCells' = 5 must be even"):
        silodict.read_silo_dict(case_dir)


def test_hele_shaw_refused_on_wedge(case_dir):
    case = os.path.join(case_dir, "cyl")
    shutil.copytree(os.path.join(ROOT, "tutorials", "silo", "cylinder"), case)
    gp = os.path.join(case, "constant", "granularProperties")
    text = open(gp).read()
    text2 = re.sub(r"(?ms)^(wallFriction\s*\{\s*)type\s+none;",
                   r"\g<1>type HeleShaw; F 0.05;", text)
    assert text2 != text
    open(gp, "w").write(text2)
    run("/usr/bin/python3 -m silofoam.silomesh .", case, log="log.silomesh")
    run("blockMesh", case, log="log.blockMesh")
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    code, out = run("granularInterFoam", case, log="log.granularInterFoam",
                    check=False)
    assert code != 0
    for t in ("wallFriction", "HeleShaw", "axisymmetric", "type none"):
        assert t in out, t


@pytest.mark.parametrize("model", ["nonlocal", "dilatancy"])
def test_extensions_run_on_the_wedge(model):
    """Nonlocal fluidity and dilatancy on the cylinder, t = 0 ... 1: the
    run completes, the grains drain and the grain mass balance closes."""
    from silocase import DILATANCY_ON, silo_case
    from silofoam import flowrate
    case = silo_case("test_axisymmetric", "extension_" + model,
                     tutorial="cylinder", control={"endTime": 1},
                     model="nonlocalFluidity" if model == "nonlocal"
                     else None)
    if model == "dilatancy":
        edit(case, "constant/granularProperties", *DILATANCY_ON)
    run("granularInterFoam", case, log="log.granularInterFoam")
    res, _ = flowrate.analyse(case, ["outlet"], t_skip=0.5)
    print("%s on the wedge: Q_hat(t = 0.5 ... 1) = %.2f, mass balance %.1e"
          % (model, res["Q_hat"], res["mass_balance_rel_error"]))
    assert res["Q_hat"] > 1
    assert res["mass_balance_rel_error"] < 1e-6


WEDGE_ASCII = {"writeFormat": "ascii", "writePrecision": 17,
               "writeInterval": 0.5, "endTime": 1}


def test_wedge_restart_and_parallel():
    """The cylinder, t = 0 ... 1: a restart from t = 0.5 repeats the run
    exactly (1e-12), and 2 ranks (decomposePar, split in r) give the serial
    Q_hat (t = 0.5 ... 1) within 0.5 % with the mass balance closed."""
    from silocase import (max_relative_difference, silo_case,
                          silo_fields)
    from silofoam import flowrate
    serial = silo_case("test_axisymmetric", "wedge_serial",
                       tutorial="cylinder", control=WEDGE_ASCII)
    run("granularInterFoam", serial, log="log.granularInterFoam")
    restart = silo_case("test_axisymmetric", "wedge_restart",
                        tutorial="cylinder",
                        control=dict(WEDGE_ASCII, endTime=0.5))
    run("granularInterFoam", restart, log="log.granularInterFoam.1")
    edit(restart, "system/controlDict", r"(?m)^endTime\s+[^;]+;",
         "endTime 1;")
    run("granularInterFoam", restart, log="log.granularInterFoam.2")
    worst = max_relative_difference(silo_fields(serial, "1"),
                                    silo_fields(restart, "1"))
    parallel = silo_case("test_axisymmetric", "wedge_parallel",
                         tutorial="cylinder", control=WEDGE_ASCII)
    run("decomposePar", parallel, log="log.decomposePar")
    run("mpirun -np 2 granularInterFoam -parallel", parallel,
        log="log.granularInterFoam")
    qs = flowrate.analyse(serial, ["outlet"], t_skip=0.5)[0]
    qp = flowrate.analyse(parallel, ["outlet"], t_skip=0.5)[0]
    diff = abs(qp["Q_hat"] - qs["Q_hat"]) / qs["Q_hat"]
    print("wedge: restart max relative field difference %.3g; 2 ranks "
          "Q_hat %.5f vs serial %.5f (%.2e)" % (worst, qp["Q_hat"],
                                                qs["Q_hat"], diff))
    assert worst <= 1e-12
    assert diff <= 0.005
    assert qp["mass_balance_rel_error"] < 1e-6


# --- the conical hopper (silomesh hopperHalfAngle, hopperMesh) -------------

def hopper_case(case, angle, extra=""):
    shutil.copytree(os.path.join(ROOT, "tutorials", "silo", "cylinder"), case)
    path = os.path.join(case, "system", "siloDict")
    with open(path) as f:
        text = f.read()
    for key, value in (("siloWidth", 60), ("siloHeight", 200),
                       ("fillHeight", 180)):
        text = re.sub(r"(?m)^%s\s+[^;]+;" % key, "%s %s;" % (key, value),
                      text)
    with open(path, "w") as f:
        f.write(text + "hopperHalfAngle %s;\n%s" % (angle, extra))
    silofoam_case.set_conical_hopper(case)


def fill_to(case, end):
    """A meshed hopper case to run from rest to t = end: controlDict's end
    time, ascii writes every 0.5, 0 from 0.orig, setFields."""
    for key, value in (("endTime", end), ("writeInterval", 0.5),
                       ("writeFormat", "ascii")):
        edit(case, "system/controlDict", r"(?m)^%s\s+[^;]+;" % key,
             "%s %s;" % (key, value))
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    run("setFields", case, log="log.setFields")


@pytest.mark.parametrize("angle, mesh", [(15, "structured"),
                                         (60, "structured"), (30, "gmsh")])
def test_conical_hopper_mesh(case_dir, angle, mesh):
    """checkMesh passes on the wedge, the axis has no faces left, the
    orifice radius is 4 faces (converged8: 8 cells across D), every cell has a
    positive volume, and the wedge's volume times pi/sin(angle/2) is the
    cone plus the cylinder above it (to the cos(angle/2) of the chord)."""
    case = os.path.join(case_dir, "hopper")
    hopper_case(case, angle, "" if mesh == "structured"
                else "hopperMesh %s;\n" % mesh)
    _, out = run("/usr/bin/python3 -m silofoam.silomesh . --mesh", case,
                 log="log.silomesh")
    assert "WARNING" in out and "not converged" in out and "time step" in out
    geo = silodict.read_silo_dict(case)
    assert geo.hopper["mesh"] == mesh
    assert not os.path.exists(os.path.join(case, "system", "blockMeshDict"))
    logs = {"structured": ("gmshToFoam", "extrudeMesh", "patchtypes"),
            "gmsh": ("gmsh", "gmshToFoam", "extrudeMesh", "patchtypes")}
    for name in logs[mesh]:
        assert os.path.exists(os.path.join(case, "log." + name)), name
    assert os.path.exists(os.path.join(case, "log.gmsh")) == (mesh == "gmsh")
    _, out = run("checkMesh", case, log="log.checkMesh")
    assert "Mesh OK." in out
    boundary = open(os.path.join(case, "constant", "polyMesh",
                                 "boundary")).read()

    def patch(name):
        return re.search(r"\n\s*%s\s*\{([^}]*)\}" % name, boundary).group(1)
    assert re.search(r"type\s+empty;", patch("axis"))
    assert re.search(r"nFaces\s+0;", patch("axis"))
    for name in ("front", "back"):
        assert re.search(r"type\s+wedge;", patch(name))
    assert re.search(r"type\s+wall;", patch("walls"))
    assert re.search(r"nFaces\s+4;", patch("outlet"))
    vol = re.search(r"Min volume = (\S+)\. Max volume = (\S+)\.\s+Total "
                    r"volume = (\S+)\.", out)
    assert float(vol.group(1)) > 0
    _, factor = silodict.geometry_factor(case)
    R, Ro, H = 30.0, 9.375 / 2, 200.0
    cone = (R - Ro) / math.tan(math.radians(angle))
    assert geo.hopper["coneHeight"] == pytest.approx(cone)
    full = (math.pi * cone * (R * R + R * Ro + Ro * Ro) / 3
            + math.pi * R * R * (H - cone))
    half = math.radians(silogeometry.WEDGE_ANGLE / 2)
    assert float(vol.group(3)) * factor == pytest.approx(
        full * math.cos(half), rel=1e-6)


@pytest.mark.parametrize("edits, texts", [
    (("hopperHalfAngle", "70"), ["hopperHalfAngle", "= 70", "[5, 60]"]),
    (("hopperHalfAngle", "5"), ["hopperHalfAngle", "cone is", "siloHeight"]),
    (("geometry", "planar"), ["hopperHalfAngle", "geometry axisymmetric"]),
    (("orificeWidth", "30"), ["siloWidth > 2 orificeWidth", "30"]),
])
def test_conical_hopper_refusals(case_dir, edits, texts):
    case = os.path.join(case_dir, "hopper")
    hopper_case(case, 30)
    path = os.path.join(case, "system", "siloDict")
    with open(path) as f:
        text = f.read()
    key, value = edits
    text = re.sub(r"(?m)^%s\s+[^;]+;" % key, "%s %s;" % (key, value), text)
    if key == "geometry":
        text = re.sub(r"(?m)^orificeWidth\s+[^;]+;", "orificeWidth 9.375;",
                      text)
    if key == "orificeWidth":       # 16 cells across: dx_o below the bulk
        text = re.sub(r"(?m)^preset\s+[^;]+;", "orificeCells 16;\n"
                      "bulkCellSize 3.125;\nrefinementMargin 9.375;\n"
                      "expansionRatio 1.15;", text)
    with open(path, "w") as f:
        f.write(text)
    with pytest.raises(silodict.GeometryError) as err:
        silodict.read_silo_dict(case)
    for t in texts:
        assert t in str(err.value), (t, str(err.value))


def test_hopper_mesh_refuses_an_unknown_mesh(case_dir):
    case = os.path.join(case_dir, "hopper")
    hopper_case(case, 30, "hopperMesh blocks;\n")
    with pytest.raises(silodict.GeometryError) as err:
        silodict.read_silo_dict(case)
    for t in ("'hopperMesh'", "'blocks'", "structured, gmsh"):
        assert t in str(err.value), (t, str(err.value))


def test_hopper_mesh_needs_a_hopper(case_dir):
    case = os.path.join(case_dir, "cylinder")
    shutil.copytree(os.path.join(ROOT, "tutorials", "silo", "cylinder"), case)
    with open(os.path.join(case, "system", "siloDict"), "a") as f:
        f.write("hopperMesh structured;\n")
    with pytest.raises(silodict.GeometryError,
                       match="'hopperMesh' is only for a conical hopper"):
        silodict.read_silo_dict(case)


#: Q_hat of the 30-degree hopper on the gmsh mesh, converged8 preset,
#: t = 0.5 ... 1.5 from rest (the start-up; measured here 2026-12-20 with
#: this solver and the full flux correction of a hopper's numerics;
#: 80.97 with the converged scheme's standard one)
HOPPER_START_Q = 82.36


@pytest.mark.parametrize("traction", ["zero", "cellGradient"])
def test_conical_hopper_wall_traction(case_dir, traction):
    """The 30-degree hopper on the gmsh mesh (the mesh these facts were
    measured on) at the converged8 preset, t = 0 ... 1.5: with the
    exact (zero) transpose traction on its walls, which a hopper case
    includes (etc/caseDicts/conicalHopper), it runs with alpha in [0, 1]
    to 1e-5 (measured 3e-6, MULES) and the grain
    mass balance closed to 1e-6 and Q_hat within 1 % of the reference
    measured with this solver; with the extrapolated cell gradient
    (viscousTranspose wallTraction cellGradient) the guard stops it at a cell next to
    the cone wall (measured at t = 0.84)."""
    from silofoam import flowrate
    case = os.path.join(case_dir, "hopper")
    hopper_case(case, 30, "hopperMesh gmsh;\n")
    run("/usr/bin/python3 -m silofoam.silomesh . --mesh", case,
        log="log.silomesh")
    numerics = presets.case_numerics(case)["fvSchemes"]
    assert numerics["viscousTranspose"]["wallTraction"] == "zero"
    if traction != "zero":
        silofoam_case.set_entries(case, "fvSchemes", {
            "viscousTranspose": {"wallTraction": traction}})
    fill_to(case, 1.5)
    if traction == "zero":
        run("granularInterFoam", case, log="log.granularInterFoam")
        alpha = read_internal_scalar(os.path.join(case, "1.5",
                                                  "alpha.grains"))
        res, _ = flowrate.analyse(case, ["outlet"], t_skip=0.5)
        print("hopper 30 degrees, t = 0.5 ... 1.5: Q_hat %.2f, mass balance "
              "%.1e" % (res["Q_hat"], res["mass_balance_rel_error"]))
        assert alpha.min() >= -1e-5 and alpha.max() <= 1 + 1e-5
        assert res["Q_hat"] == pytest.approx(HOPPER_START_Q, rel=0.01)
        assert res["mass_balance_rel_error"] < 1e-6
        return
    code, out = run("granularInterFoam", case, log="log.granularInterFoam",
                    check=False)
    assert code != 0
    m = re.search(r"Numerical trouble at time (\S+).*?cell \d+ at \((\S+) "
                  r"(\S+)", out, re.S)
    assert m, out[-2000:]
    t, r, y = (float(v) for v in m.groups())
    cone_r = 9.375 / 2 + y * math.tan(math.radians(30))
    print("cellGradient: guard at t = %g, r = %.2f d, y = %.2f d (cone wall "
          "at r = %.2f d)" % (t, r, y, cone_r))
    assert t < 1.5
    assert cone_r - r < 2.0         # the first cells off the cone wall


#: Q_hat of the structured hopper at the accurate preset, t = 0.5 ... 1
#: from rest (the start-up; measured here 2026-12-20 with this solver and
#: the full flux correction; 54.588 and 76.815 without it).
#: On the gmsh mesh the same runs were stopped by the guard in steps 1-2
#: (2026-12-19, docs/numerics.md "The conical hopper").
STRUCTURED_START_Q = {30: 54.709, 60: 76.532}


@pytest.mark.parametrize("angle", [30, 60])
def test_structured_hopper_passes_the_start(case_dir, angle, capsys):
    """The structured hopper at the accurate preset (40 cells across D, 8
    outer iterations), t = 0 ... 1 from rest: the run ends at t = 1 with
    alpha in [0, 1] to 1e-4 (measured 1.1e-5 and 2.0e-5 above 1 at 30 and
    60 degrees: MULES limits each outer iteration, not the converged
    step), the grain mass balance closed to 1e-6 and Q_hat of the
    start-up within 1 % of its reference."""
    from silofoam import flowrate
    case = os.path.join(case_dir, "hopper")
    hopper_case(case, angle)
    silofoam_case.set_preset(case, "accurate")
    run("/usr/bin/python3 -m silofoam.silomesh . --mesh", case,
        log="log.silomesh")
    fill_to(case, 1)
    run("granularInterFoam", case, log="log.granularInterFoam")
    alpha = read_internal_scalar(os.path.join(case, "1", "alpha.grains"))
    res, _ = flowrate.analyse(case, ["outlet"], t_skip=0.5)
    print("structured hopper %g degrees, accurate, t = 0.5 ... 1: Q_hat "
          "%.3f, mass balance %.1e" % (angle, res["Q_hat"],
                                       res["mass_balance_rel_error"]))
    print("alpha in [%.2e, 1 + %.2e]" % (alpha.min(), alpha.max() - 1))
    assert alpha.min() >= -1e-4 and alpha.max() <= 1 + 1e-4
    assert res["mass_balance_rel_error"] < 1e-6
    assert res["Q_hat"] == pytest.approx(STRUCTURED_START_Q[angle], rel=0.01)
    # siloSnapshot classifies the cone's flow on the real wedge (its wall
    # faces, the noSlip wall's zero speed); a depth of 0 is refused
    from silofoam import snapshot
    with pytest.raises(SystemExit, match="--wall-depth 0: must be > 0"):
        snapshot.main([case, "--wall-depth", "0"])
    snapshot.main([case])
    line = [l for l in capsys.readouterr().out.splitlines()
            if l.startswith("cone wall (half-angle %g): on " % angle)]
    assert len(line) == 1 and ("mass flow" in line[0]
                               or "funnel flow" in line[0]), line
