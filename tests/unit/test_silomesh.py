# SPDX-License-Identifier: GPL-3.0-or-later
"""Silo geometry from siloDict: orifice edges on cell faces, clear errors
for silos that cannot be built."""

import re

import pytest

from silofoam.silodict import GeometryError
from silofoam.silogeometry import SiloGeometry

TABLE1 = dict(siloWidth=150, siloHeight=150, fillHeight=140, nOrifices=2,
              orificeWidth=9.375, separation=18.75, cellsAcross=128)


def test_table1_two_orifices():
    g = SiloGeometry(**TABLE1)
    assert g.dx == pytest.approx(150 / 128)
    assert g.nW == 8
    (n1, a1, b1), (n2, a2, b2) = g.openings
    assert (n1, n2) == ("outletLeft", "outletRight")
    assert a2 - b1 == pytest.approx(18.75)          # edge-to-edge gap L
    assert b1 - a1 == pytest.approx(9.375) == b2 - a2
    assert (a1 + b2) / 2 == pytest.approx(75)        # centred
    for x in (a1, b1, a2, b2):                       # on cell faces
        assert x / g.dx == pytest.approx(round(x / g.dx), abs=1e-9)


def test_zero_separation_is_one_opening_of_2W():
    g = SiloGeometry(**dict(TABLE1, separation=0))
    (_, a1, b1), (_, a2, b2) = g.openings
    assert b1 == pytest.approx(a2) and b2 - a1 == pytest.approx(2 * 9.375)


@pytest.mark.parametrize("edits,text", [
    (dict(orificeWidth=200), "do not fit"),
    (dict(separation=140), "do not fit"),
    (dict(separation=-1), "'separation' = -1"),
    (dict(orificeWidth=10), "cell faces"),
    (dict(separation=1.0), "cell faces"),
    (dict(cellsAcross=100), "cell faces"),
    (dict(fillHeight=160), "exceeds siloHeight"),
    (dict(nOrifices=3), "'nOrifices' = 3"),
    (dict(orificeWidth=0), "'orificeWidth' = 0"),
    (dict(cellsAcross=2), "'cellsAcross'"),
    (dict(siloHeight="tall"), "not a number"),
])
def test_impossible_geometry_is_refused(edits, text):
    with pytest.raises(GeometryError) as err:
        SiloGeometry(**dict(TABLE1, **edits))
    assert text in str(err.value)


@pytest.mark.parametrize("tutorial,outlets", [
    ("twoOrifice", ("outletLeft", "outletRight")),
    ("singleOrifice", ("outlet",))])
def test_blockmesh_of_generated_dict(case_dir, tutorial, outlets):
    import os
    import shutil
    from foamcase import run
    from silofoam import silodict, silomesh
    from conftest import ROOT
    src = os.path.join(ROOT, "tutorials", "silo", tutorial)
    for d in ("system", "constant"):
        shutil.copytree(os.path.join(src, d), os.path.join(case_dir, d))
    assert silomesh.main([case_dir]) == 0
    run("blockMesh", case_dir, log="log.blockMesh")
    _, out = run("checkMesh", case_dir, log="log.checkMesh")
    assert "Mesh OK." in out
    boundary = open(os.path.join(case_dir, "constant", "polyMesh",
                                 "boundary")).read()
    g = silodict.read_silo_dict(case_dir)
    assert tuple(g.outlet_patches()) == outlets
    for name in outlets:
        i = boundary.index(name)
        nFaces = int(boundary[i:].split("nFaces")[1].split(";")[0])
        assert nFaces == g.nW


# --- graded meshes (orifice-resolving; docs/numerics.md) -------------------

GRADED = dict(orificeCells=16, bulkCellSize=3.125, refinementMargin=9.375,
              expansionRatio=1.15)


def _graded(**edits):
    args = dict(TABLE1, graded=dict(GRADED))
    del args["cellsAcross"]
    for k, v in edits.items():
        if k in GRADED:
            args["graded"][k] = v
        else:
            args[k] = v
    return SiloGeometry(**args)


