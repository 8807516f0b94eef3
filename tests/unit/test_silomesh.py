# SPDX-License-Identifier: GPL-3.0-or-later
"""Silo geometry from siloDict: orifice edges on cell faces, clear errors
for silos that cannot be built."""

import pytest

from silofoam.silomesh import GeometryError, SiloGeometry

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
    from silofoam import silomesh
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
    g = silomesh.read_silo_dict(case_dir)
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
    from silofoam import silomesh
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
        silomesh.read_silo_dict(case_dir)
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
    with open(path, "w") as f:
        f.write(text + "\n" + lines)


@pytest.mark.parametrize("tutorial,nOrifices", [("twoOrifice", 2),
                                                ("singleOrifice", 1)])
def test_blockmesh_of_graded_dict(case_dir, tutorial, nOrifices):
    """blockMesh builds the graded mesh: hexahedra only, checkMesh OK, the
    outlets have orificeCells faces, the cell count is the geometry's."""
    import os
    import re
    from foamcase import run
    from silofoam import silomesh
    tutorial_with(case_dir, tutorial, "".join("%s %s;\n" % kv
                                              for kv in GRADED.items()))
    assert silomesh.main([case_dir]) == 0
    run("blockMesh", case_dir, log="log.blockMesh")
    _, out = run("checkMesh", case_dir, log="log.checkMesh")
    assert "Mesh OK." in out
    g = silomesh.read_silo_dict(case_dir)
    assert int(re.search(r"hexahedra:\s+(\d+)", out).group(1)) \
        == g.n_cells()
    boundary = open(os.path.join(case_dir, "constant", "polyMesh",
                                 "boundary")).read()
    for name in g.outlet_patches():
        i = boundary.index(name)
        assert int(boundary[i:].split("nFaces")[1].split(";")[0]) == 16


@pytest.mark.parametrize("lines,text", [
    ("preset fast;\nscheme converged;\n", "entry 'scheme' with 'preset fast'"),
    ("cellsAcross 128;\nscheme piso;\n", "entry 'scheme' = 'piso'; allowed: "
     "viscousLimit, converged, courant"),
])
def test_bad_scheme_is_refused(case_dir, lines, text):
    test_graded_dict_combinations_are_refused(case_dir, lines, text)


@pytest.mark.parametrize("lines,text", [
    ("preset standard;\norificeCells 20;\n",
     "entry 'orificeCells' with 'preset standard': only a graded preset's"),
    ("preset accurate;\norificeCells 20;\nbulkCellSize 3;\n",
     "give one of 'preset', 'cellsAcross' or the graded entries"),
    ("preset accurate;\norificeCells 20.5;\n",
     "entry 'orificeCells' = 20.5 must be an integer >= 2"),
    ("preset standard;\nnOuterCorrectors 8;\n",
     "entry 'nOuterCorrectors' with the viscousLimit scheme (preset "
     "standard)"),
    ("preset accurate;\nnOuterCorrectors 1;\n",
     "entry 'nOuterCorrectors' = 1 must be an integer >= 2"),
    ("preset accurate;\nnOuterCorrectors 8.5;\n",
     "entry 'nOuterCorrectors' = 8.5 must be an integer >= 2"),
    ("preset standard;\nmaxDeltaT 0.01;\n",
     "entry 'maxDeltaT' with the viscousLimit scheme (preset standard)"),
    ("preset accurate;\nmaxDeltaT 0.05;\n",
     "entry 'maxDeltaT' = 0.05; allowed: (0, 0.025]"),
    ("preset fast;\nmaxDeltaT 0;\n",
     "entry 'maxDeltaT' = 0; allowed: (0, 0.025]"),
    ("preset fast;\nmaxDeltaT small;\n",
     "entry 'maxDeltaT' = 'small'; allowed: (0, 0.025]"),
    ("preset fast;\nddtFluxCorrection Full;\n",
     "entry 'ddtFluxCorrection' = 'Full'; allowed: standard, full, none"),
])
def test_bad_override_is_refused(case_dir, lines, text):
    """The preset overrides orificeCells, nOuterCorrectors and
    maxDeltaT."""
    test_graded_dict_combinations_are_refused(case_dir, lines, text)


def test_orifice_cells_override_keeps_the_preset_scheme(case_dir):
    """'preset accurate; orificeCells 20;': accurate's scheme, steps and
    8 outer iterations on a 20-cell orifice (a resolution pair)."""
    import os
    from silofoam import foamdict, silomesh
    tutorial_with(case_dir, "twoOrifice",
                  "preset accurate;\norificeCells 20;\n")
    g = silomesh.read_silo_dict(case_dir)
    assert g.nW == 20 and g.dxOrifice == pytest.approx(9.375 / 20)
    assert g.controls["graded"] == dict(silomesh.GRADED_PRESET,
                                        orificeCells=20)
    assert silomesh.PRESETS["accurate"]["graded"]["orificeCells"] == 40
    silomesh.write_case_dicts(case_dir)
    ctrl = foamdict.read(os.path.join(case_dir, "system", "presetControls"))
    assert ctrl["maxCo"] == 0.5 and ctrl["maxDeltaT"] == 0.025
    pimple = foamdict.read(os.path.join(case_dir, "system",
                                        "fvSolution"))["PIMPLE"]
    assert pimple["nOuterCorrectors"] == 8
    assert "preset accurate, orificeCells 20" in open(os.path.join(
        case_dir, "system", "presetSolution")).read()


