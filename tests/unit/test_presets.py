# SPDX-License-Identifier: GPL-3.0-or-later
"""The numerics presets, etc/caseDicts/presets/<name>/: one folder per
silomesh preset, each file readable, and each scheme's values as
docs/numerics.md "Discretisation" gives them."""

import os

import pytest

from silofoam import foamdict, presets, silodict


def test_one_folder_per_mesh_preset():
    assert set(presets.names()) == set(silodict.PRESETS)
    for name in presets.names():
        for file in presets.FILES:
            assert os.path.isfile(presets.path(name, file)), (name, file)


#: (scheme, PIMPLE nOuterCorrectors, consistent, ddtFluxCorrection, face
#: viscosity, wallTraction, stabilisation, stabilisationFaces)
SCHEMES = {
    "viscousLimit": (1, None, "standard", "linear", "cellGradient", 0,
                     "all"),
    "converged": (4, "yes", "standard", "grainHarmonic alpha.grains 0.99",
                  "cellGradient", 1, "all"),
    "courant": (4, "yes", "none", "grainHarmonic alpha.grains 0.99",
                "zero", 1, "bulk"),
}


@pytest.mark.parametrize("name", sorted(silodict.PRESETS))
def test_preset_numerics(name):
    """Each preset reads (its scheme's files included) and carries its
    scheme's entries; accurate has 8 outer iterations, the viscous-limit
    presets a viscous-number limit, the courant presets maxDeltaT 0.025
    with maxCo 0.5."""
    scheme = presets.scheme(name)
    outer, consistent, ddt, face, traction, stab, faces = SCHEMES[scheme]
    n = presets.numerics(name)
    pimple = n["fvSolution"]["PIMPLE"]
    assert pimple["nOuterCorrectors"] == (8 if name == "accurate" else outer)
    assert pimple.get("consistent") == consistent
    assert pimple["ddtFluxCorrection"] == ddt
    assert presets.face_viscosity(name) == face
    vt = n["fvSchemes"]["viscousTranspose"]
    assert (vt["type"], vt["wallTraction"], vt["stabilisation"],
            vt["stabilisationFaces"]) == ("etaDifference", traction, stab,
                                          faces)
    ctrl = n["controlDict"]
    assert ctrl["maxCo"] == ctrl["maxAlphaCo"] == 0.5
    assert ("maxViscousNo" in ctrl) == (scheme == "viscousLimit")
    if scheme == "courant":
        assert ctrl["maxDeltaT"] == 0.025
        assert n["fvSolution"]["solvers"]["UFinal"] == dict(
            n["fvSolution"]["solvers"]["U"], relTol=0)


def test_include_expands_the_environment(tmp_path, monkeypatch):
    """foamdict expands $VAR and ${VAR} in an #include as OpenFOAM does;
    an unset variable is an error that names it (SILOFOAM_DIR falls back
    to the tree the package belongs to)."""
    (tmp_path / "inc").write_text("a 1;\n")
    monkeypatch.setenv("SILO_TEST_DIR", str(tmp_path))
    assert foamdict.parse('#include "$SILO_TEST_DIR/inc"\nb 2;\n',
                          base=str(tmp_path)) == {"a": 1, "b": 2}
    assert foamdict.parse('#include "${SILO_TEST_DIR}/inc"\n',
                          base=str(tmp_path)) == {"a": 1}
    monkeypatch.delenv("SILO_TEST_DIR")
    with pytest.raises(foamdict.FoamDictError, match=r"\$SILO_TEST_DIR is "
                       "not set"):
        foamdict.parse('#include "$SILO_TEST_DIR/inc"\n', base=str(tmp_path))
    monkeypatch.delenv("SILOFOAM_DIR", raising=False)
    assert foamdict.parse(
        '#include "$SILOFOAM_DIR/etc/caseDicts/presets/fast/controlDict"\n',
        base=str(tmp_path))["maxDeltaT"] == 0.025


def test_two_presets_in_one_case_are_refused(tmp_path):
    import shutil
    from conftest import ROOT
    case = str(tmp_path / "c")
    shutil.copytree(os.path.join(ROOT, "tutorials", "silo", "twoOrifice"),
                    case)
    path = os.path.join(case, "system", "fvSchemes")
    with open(path, "a") as f:
        f.write(presets.include_line("fast", "fvSchemes") + "\n")
    with pytest.raises(presets.PresetError, match="includes the presets "
                       "accurate and fast"):
        presets.included(case)


def test_the_user_guide_lists_every_silo_dict_entry():
    """docs/user-guide.md's siloDict table names every entry silodict
    accepts, and no other."""
    import re
    from conftest import ROOT
    from silofoam import silodict
    text = open(os.path.join(ROOT, "docs", "user-guide.md")).read()
    table = text[text.index("### system/siloDict"):
                 text.index("### Where each numerical choice lives")]
    listed = set()
    for row in table.splitlines():
        if row.startswith("| `"):
            listed |= set(re.findall(r"`(\w+)`", row.split("|")[1]))
    assert listed == set(silodict.KEYS)


def test_replace_entry_drops_the_preset_s_sub_dictionary(tmp_path):
    """case.replace_entry writes '#remove key' and the new entry:
    viscousTranspose { type none; } replaces the preset's model as a
    whole (merged, the none model would refuse the preset's wallTraction);
    foamdict reads #remove as OpenFOAM does."""
    import shutil
    from conftest import ROOT
    from silofoam import case as silofoam_case
    case = str(tmp_path / "c")
    shutil.copytree(os.path.join(ROOT, "tutorials", "silo", "twoOrifice"),
                    case)
    silofoam_case.replace_entry(case, "fvSchemes", "viscousTranspose",
                                {"type": "none"})
    schemes = presets.case_numerics(case)["fvSchemes"]
    assert schemes["viscousTranspose"] == {"type": "none"}
    assert schemes["interpolationSchemes"]["default"] == "linear"
    assert foamdict.parse("a 1; b { c 2; }\n#remove (a b)\nd 3;\n") == {
        "d": 3}
