# SPDX-License-Identifier: GPL-3.0-or-later
"""siloFlowRate on synthetic logs with a known slope.

The grain volume falls as V(t) = V0 - Q t after a start-up transient, and
the outlet flux logs carry Q exactly, so the fit must return Q_hat = Q to
1e-9 relative, the two halves must agree (steady), and the mass balance
must close to round-off.  A log with a drifting rate is flagged unsteady.
"""

import json
import os

import numpy as np
import pytest

from foamcase import write_dict
from silofoam import flowrate

#: The preset of the planar tutorials (their siloDict)
TUTORIAL_PRESET = "accurate"


def write_logs(case, t, V, fluxes):
    os.makedirs(os.path.join(case, "postProcessing", "grainVolume", "0"))
    np.savetxt(os.path.join(case, "postProcessing", "grainVolume", "0",
                            "volFieldValue.dat"),
               np.column_stack([t, V]), header="Time volIntegrate(alpha)")
    for name, f in fluxes.items():
        d = os.path.join(case, "postProcessing", name + "Flux", "0")
        os.makedirs(d)
        np.savetxt(os.path.join(d, "surfaceFieldValue.dat"),
                   np.column_stack([t, f, f]), header="Time sum sum")
    write_dict(os.path.join(case, "constant", "transportProperties"), {
        "phases": "(grains air)",
        "grains": {"transportModel": "muI", "rho": 2.0,
                   "muICoeffs": {"d": 1}},
        "air": {"transportModel": "Newtonian", "nu": 0.1, "rho": 1e-3}})
    write_dict(os.path.join(case, "constant", "g"),
               {"dimensions": "[0 1 -2 0 0 0 0]", "value": "(0 -1 0)"})


def synthetic(Q=12.5, V0=2e4, T=40.0, n=4000, transient=True):
    t = np.linspace(0, T, n + 1)
    rate = np.full_like(t, Q)
    if transient:
        rate += 30 * np.clip(1 - t / 2, 0, None)   # ends at t = 2 < tSkip
    dt = np.diff(t)
    V = V0 - np.concatenate([[0], np.cumsum(dt * rate[1:])])
    return t, V, rate


def test_known_slope(case_dir):
    t, V, rate = synthetic()
    write_logs(case_dir, t, V, {"outletLeft": rate / 2,
                                "outletRight": rate / 2})
    res, _ = flowrate.analyse(case_dir, ["outletLeft", "outletRight"])
    assert res["Q_hat"] == pytest.approx(12.5, rel=1e-9)
    assert res["Q_hat_stderr"] < 1e-9
    assert res["steady"]
    assert res["mass_balance_rel_error"] < 1e-12
    assert res["window"][0] >= flowrate.PAPER_TIME_UNIT
    assert res["mass_rate"] == pytest.approx(2.0 * 12.5, rel=1e-9)


def test_unsteady_is_flagged(case_dir):
    t = np.linspace(0, 40, 4001)
    rate = 10 + 0.2 * t                    # accelerating discharge
    V = 2e4 - np.concatenate([[0], np.cumsum(np.diff(t) * rate[1:])])
    write_logs(case_dir, t, V, {"outlet": rate})
    res, _ = flowrate.analyse(case_dir, ["outlet"])
    assert not res["steady"]


def test_broken_balance_is_reported(case_dir):
    t, V, rate = synthetic(transient=False)
    write_logs(case_dir, t, V, {"outlet": 0.99 * rate})
    res, _ = flowrate.analyse(case_dir, ["outlet"])
    assert res["mass_balance_rel_error"] > 1e-4   # 2.5e-4 expected


def test_cli_writes_json_and_png(case_dir):
    t, V, rate = synthetic()
    write_logs(case_dir, t, V, {"outlet": rate})
    assert flowrate.main([case_dir]) == 0
    with open(os.path.join(case_dir, "flowRate.json")) as f:
        res = json.load(f)
    assert res["Q_hat"] == pytest.approx(12.5, rel=1e-9)
    assert os.path.getsize(os.path.join(case_dir, "flowRate.png")) > 1000


def test_missing_logs_fail_cleanly(case_dir, capsys):
    assert flowrate.main([case_dir]) == 1
    assert "postProcessing/grainVolume" in capsys.readouterr().err


# --- The discretisation error beside the statistical one (orifice-resolving meshes item 5)

def tutorial_copy(tmp_path, name="twoOrifice"):
    import shutil
    from conftest import ROOT
    case = str(tmp_path / name)
    from silofoam import silomesh
    for sub in ("system", "constant"):
        shutil.copytree(os.path.join(ROOT, "tutorials", "silo", name, sub),
                        os.path.join(case, sub))
    silomesh.write_mesh_dicts(case)     # as Allrun does
    return case


@pytest.mark.parametrize("name,orifices", [("twoOrifice", 2),
                                           ("singleOrifice", 1)])
def test_measured_error_of_the_tutorials(tmp_path, name, orifices):
    from silofoam import discretisation
    err = discretisation.measured_error(tutorial_copy(tmp_path, name))
    q, rel, q0, _ = discretisation.MEASURED[(orifices, TUTORIAL_PRESET)]
    assert err["relative"] == rel == round(q / q0 - 1, 3)
    assert err["orifices"] == orifices
    assert err["preset"] == TUTORIAL_PRESET
    assert err["source"] == "docs/accuracy.md"


