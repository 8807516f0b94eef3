# SPDX-License-Identifier: GPL-3.0-or-later
"""silofoam.patchtypes edits the patch types of a boundary file."""



from silofoam import patchtypes

BOUNDARY = """FoamFile { version 2.0; format ascii; class polyBoundaryMesh;
object boundary; }
3
(
    frontAndBack
    {
        type            patch;
        physicalType    patch;
        nFaces          4;
        startFace       10;
    }
    walls
    {
        type            patch;
        inGroups        List<word> 1(patch);
        nFaces          2;
        startFace       14;
    }
    outlet
    {
        type            patch;
        nFaces          1;
        startFace       16;
    }
)
"""


def test_set_types(tmp_path):
    d = tmp_path / "constant" / "polyMesh"
    d.mkdir(parents=True)
    (d / "boundary").write_text(BOUNDARY)
    assert patchtypes.main([str(tmp_path), "frontAndBack=empty",
                            "walls=wall"]) == 0
    text = (d / "boundary").read_text()
    fb = text[text.index("frontAndBack"):text.index("walls")]
    w = text[text.index("walls"):text.index("outlet")]
    out = text[text.index("outlet"):]
    assert "type            empty;" in fb and "physicalType    empty;" in fb
    assert "type            wall;" in w and "inGroups" not in w
    assert "type            patch;" in out
    assert "nFaces          4;" in fb


def test_unknown_patch_is_an_error(tmp_path, capsys):
    d = tmp_path / "constant" / "polyMesh"
    d.mkdir(parents=True)
    (d / "boundary").write_text(BOUNDARY)
    assert patchtypes.main([str(tmp_path), "wals=wall"]) == 1
    assert "no patch 'wals'" in capsys.readouterr().err