@pytest.mark.parametrize("nOrifices", [1, 2])
def test_graded_mesh_sizes(nOrifices):
    g = _graded(nOrifices=nOrifices,
                separation=18.75 if nOrifices == 2 else None)
    x, y = g.x_faces(), g.y_faces()
    assert x[0] == 0 and x[-1] == pytest.approx(150)
    assert y[0] == 0 and y[-1] == pytest.approx(150)
    dxo = 9.375 / 16
    for _, a, b in g.openings:                     # edges on faces
        assert min(abs(xf - a) for xf in x) < 1e-9
        assert min(abs(xf - b) for xf in x) < 1e-9
        inside = [b2 - a2 for a2, b2 in zip(x[:-1], x[1:])
                  if a - 1e-9 <= a2 and b2 <= b + 1e-9]
        assert len(inside) == 16
        assert inside == pytest.approx([dxo] * 16)
    for faces in (x, y):
        sizes = [b - a for a, b in zip(faces[:-1], faces[1:])]
        ratios = [max(s / t, t / s) for s, t in zip(sizes[:-1], sizes[1:])]
        assert max(ratios) <= 1.15 * (1 + 1e-9)    # bounded expansion
        assert min(sizes) == pytest.approx(dxo)
        assert max(sizes) == pytest.approx(3.125, rel=0.25)
    assert y[1] == pytest.approx(dxo)             # fine at the floor
    # the fill height lies on a cell face
    assert min(abs(yf - g.fill) for yf in y) < 1e-9
    assert abs(g.fill - 140) <= 3.125


@pytest.mark.parametrize("edits,text", [
    (dict(orificeCells=1), "'orificeCells' = 1"),
    (dict(orificeCells=8.5), "'orificeCells' = 8.5"),
    (dict(bulkCellSize=0.1), "'bulkCellSize' = 0.1"),
    (dict(bulkCellSize=50), "'bulkCellSize' = 50"),
    (dict(expansionRatio=1), "'expansionRatio' = 1"),
    (dict(expansionRatio=2), "'expansionRatio' = 2"),
    (dict(refinementMargin=-1), "'refinementMargin' = -1"),
    (dict(refinementMargin=50), "does not fit"),
    (dict(separation=1.0), "separation/dx_o"),
])
def test_bad_graded_entries_are_refused(edits, text):
    with pytest.raises(GeometryError) as err:
        _graded(**edits)
    assert text in str(err.value)


@pytest.mark.parametrize("lines,text", [
    ("cellsAcross 128;\norificeCells 16;\n", "not cellsAcross and graded"),
    ("orificeCells 16;\nbulkCellSize 3;\nexpansionRatio 1.1;\n",
     "missing entry 'refinementMargin'"),
])
def test_graded_dict_combinations_are_refused(case_dir, lines, text):
    import os
    import shutil
    from silofoam import silodict
    from conftest import ROOT
    src = os.path.join(ROOT, "tutorials", "silo", "twoOrifice", "system")
    shutil.copytree(src, os.path.join(case_dir, "system"))
    path = os.path.join(case_dir, "system", "siloDict")
    text0 = open(path).read()
    text0 = "\n".join(l for l in text0.splitlines()
                      if not l.startswith("preset"))
    with open(path, "w") as f:
        f.write(text0 + "\n" + lines)
    with pytest.raises(GeometryError) as err:
        silodict.read_silo_dict(case_dir)
    assert text in str(err.value)


def tutorial_with(case_dir, tutorial, lines):
    """system and constant of a silo tutorial in case_dir, its siloDict
    resolution (the preset line) replaced by lines."""
    import os
    import shutil
    from conftest import ROOT
    src = os.path.join(ROOT, "tutorials", "silo", tutorial)
    for d in ("system", "constant"):
        shutil.copytree(os.path.join(src, d), os.path.join(case_dir, d))
    path = os.path.join(case_dir, "system", "siloDict")
    text = "\n".join(l for l in open(path).read().splitlines()
                     if not l.startswith("preset"))
    # the numerics go with the lines: the named preset's, or an explicit
    # mesh's scheme (silofoam.case)
    preset = re.search(r"(?m)^preset\s+(\w+);", lines)
    with open(path, "w") as f:
        f.write(text + "\n" + lines)
    from silofoam import case as silofoam_case, presets
    if preset and preset.group(1) in presets.names():
        silofoam_case.set_numerics(case_dir, preset.group(1))
    elif "cellsAcross" in lines or "bulkCellSize" in lines:
        silofoam_case.set_scheme(case_dir, "viscousLimit")