@pytest.mark.parametrize("n_outer,measured", [(None, True), (4, False)])
def test_accurate_preset_is_measured_with_its_outer_iterations(
        tmp_path, n_outer, measured):
    """accurate is the courant scheme with 8 outer iterations (40 cells
    across an orifice): measured as written, not measured with the
    scheme's 4 forced back."""
    from silofoam import case as silofoam_case, discretisation, silomesh
    case = tutorial_copy(tmp_path)
    silofoam_case.set_preset(case, "accurate")
    silomesh.write_mesh_dicts(case)
    if n_outer:
        silofoam_case.set_entries(case, "fvSolution",
                                  {"PIMPLE": {"nOuterCorrectors": n_outer}})
    err = discretisation.measured_error(case)
    if measured:
        assert err["preset"] == "accurate"
        assert err["relative"] == discretisation.MEASURED[(2, "accurate")][1]
    else:
        assert err["relative"] is None
        assert "nOuterCorrectors = 4" in err["note"], err["note"]


@pytest.mark.parametrize("file,old,new,why", [
    ("system/siloDict", "separation      18.75;", "separation      9.375;",
     "separation = 9.375"),
    ("system/siloDict", "preset          %s;" % TUTORIAL_PRESET,
     "cellsAcross 96;",
     "no measured preset"),
    ("system/siloDict", "preset          %s;" % TUTORIAL_PRESET,
     "preset          %s;\norificeCells 20;" % TUTORIAL_PRESET,
     "orificeCells 20 instead of the preset's"),
    ("system/siloDict", "preset          %s;" % TUTORIAL_PRESET,
     "preset          %s;\nnOuterCorrectors 16;" % TUTORIAL_PRESET,
     "siloDict: entry 'nOuterCorrectors' is a numerical choice"),
    ("system/controlDict", "presets/accurate/controlDict",
     "presets/fast/controlDict",
     "has 'preset accurate;' but system/controlDict includes preset 'fast'"),
    ("constant/transportProperties", "etaMax      1800;", "etaMax      300;",
     "etaMax = 300"),
    ("system/controlDict", "adjustTimeStep  yes;",
     "adjustTimeStep  yes;\nmaxDeltaT 0.0125;",
     "controlDict maxDeltaT = 0.0125, not the preset's 0.025"),
    ("system/fvSolution", "PIMPLE\n{\n",
     "PIMPLE\n{\n    nOuterCorrectors 3;\n",
     "fvSolution PIMPLE/nOuterCorrectors = 3, not the preset's 8"),
    ("system/fvSchemes", 'etc/caseDicts/silo/fvSchemes"\n',
     'etc/caseDicts/silo/fvSchemes"\n'
     "interpolationSchemes { interpolate(muEff) linear; }\n",
     "interpolationSchemes/interpolate(muEff) = linear, not the preset's "
     "['grainHarmonic', 'alpha.grains', 0.99]"),
    ("system/fvSchemes", 'etc/caseDicts/silo/fvSchemes"\n',
     'etc/caseDicts/silo/fvSchemes"\n'
     "viscousTranspose { stabilisationFaces all; }\n",
     "viscousTranspose/stabilisationFaces = all"),
    ("system/fvSolution", "PIMPLE\n{\n",
     "PIMPLE\n{\n    ddtFluxCorrection standard;\n",
     "PIMPLE/ddtFluxCorrection = standard"),
    ("system/fvSolution", 'etc/caseDicts/silo/fvSolution"\n',
     'etc/caseDicts/silo/fvSolution"\n'
     "solvers { UFinal { solver PBiCGStab; preconditioner DILU; "
     "tolerance 1e-9; relTol 0; } }\n",
     "solvers/UFinal/tolerance = 1e-09"),
])
def test_changed_case_is_not_measured(tmp_path, file, old, new, why):
    from silofoam import discretisation
    case = tutorial_copy(tmp_path)
    path = os.path.join(case, file)
    with open(path) as f:
        s = f.read()
    assert old in s, (file, old)
    with open(path, "w") as f:
        f.write(s.replace(old, new))
    err = discretisation.measured_error(case)
    assert err["relative"] is None
    assert why in err["note"], err["note"]


def test_flow_rate_reports_the_discretisation_error(tmp_path, capsys):
    import shutil
    from conftest import ROOT
    case = tutorial_copy(tmp_path)
    t, V, rate = synthetic()
    write_logs(case, t, V, {"outletLeft": rate / 2,     # (and writes a
                            "outletRight": rate / 2})   # transportProperties)
    shutil.copy(os.path.join(ROOT, "tutorials", "silo", "twoOrifice",
                             "constant", "transportProperties"),
                os.path.join(case, "constant"))
    from silofoam import discretisation
    assert flowrate.main([case, "--skip", "10"]) == 0
    out = capsys.readouterr().out
    _, rel, q0, dq0 = discretisation.MEASURED[(2, TUTORIAL_PRESET)]
    assert "statistical error; discretisation error %+.1f %% against the " \
        "grid limit %.1f ± %.1f (preset %s" \
        % (100 * rel, q0, dq0, TUTORIAL_PRESET) \
        in out
    with open(os.path.join(case, "flowRate.json")) as f:
        assert json.load(f)["discretisation_error"]["relative"] == rel
