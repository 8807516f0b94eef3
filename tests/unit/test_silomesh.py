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