@pytest.mark.parametrize("tutorial,nOrifices", [("twoOrifice", 2),
                                                ("singleOrifice", 1)])
def test_blockmesh_of_graded_dict(case_dir, tutorial, nOrifices):
    """blockMesh builds the graded mesh: hexahedra only, checkMesh OK, the
    outlets have orificeCells faces, the cell count is the geometry's."""
    import os
    import re
    from foamcase import run
    from silofoam import silodict, silomesh
    tutorial_with(case_dir, tutorial, "".join("%s %s;\n" % kv
                                              for kv in GRADED.items()))
    assert silomesh.main([case_dir]) == 0
    run("blockMesh", case_dir, log="log.blockMesh")
    _, out = run("checkMesh", case_dir, log="log.checkMesh")
    assert "Mesh OK." in out
    g = silodict.read_silo_dict(case_dir)
    assert int(re.search(r"hexahedra:\s+(\d+)", out).group(1)) \
        == g.n_cells()
    boundary = open(os.path.join(case_dir, "constant", "polyMesh",
                                 "boundary")).read()
    for name in g.outlet_patches():
        i = boundary.index(name)
        assert int(boundary[i:].split("nFaces")[1].split(";")[0]) == 16


@pytest.mark.parametrize("lines,text", [
    ("preset standard;\norificeCells 20;\n",
     "entry 'orificeCells' with 'preset standard': only a graded preset's"),
    ("preset accurate;\norificeCells 20;\nbulkCellSize 3;\n",
     "give one of 'preset', 'cellsAcross' or the graded entries"),
    ("preset accurate;\norificeCells 20.5;\n",
     "entry 'orificeCells' = 20.5 must be an integer >= 2"),
    # the numerics' entries are refused in siloDict, with their new place
    ("preset accurate;\nnOuterCorrectors 16;\n",
     "entry 'nOuterCorrectors' is a numerical choice and no longer a "
     "siloDict entry: system/fvSolution: PIMPLE { nOuterCorrectors N; }"),
    ("preset fast;\nmaxDeltaT 0.0125;\n",
     "entry 'maxDeltaT' is a numerical choice and no longer a siloDict "
     "entry: system/controlDict: maxDeltaT DT;"),
    ("preset fast;\nddtFluxCorrection full;\n",
     "entry 'ddtFluxCorrection' is a numerical choice and no longer a "
     "siloDict entry: system/fvSolution: PIMPLE { ddtFluxCorrection"),
    ("cellsAcross 128;\nscheme courant;\n",
     "entry 'scheme' is a numerical choice and no longer a siloDict "
     "entry: a case's numerics are the preset it includes"),
])
def test_bad_override_is_refused(case_dir, lines, text):
    """The preset overrides orificeCells only; the numerics' entries that
    siloDict once took are refused, naming where they are set now."""
    test_graded_dict_combinations_are_refused(case_dir, lines, text)