@pytest.mark.parametrize("lines,n_outer,name", [
    ("preset accurate;\nnOuterCorrectors 16;\n", 16,
     "preset accurate, nOuterCorrectors 16"),
    ("preset fast;\norificeCells 24;\nnOuterCorrectors 8;\n", 8,
     "preset fast, orificeCells 24, nOuterCorrectors 8"),
    ("orificeCells 16;\nbulkCellSize 3.125;\nrefinementMargin 9.375;\n"
     "expansionRatio 1.15;\nscheme courant;\nnOuterCorrectors 12;\n", 12,
     "preset custom, nOuterCorrectors 12"),
])
def test_outer_iteration_override(case_dir, lines, n_outer, name):
    """'nOuterCorrectors N' beside a preset or an explicit courant mesh:
    the same scheme, mesh and steps with N outer iterations (the hopper's
    count study, docs/numerics.md "2026-12-20")."""
    import os
    from silofoam import foamdict, silomesh
    tutorial_with(case_dir, "twoOrifice", lines)
    silomesh.write_case_dicts(case_dir)
    pimple = foamdict.read(os.path.join(case_dir, "system",
                                        "fvSolution"))["PIMPLE"]
    assert pimple["nOuterCorrectors"] == n_outer
    assert pimple["nCorrectors"] == 1 and pimple["consistent"] == "yes"
    assert name in open(os.path.join(case_dir, "system",
                                     "presetSolution")).read()
    ctrl = foamdict.read(os.path.join(case_dir, "system", "presetControls"))
    assert ctrl["maxCo"] == 0.5 and ctrl["maxDeltaT"] == 0.025


def test_time_step_override(case_dir):
    """'maxDeltaT DT' beside a preset (with its other override): the
    preset's mesh, scheme and outer iterations, a smaller largest step
    (the hopper's time-step study, docs/numerics.md "2026-12-20")."""
    import os
    from silofoam import foamdict, silomesh
    tutorial_with(case_dir, "twoOrifice", "preset accurate;\n"
                  "orificeCells 16;\nmaxDeltaT 0.00625;\n"
                  "nOuterCorrectors 16;\n")
    silomesh.write_case_dicts(case_dir)
    ctrl = foamdict.read(os.path.join(case_dir, "system", "presetControls"))
    assert ctrl["maxCo"] == 0.5 and ctrl["maxDeltaT"] == 0.00625
    text = open(os.path.join(case_dir, "system", "presetControls")).read()
    assert "preset accurate, orificeCells 16, nOuterCorrectors 16, " \
        "maxDeltaT 0.00625" in text, text
    pimple = foamdict.read(os.path.join(case_dir, "system",
                                        "fvSolution"))["PIMPLE"]
    assert pimple["nOuterCorrectors"] == 16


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
    """silomesh writes the preset's (or the explicit scheme's) controls,
    PIMPLE entries and numerics; the tutorials' dictionaries read them
    through #include (foamdict follows it as OpenFOAM does)."""
    import os
    from silofoam import foamdict, silomesh
    tutorial_with(case_dir, "twoOrifice", lines)
    silomesh.write_case_dicts(case_dir)
    ctrl = foamdict.read(os.path.join(case_dir, "system", "presetControls"))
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
    from silofoam import silomesh, sweep
    src = os.path.join(ROOT, "tutorials", "silo", "conicalHopper")
    for d in ("system", "constant"):
        shutil.copytree(os.path.join(src, d), os.path.join(case_dir, d))
    sweep.set_eta_max_cap(os.path.join(case_dir, "constant",
                                       "transportProperties"), cap)
    sweep._edit(os.path.join(case_dir, "system", "siloDict"),
                "nOuterCorrectors", str(outer))
    if eta is not None:
        sweep.set_relaxation(os.path.join(case_dir, "system", "fvSolution"),
                             eta)
    if cells is not None:
        with open(os.path.join(case_dir, "system", "siloDict"), "a") as f:
            f.write("orificeCells %d;\n" % cells)
    sweep._edit(os.path.join(case_dir, "system", "siloDict"),
                "hopperHalfAngle", str(angle))
    geo = silomesh.read_silo_dict(case_dir)
    assert geo.hopper["angle"] == angle
    assert geo.graded["orificeCells"] == (cells or 16)
    lines = silomesh.hopper_warnings(case_dir, geo)
    assert lines[-1].startswith("conical hopper flow rates are not "
                                "converged: with the viscosity relaxed")
    assert len(lines) == 1 + len(warned)
    for line, start in zip(lines, warned):
        assert line.startswith(start)


@pytest.mark.parametrize("lines,ddt", [("", "full"),
                                       ("ddtFluxCorrection none;\n", "none")])
def test_hopper_numerics(case_dir, lines, ddt):
    """A conical hopper's presetSchemes and presetSolution: the courant
    scheme's entries with the exact wall traction and the full flux
    correction in place of the scheme's none (docs/numerics.md
    "2026-12-20"), or siloDict's ddtFluxCorrection where it gives one;
    each entry once."""
    import os
    import re
    from silofoam import foamdict, silomesh
    tutorial_with(case_dir, "conicalHopper", "preset fast;\n" + lines)
    silomesh.write_case_dicts(case_dir)
    schemes = foamdict.read(os.path.join(case_dir, "system", "presetSchemes"))
    assert schemes["viscousTranspose"] == {
        "type": "etaDifference", "wallTraction": "zero", "stabilisation": 1,
        "stabilisationFaces": "bulk"}
    assert schemes["interpolationSchemes"]["interpolate(muEff)"] == [
        "grainHarmonic", "alpha.grains", 0.99]
    path = os.path.join(case_dir, "system", "presetSolution")
    assert foamdict.read(path)["ddtFluxCorrection"] == ddt
    assert len(re.findall(r"(?m)^ddtFluxCorrection\s", open(path).read())) \
        == 1