def test_orifice_cells_override_keeps_the_preset_numerics(case_dir):
    """'preset accurate; orificeCells 20;': accurate's numerics (its
    steps and 8 outer iterations, included as they are) on a 20-cell
    orifice (a resolution pair)."""
    import os
    from silofoam import foamdict, presets, silodict, silomesh
    tutorial_with(case_dir, "twoOrifice",
                  "preset accurate;\norificeCells 20;\n")
    g = silodict.read_silo_dict(case_dir)
    assert g.nW == 20 and g.dxOrifice == pytest.approx(9.375 / 20)
    assert g.graded == dict(silodict.GRADED_PRESET, orificeCells=20)
    assert g.label == "accurate, orificeCells 20"
    assert silodict.PRESETS["accurate"]["graded"]["orificeCells"] == 40
    before = {f: open(os.path.join(case_dir, "system", f)).read()
              for f in presets.FILES}
    silomesh.write_mesh_dicts(case_dir)
    for f, text in before.items():
        assert open(os.path.join(case_dir, "system", f)).read() == text
    ctrl = foamdict.read(os.path.join(case_dir, "system", "controlDict"))
    assert ctrl["maxCo"] == 0.5 and ctrl["maxDeltaT"] == 0.025
    pimple = foamdict.read(os.path.join(case_dir, "system",
                                        "fvSolution"))["PIMPLE"]
    assert pimple["nOuterCorrectors"] == 8
    assert presets.changed(case_dir, "accurate") == []


@pytest.mark.parametrize("entries,changed", [
    ({"fvSolution": {"PIMPLE": {"nOuterCorrectors": 16}}},
     [("fvSolution", "PIMPLE/nOuterCorrectors", 16, 8)]),
    ({"controlDict": {"maxDeltaT": 0.00625}},
     [("controlDict", "maxDeltaT", 0.00625, 0.025)]),
    ({"fvSchemes": {"viscousTranspose": {"stabilisation": 0.5}},
      "fvSolution": {"PIMPLE": {"ddtFluxCorrection": "full"}}},
     [("fvSolution", "PIMPLE/ddtFluxCorrection", "full", "none"),
      ("fvSchemes", "viscousTranspose/stabilisation", 0.5, 1)]),
])
def test_an_entry_over_the_preset(case_dir, entries, changed):
    """silofoam.case.set_entries beside the included preset: the entry
    wins, every other entry stays the preset's, and presets.changed
    lists exactly what differs."""
    from silofoam import case as silofoam_case, presets
    tutorial_with(case_dir, "twoOrifice", "preset accurate;\n")
    for file, e in entries.items():
        silofoam_case.set_entries(case_dir, file, e)
    assert presets.changed(case_dir, "accurate") == changed
    own = presets.case_numerics(case_dir)
    for file, keys, got, _ in changed:
        assert presets.lookup(own[file], keys.split("/")) == got


def test_set_entries_replaces_a_line_or_appends(case_dir):
    """A top-level entry the file gives once is replaced in place; one the
    file does not give is appended; a value that does not read is
    refused and nothing is written."""
    import os
    from silofoam import case as silofoam_case, foamdict
    tutorial_with(case_dir, "twoOrifice", "preset accurate;\n")
    path = os.path.join(case_dir, "system", "controlDict")
    silofoam_case.set_entries(case_dir, "controlDict",
                              {"endTime": 3, "maxCo": 0.3})
    text = open(path).read()
    assert len(re.findall(r"(?m)^endTime\s", text)) == 1
    assert "\nendTime             3;" in text
    assert text.rstrip().endswith("maxCo               0.3;")
    d = foamdict.read(path)
    assert d["endTime"] == 3 and d["maxCo"] == 0.3
    with pytest.raises(foamdict.FoamDictError):
        silofoam_case.set_entries(case_dir, "controlDict", {"maxCo": "{"})
    assert open(path).read() == text


@pytest.mark.parametrize("lines,scheme,n_outer", [
    ("preset converged8;\n", "converged", 4),
    ("preset fast;\n", "courant", 4),
    ("preset standard;\n", "viscousLimit", 1),
    ("cellsAcross 128;\nscheme converged;\n", "converged", 4),
    ("cellsAcross 128;\n", "viscousLimit", 1),
    ("preset courant48;\n", "courant", 4),
    ("preset accurate;\n", "courant", 8),
    ("cellsAcross 128;\nscheme courant;\n", "courant", 4),
])
def test_scheme_files(case_dir, lines, scheme, n_outer):
    """The preset's (or, with an explicit mesh, the scheme's: silofoam.case
    set_scheme) controls, PIMPLE entries and numerics, as the tutorials'
    dictionaries read them through #include (foamdict follows it as
    OpenFOAM does)."""
    import os
    from silofoam import case as silofoam_case, foamdict, presets, silomesh
    explicit = re.search(r"(?m)^scheme\s+(\w+);\n", lines)
    tutorial_with(case_dir, "twoOrifice",
                  lines.replace(explicit.group(0), "") if explicit else lines)
    if explicit:
        silofoam_case.set_scheme(case_dir, explicit.group(1))
    silomesh.write_mesh_dicts(case_dir)
    name = presets.check(case_dir, None)
    assert presets.scheme(name) == scheme
    ctrl = foamdict.read(os.path.join(case_dir, "system", "controlDict"))
    solution = foamdict.read(os.path.join(case_dir, "system", "fvSolution"))
    pimple = solution["PIMPLE"]
    gp = foamdict.read(os.path.join(case_dir, "constant",
                                    "granularProperties"))
    schemes = foamdict.read(os.path.join(case_dir, "system", "fvSchemes"))
    vt = schemes["viscousTranspose"]
    face = schemes["interpolationSchemes"]["interpolate(muEff)"]
    face = " ".join(map(str, face)) if isinstance(face, list) else face
    assert schemes["interpolationSchemes"]["default"] == "linear"
    assert vt["type"] == "etaDifference"
    if scheme in ("converged", "courant"):
        assert "maxViscousNo" not in ctrl
        if scheme == "courant":         # maxCo sets dt; 0.025 is a cap
            assert ctrl["maxDeltaT"] == 0.025
            # 0.25 on a uniform mesh (the 192-cell silo needs it), 0.5 on
            # the graded presets (docs/numerics.md "2026-12-19")
            assert ctrl["maxCo"] == ctrl["maxAlphaCo"] == (
                0.25 if "cellsAcross" in lines else 0.5)
            solvers = solution["solvers"]
            assert solvers["U"]["relTol"] == 0.01
            assert solvers["UFinal"]["relTol"] == 0
            assert solvers["UFinal"]["tolerance"] == 1e-6
            assert vt["stabilisationFaces"] == "bulk"
        else:
            assert ctrl["maxDeltaT"] <= 0.0125
            assert vt["stabilisationFaces"] == "all"
        assert pimple["consistent"] == "yes" and pimple["nCorrectors"] == 1
        assert face == "grainHarmonic alpha.grains 0.99"
        assert vt["stabilisation"] == 1
        assert vt["wallTraction"] == (
            "zero" if scheme == "courant" else "cellGradient")
        assert pimple["ddtFluxCorrection"] == (
            "none" if scheme == "courant" else "standard")
    else:
        assert ctrl["maxViscousNo"] == 5 and ctrl["maxDeltaT"] == 0.05
        assert pimple["nCorrectors"] == 3
        assert "consistent" not in pimple
        assert face == "linear"
        assert vt["stabilisation"] == 0
        assert vt["wallTraction"] == "cellGradient"
        assert pimple["ddtFluxCorrection"] == "standard"
    assert pimple["nOuterCorrectors"] == n_outer
    assert pimple["nNonOrthogonalCorrectors"] == 0
    assert gp["dilatancy"] == {"type": "none"}


@pytest.mark.parametrize("cap,outer,eta,cells,angle,warned", [
    ("harmonic", 32, None, None, 30,
     ["16 cells across the orifice of a conical"]),
    ("harmonic", 32, None, 32, 30, []),
    ("min", 32, None, 32, 30, ["etaMaxCap min on a conical hopper"]),
    ("harmonic", 8, None, 32, 30,
     ["8 outer iterations per step on a conical"]),
    ("harmonic", 32, 1, 32, 30,
     ["grain viscosity relaxation 1 between outer"]),
    ("harmonic", 32, 0.5, 32, 30,
     ["grain viscosity relaxation 0.5 between"]),
    # below 30 degrees the loop needs 0.2 (15 degrees circles with 0.3)
    ("harmonic", 32, None, 32, 15,
     ["grain viscosity relaxation 0.3 between outer iterations on a "
      "15-degree"]),
    ("harmonic", 32, 0.2, 32, 15, []),
    ("harmonic", 32, 0.2, 32, 30, []),
])
def test_hopper_warnings(case_dir, cap, outer, eta, cells, angle, warned):
    """silomesh warns a conical hopper of the eta cap, the viscosity
    relaxation and the outer iterations that make its flow rate depend on
    the loop, and of fewer than 32 cells across the orifice, where the
    face flux's smoothing can choose its state (the tutorial's 16 cells;
    with 32, its harmonic cap, nu1 0.3 and 32 iterations get only the
    time-step and grid note; a 15-degree hopper needs nu1 0.2)."""
    import os
    import shutil
    from conftest import ROOT
    from silofoam import case as silofoam_case, hopperadvice, silodict, sweep
    src = os.path.join(ROOT, "tutorials", "silo", "conicalHopper")
    for d in ("system", "constant"):
        shutil.copytree(os.path.join(src, d), os.path.join(case_dir, d))
    sweep.set_eta_max_cap(os.path.join(case_dir, "constant",
                                       "transportProperties"), cap)
    silofoam_case.set_entries(case_dir, "fvSolution",
                              {"PIMPLE": {"nOuterCorrectors": outer}})
    if eta is not None:
        sweep.set_relaxation(os.path.join(case_dir, "system", "fvSolution"),
                             eta)
    if cells is not None:
        with open(os.path.join(case_dir, "system", "siloDict"), "a") as f:
            f.write("orificeCells %d;\n" % cells)
    sweep._edit(os.path.join(case_dir, "system", "siloDict"),
                "hopperHalfAngle", str(angle))
    geo = silodict.read_silo_dict(case_dir)
    assert geo.hopper["angle"] == angle
    assert geo.graded["orificeCells"] == (cells or 16)
    lines = hopperadvice.hopper_warnings(case_dir, geo)
    assert lines[-1].startswith("conical hopper flow rates are not "
                                "converged: with a converged loop")
    # the numbers behind each line are in the docs, not in the message
    assert all(hopperadvice.DOC in line for line in lines)
    assert len(lines) == 1 + len(warned)
    for line, start in zip(lines, warned):
        assert line.startswith(start)


@pytest.mark.parametrize("tutorial,warned", [("conicalHopper", False),
                                             ("cylinder", True)])
def test_hopper_numerics(case_dir, tutorial, warned):
    """A conical hopper's numerics: the courant scheme's entries with the
    exact wall traction and the full flux correction in place of the
    scheme's none (etc/caseDicts/conicalHopper, docs/numerics.md
    "2026-12-20"), which the conicalHopper tutorial includes; a hopper
    made from the cylinder without them is warned, and
    silofoam.case.set_conical_hopper adds them."""
    import os
    from silofoam import case as silofoam_case, hopperadvice, presets, silomesh
    tutorial_with(case_dir, tutorial, "preset fast;\n")
    if tutorial == "cylinder":
        with open(os.path.join(case_dir, "system", "siloDict"), "a") as f:
            f.write("hopperHalfAngle 30;\n")
    geo = silomesh.write_mesh_dicts(case_dir)
    lack = [line for line in hopperadvice.hopper_warnings(case_dir, geo)
            if line.startswith("a conical hopper without its numerics")]
    assert bool(lack) == warned
    if warned:
        silofoam_case.set_conical_hopper(case_dir)
        assert not [line for line in hopperadvice.hopper_warnings(case_dir, geo)
                    if line.startswith("a conical hopper without")]
    own = presets.case_numerics(case_dir)
    assert own["fvSchemes"]["viscousTranspose"] == {
        "type": "etaDifference", "wallTraction": "zero", "stabilisation": 1,
        "stabilisationFaces": "bulk"}
    assert own["fvSchemes"]["interpolationSchemes"]["interpolate(muEff)"] == [
        "grainHarmonic", "alpha.grains", 0.99]
    assert own["fvSolution"]["PIMPLE"]["ddtFluxCorrection"] == "full"
