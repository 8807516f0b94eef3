# SPDX-License-Identifier: GPL-3.0-or-later
"""Sweep tool: Beverloo fit on synthetic data, case set-up and Slurm
emission (nothing is run)."""

import os
import re

import numpy as np
import pytest

from silofoam import sweep
from silofoam.foamdict import read


def test_beverloo_fit_recovers_parameters():
    W = np.array([4.6875, 7.03125, 9.375, 14.0625, 18.75])
    Q = 0.9 * (W - 1.8) ** 1.5
    C, dC, k, dk = sweep.beverloo_fit(W, Q)
    assert C == pytest.approx(0.9, rel=1e-6)
    assert k == pytest.approx(1.8, rel=1e-6)


def test_free_exponent_fit_recovers_parameters():
    D = np.array([7.03125, 9.375, 11.71875, 14.0625, 18.75])
    Q = 0.6 * (D - 1.3) ** 2.5
    free = sweep.beverloo_fit_free(D, Q, 2.5)
    assert free["n"] == pytest.approx(2.5, abs=1e-4)
    assert free["k"] == pytest.approx(1.3, abs=1e-3)
    # and from the planar exponent as the start: the data decide
    assert sweep.beverloo_fit_free(D, Q, 1.5)["n"] == pytest.approx(2.5,
                                                                   abs=1e-3)


def test_cylinder_sweep_sets_up_cases(tmp_path):
    top = str(tmp_path / "cyl")
    assert sweep.main(["cylinder", "--values", "9.375", "--dir", top,
                       "--preset", "fast", "--emit-slurm"]) == 0
    silo = read(os.path.join(top, "orificeWidth_9.375", "system",
                             "siloDict"))
    assert silo["geometry"] == "axisymmetric"
    assert silo["orificeWidth"] == 9.375 and silo["preset"] == "fast"


def test_hopper_sweep_sets_up_cases(tmp_path):
    """The half-angle sweep of the conical hopper: each case's siloDict
    has its angle, and the job meshes with silomesh --mesh (the
    structured grid, gmshToFoam and extrudeMesh, not blockMesh)."""
    top = str(tmp_path / "hop")
    assert sweep.main(["hopper", "--values", "15,45", "--dir", top,
                       "--preset", "fast", "--emit-slurm"]) == 0
    for angle in (15, 45):
        case = os.path.join(top, "hopperHalfAngle_%g" % angle)
        silo = read(os.path.join(case, "system", "siloDict"))
        assert silo["hopperHalfAngle"] == angle
        assert os.path.exists(os.path.join(case, "system", "hopper.msh"))
    script = open(os.path.join(top, "slurm.sh")).read()
    assert "silomesh . --mesh" in script and "blockMesh" not in script


def test_emit_slurm_sets_up_cases(tmp_path):
    top = str(tmp_path / "bev")
    assert sweep.main(["beverloo", "--values", "4.6875,9.375", "--dir", top,
                       "--friction", "high", "--emit-slurm"]) == 0
    script = open(os.path.join(top, "slurm.sh")).read()
    assert "#SBATCH --array=0-1" in script
    case = os.path.join(top, "orificeWidth_9.375")
    silo = read(os.path.join(case, "system", "siloDict"))
    assert silo["orificeWidth"] == 9.375 and silo["nOrifices"] == 1
    tp = read(os.path.join(case, "constant", "transportProperties"))
    assert tp["grains"]["muICoeffs"]["mu_s"] == 0.77
    assert tp["grains"]["muICoeffs"]["dmu"] == 0.58


def test_orifice_cells_sets_up_a_resolution_pair(tmp_path):
    """--orifice-cells: the preset's scheme with other orifice cells, in
    a sweep folder of its own name; not with --cells."""
    assert sweep.main(["beverloo", "--values", "9.375", "--preset",
                       "accurate", "--orifice-cells", "20", "--emit-slurm",
                       "--dir", str(tmp_path / "bev")]) == 0
    silo = read(str(tmp_path / "bev" / "orificeWidth_9.375" / "system" /
                    "siloDict"))
    assert silo["preset"] == "accurate" and silo["orificeCells"] == 20
    with pytest.raises(SystemExit):
        sweep.main(["beverloo", "--cells", "128", "--orifice-cells", "20",
                    "--emit-slurm", "--dir", str(tmp_path / "bad")])


def test_outer_iterations_set_up_cases(tmp_path):
    """--outer-iterations N: fvSolution PIMPLE nOuterCorrectors N over the
    included preset's, and a folder of its own name; refused below 2 and
    with a viscous-limit preset."""
    top = str(tmp_path / "hop")
    assert sweep.main(["hopper", "--values", "30", "--preset", "accurate",
                       "--orifice-cells", "24", "--outer-iterations", "16",
                       "--emit-slurm", "--dir", top]) == 0
    case = os.path.join(top, "hopperHalfAngle_30")
    silo = read(os.path.join(case, "system", "siloDict"))
    assert silo["orificeCells"] == 24 and "nOuterCorrectors" not in silo
    pimple = read(os.path.join(case, "system", "fvSolution"))["PIMPLE"]
    assert pimple["nOuterCorrectors"] == 16
    assert "--job-name=hopper_accurate_n24_outer16" in open(
        os.path.join(top, "slurm.sh")).read()
    for bad in (["--preset", "accurate", "--outer-iterations", "1"],
                ["--preset", "standard", "--outer-iterations", "8"]):
        with pytest.raises(SystemExit):
            sweep.main(["hopper", "--values", "30", "--emit-slurm",
                        "--dir", str(tmp_path / "bad")] + bad)


def test_max_delta_t_sets_up_cases(tmp_path, capsys):
    """--max-delta-t DT: controlDict maxDeltaT DT over the included
    preset's, and a folder suffix; refused above the preset's own step and
    with a viscous-limit preset."""
    top = str(tmp_path / "hop")
    assert sweep.main(["hopper", "--values", "30", "--preset", "accurate",
                       "--orifice-cells", "16", "--outer-iterations", "8",
                       "--max-delta-t", "0.0125", "--emit-slurm",
                       "--dir", top]) == 0
    case = os.path.join(top, "hopperHalfAngle_30")
    from silofoam import presets
    assert ("controlDict", "maxDeltaT", 0.0125, 0.025) in presets.changed(
        case, "accurate")
    assert read(os.path.join(case, "system", "controlDict"))[
        "maxDeltaT"] == 0.0125
    assert read(os.path.join(case, "system", "fvSolution"))["PIMPLE"][
        "nOuterCorrectors"] == 8
    assert "--job-name=hopper_accurate_n16_outer8_dt0.0125" in open(
        os.path.join(top, "slurm.sh")).read()
    for bad, why in ((["--preset", "accurate", "--max-delta-t", "0.05"],
                      "--max-delta-t 0.05: must lie in (0, 0.025]"),
                     (["--preset", "standard", "--max-delta-t", "0.01"],
                      "its scheme is viscousLimit")):
        with pytest.raises(SystemExit):
            sweep.main(["hopper", "--values", "30", "--emit-slurm",
                        "--dir", str(tmp_path / "bad")] + bad)
        assert why in capsys.readouterr().err


def test_eta_max_option(tmp_path, capsys):
    """--eta-max E: etaMax E in transportProperties, in a folder suffixed
    _etaMaxE (a sweep at another cap never shares the default's cases);
    refused at E <= 0."""
    top = str(tmp_path / "dip")
    assert sweep.main(["dip", "--values", "9.375", "--preset", "fast",
                       "--eta-max", "600", "--emit-slurm", "--dir",
                       top]) == 0
    tp = read(os.path.join(top, "separation_9.375", "constant",
                           "transportProperties"))
    assert tp["grains"]["muICoeffs"]["etaMax"] == 600
    assert "--job-name=dip_medium_etaMax600" in open(
        os.path.join(top, "slurm.sh")).read()
    with pytest.raises(SystemExit):
        sweep.main(["dip", "--values", "9.375", "--eta-max", "0",
                    "--emit-slurm", "--dir", str(tmp_path / "bad")])
    assert "--eta-max 0: must be > 0" in capsys.readouterr().err
    assert not os.path.exists(str(tmp_path / "bad"))


def test_emit_slurm_refuses_a_case_of_another_window(tmp_path, capsys):
    """A finished case fitted over another window would be kept as it is
    by the Slurm script: --emit-slurm refuses before writing it."""
    top = str(tmp_path / "dip")
    case = os.path.join(top, "separation_9.375")
    os.makedirs(case)
    with open(os.path.join(case, "flowRate.json"), "w") as f:
        f.write('{"Q_hat": 60.0, "window": [8.0, 16.0]}')
    with pytest.raises(SystemExit):
        sweep.main(["dip", "--values", "9.375", "--preset", "fast",
                    "--end-time", "40", "--skip", "32", "--emit-slurm",
                    "--dir", top])
    err = capsys.readouterr().err
    assert "fitted over t = 8 ... 16, not t = 32 ... 40" in err, err
    assert "the Slurm script would keep it" in err
    assert not os.path.exists(os.path.join(top, "slurm.sh"))


def test_eta_relaxation_option(tmp_path, capsys):
    """--eta-relaxation W: fvSolution relaxationFactors fields nu1 W beside
    the equations' 1, in a folder suffixed _etaRelaxW; W = 1 takes the
    conical hopper tutorial's 0.3 out; with --coulomb-wall the equations'
    entry goes and the tutorial's nu1 stays; refused outside (0, 1]."""
    def relaxation(top):
        return read(os.path.join(top, "hopperHalfAngle_30", "system",
                                 "fvSolution")).get("relaxationFactors")
    top = str(tmp_path / "tutorial")
    hopper = ["hopper", "--values", "30", "--preset", "fast", "--emit-slurm",
              "--dir"]
    assert sweep.main(hopper + [top]) == 0
    assert relaxation(top) == {"fields": {"nu1": 0.3},
                               "equations": {'".*"': 1}}
    top = str(tmp_path / "half")
    assert sweep.main(hopper + [top, "--eta-relaxation", "0.5"]) == 0
    assert relaxation(top) == {"fields": {"nu1": 0.5},
                               "equations": {'".*"': 1}}
    assert "--job-name=hopper_etaRelax0.5" in open(
        os.path.join(top, "slurm.sh")).read()
    top = str(tmp_path / "none")
    assert sweep.main(hopper + [top, "--eta-relaxation", "1"]) == 0
    assert relaxation(top) == {"equations": {'".*"': 1}}
    top = str(tmp_path / "coulomb")
    assert sweep.main(hopper + [top, "--coulomb-wall", "0.3"]) == 0
    assert relaxation(top) == {"fields": {"nu1": 0.3}}
    for bad in ("0", "1.5"):
        with pytest.raises(SystemExit):
            sweep.main(hopper + [str(tmp_path / "bad"), "--eta-relaxation",
                                 bad])
        assert "must lie in (0, 1]" in capsys.readouterr().err
    assert not os.path.exists(str(tmp_path / "bad"))


def test_hopper_sweep_relaxes_a_steep_cone_by_what_it_needs(tmp_path,
                                                             capsys):
    """Without --eta-relaxation a hopper sweep relaxes each case's
    viscosity by what its half-angle needs: the tutorial's 0.3 from 30
    degrees, 0.2 below (hopperadvice.hopper_eta_relaxation; 15 degrees
    circles with 0.3), and says so; an explicit W holds at every angle."""
    def nu1(top, angle):
        return read(os.path.join(top, "hopperHalfAngle_%g" % angle, "system",
                                 "fvSolution"))["relaxationFactors"][
                                     "fields"]["nu1"]
    top = str(tmp_path / "default")
    assert sweep.main(["hopper", "--values", "15,30", "--preset", "fast",
                       "--emit-slurm", "--dir", top]) == 0
    assert (nu1(top, 15), nu1(top, 30)) == (0.2, 0.3)
    out = capsys.readouterr().out
    assert "hopperHalfAngle 15: the viscosity relaxed by 0.2" in out
    assert "hopperHalfAngle 30:" not in out
    top = str(tmp_path / "given")
    assert sweep.main(["hopper", "--values", "15,30", "--preset", "fast",
                       "--eta-relaxation", "0.3", "--emit-slurm", "--dir",
                       top]) == 0
    assert (nu1(top, 15), nu1(top, 30)) == (0.3, 0.3)


def test_eta_max_cap_option(tmp_path):
    """--eta-max-cap harmonic: muICoeffs etaMaxCap harmonic beside etaMax,
    in a folder suffixed _capharmonic."""
    top = str(tmp_path / "hop")
    assert sweep.main(["hopper", "--values", "30", "--preset", "fast",
                       "--eta-max-cap", "harmonic", "--emit-slurm",
                       "--dir", top]) == 0
    tp = read(os.path.join(top, "hopperHalfAngle_30", "constant",
                           "transportProperties"))
    assert tp["grains"]["muICoeffs"]["etaMaxCap"] == "harmonic"
    assert "--job-name=hopper_capharmonic" in open(
        os.path.join(top, "slurm.sh")).read()
    # a file that has the entry gets it replaced, not doubled
    path = os.path.join(top, "hopperHalfAngle_30", "constant",
                        "transportProperties")
    sweep.set_eta_max_cap(path, "min")
    assert open(path).read().count("etaMaxCap") == 1
    assert read(path)["grains"]["muICoeffs"]["etaMaxCap"] == "min"
    with pytest.raises(SystemExit):
        sweep.main(["hopper", "--eta-max-cap", "smoothed", "--emit-slurm",
                    "--dir", str(tmp_path / "bad")])


def test_extension_flags_set_up_cases(tmp_path):
    top = str(tmp_path / "dip")
    assert sweep.main(["dip", "--values", "18.75", "--dir", top,
                       "--wall-friction", "0.5", "--phi-g", "0.2",
                       "--nonlocal-A", "0.5", "--xi-max", "20",
                       "--preset", "coarse", "--emit-slurm"]) == 0
    case = os.path.join(top, "separation_18.75")
    gp = read(os.path.join(case, "constant", "granularProperties"))
    assert gp["wallFriction"] == {"type": "HeleShaw", "F": 0.5}
    assert gp["dilatancy"]["type"] == "linear"
    assert gp["dilatancy"]["phiG"] == 0.2
    tp = read(os.path.join(case, "constant", "transportProperties"))
    assert tp["grains"]["transportModel"] == "nonlocalFluidity"
    assert tp["grains"]["nonlocalFluidityCoeffs"]["A"] == 0.5
    assert tp["grains"]["nonlocalFluidityCoeffs"]["xiMax"] == 20
    assert "wallFluidity" not in tp["grains"]["nonlocalFluidityCoeffs"]
    assert read(os.path.join(case, "system", "siloDict"))["preset"] == \
        "coarse"


def test_flowing_start_sets_up_two_phases(tmp_path):
    """--flowing-start T: the tutorial's model files run to T, the swept
    ones from T on, and the fit starts at T + 4."""
    top = str(tmp_path / "flow")
    assert sweep.main(["dip", "--values", "18.75", "--dir", top,
                       "--nonlocal-A", "0.5", "--friction", "high",
                       "--flowing-start", "6", "--emit-slurm"]) == 0
    case = os.path.join(top, "separation_18.75")
    start = read(os.path.join(case, "constant", "flowingStart",
                              "transportProperties"))
    swept = read(os.path.join(case, "constant", "swept",
                              "transportProperties"))
    assert start["grains"]["transportModel"] == "muI"
    assert start["grains"]["muICoeffs"]["mu_s"] == 0.62
    assert swept["grains"]["transportModel"] == "nonlocalFluidity"
    assert swept["grains"]["muICoeffs"]["mu_s"] == 0.77
    script = open(os.path.join(top, "slurm.sh")).read()
    order = [script.index(s) for s in (
        "cp constant/flowingStart/* constant", "endTime 6.0;",
        "log.granularInterFoam.start", "cp constant/swept/* constant",
        "endTime 16.0;", "--skip 10.0")]
    assert order == sorted(order)


@pytest.mark.parametrize("xi_max", [None, "20"])
def test_wall_fluidity_is_written(tmp_path, xi_max):
    top = str(tmp_path / "wall")
    extra = ["--xi-max", xi_max] if xi_max else []
    assert sweep.main(["dip", "--values", "18.75", "--dir", top,
                       "--nonlocal-A", "0.5", "--wall-fluidity", "local",
                       "--emit-slurm"] + extra) == 0
    tp = read(os.path.join(top, "separation_18.75", "constant",
                           "transportProperties"))
    coeffs = tp["grains"]["nonlocalFluidityCoeffs"]
    assert coeffs["wallFluidity"] == "local"
    assert coeffs["xiMax"] == (20 if xi_max else 10)


def test_wall_fluidity_needs_nonlocal(tmp_path):
    with pytest.raises(SystemExit):
        sweep.main(["dip", "--dir", str(tmp_path / "x"), "--wall-fluidity",
                    "zeroGradient", "--emit-slurm"])


@pytest.mark.parametrize("T", ["0", "13"])
def test_flowing_start_out_of_range(tmp_path, T):
    with pytest.raises(SystemExit):
        sweep.main(["dip", "--dir", str(tmp_path / "x"), "--flowing-start",
                    T, "--emit-slurm"])


def test_coulomb_wall_option(tmp_path):
    """--coulomb-wall MU makes the walls patch of each case a coulombWall
    with mu_w = MU and drops fvSolution's equation relaxation (folder
    suffix _muW<MU>; the viscosity's stays: test_eta_relaxation_option);
    MU <= 0 is refused."""
    top = str(tmp_path / "cw")
    assert sweep.main(["hopper", "--values", "30", "--dir", top,
                       "--preset", "fast", "--coulomb-wall", "0.3",
                       "--emit-slurm"]) == 0
    text = open(os.path.join(top, "hopperHalfAngle_30", "0.orig",
                             "U")).read()
    walls = re.search(r"\n\s*walls\s*\{([^}]*)\}", text).group(1)
    assert "type coulombWall;" in walls and "mu_w 0.3;" in walls, walls
    assert "noSlip" not in walls
    fv = open(os.path.join(top, "hopperHalfAngle_30", "system",
                           "fvSolution")).read()
    assert '".*"' not in fv and "equations" not in fv and "PIMPLE" in fv
    with pytest.raises(SystemExit):
        sweep.main(["hopper", "--coulomb-wall", "0", "--dir",
                    str(tmp_path / "bad"), "--emit-slurm"])


def test_outer_tolerance_option(tmp_path):
    """--outer-tolerance U_TOL ETA_TOL: PIMPLE residualControl U and nu1
    (norm cellMean) inside the case's PIMPLE, once, and a folder suffix;
    it needs --outer-iterations and tolerances in (0, 1)."""
    top = str(tmp_path / "dip")
    assert sweep.main(["dip", "--values", "18.75", "--preset", "fast",
                       "--outer-iterations", "50", "--outer-tolerance",
                       "1e-5", "1e-4", "--emit-slurm", "--dir", top]) == 0
    case = os.path.join(top, "separation_18.75")
    pimple = read(os.path.join(case, "system", "fvSolution"))["PIMPLE"]
    assert pimple["residualControl"] == {
        "U": {"tolerance": 1e-5, "relTol": 0},
        "nu1": {"tolerance": 1e-4, "relTol": 0, "norm": "cellMean"}}
    assert pimple["nOuterCorrectors"] == 50
    assert "--job-name=dip_medium_outer50_tol1e-05_0.0001" in open(
        os.path.join(top, "slurm.sh")).read()
    for bad in (["--outer-tolerance", "1e-5", "1e-4"],
                ["--outer-iterations", "8", "--outer-tolerance", "0", "1e-4"]):
        with pytest.raises(SystemExit):
            sweep.main(["dip", "--preset", "fast", "--emit-slurm", "--dir",
                        str(tmp_path / "bad")] + bad)


def test_ddt_flux_correction_option(tmp_path, capsys):
    """--ddt-flux-correction X: fvSolution PIMPLE ddtFluxCorrection X in
    place of the hopper's full, and a folder suffix; a value outside the
    three is refused."""
    top = str(tmp_path / "hop")
    assert sweep.main(["hopper", "--values", "30", "--preset", "fast",
                       "--ddt-flux-correction", "none", "--emit-slurm",
                       "--dir", top]) == 0
    case = os.path.join(top, "hopperHalfAngle_30")
    assert read(os.path.join(case, "system", "fvSolution"))["PIMPLE"][
        "ddtFluxCorrection"] == "none"
    # the hopper's own full (etc/caseDicts/conicalHopper) is overridden
    # back to the fast preset's none
    from silofoam import presets
    assert "PIMPLE/ddtFluxCorrection" not in [
        key for _, key, _, _ in presets.changed(case, "fast")]
    assert sweep.main(["hopper", "--values", "30", "--preset", "fast",
                       "--emit-slurm", "--dir", top + "_plain"]) == 0
    plain = os.path.join(top + "_plain", "hopperHalfAngle_30")
    assert read(os.path.join(plain, "system", "fvSolution"))["PIMPLE"][
        "ddtFluxCorrection"] == "full"
    assert "--job-name=hopper_ddtnone" in open(
        os.path.join(top, "slurm.sh")).read()
    with pytest.raises(SystemExit):
        sweep.main(["hopper", "--values", "30", "--emit-slurm",
                    "--ddt-flux-correction", "Full",
                    "--dir", str(tmp_path / "bad")])
    assert "invalid choice: 'Full'" in capsys.readouterr().err


def test_fill_height_option(tmp_path, capsys):
    """--fill-height H: siloDict fillHeight H, the folder says so, and the
    grains' box of setFields follows; outside (0, siloHeight] it is
    refused before any case is made."""
    top = str(tmp_path / "fill")
    assert sweep.main(["dip", "--values", "9.375", "--dir", top,
                       "--wall-friction", "0.0666666666667",
                       "--fill-height", "70", "--preset", "fast",
                       "--emit-slurm"]) == 0
    case = os.path.join(top, "separation_9.375")
    assert read(os.path.join(case, "system", "siloDict"))["fillHeight"] == 70
    box = open(os.path.join(case, "system", "setFieldsDict")).read()
    top_y = float(re.search(r"box \(\S+ \S+ \S+\) \(\S+ (\S+) \S+\)",
                            box).group(1))
    # the grains reach the mesh line nearest to 70 d (bulk cells 3.125 d)
    assert abs(top_y - 70) < 3.2, top_y
    assert "--job-name=dip_medium_F0.0666667_fill70" in open(
        os.path.join(top, "slurm.sh")).read()
    for bad in ("0", "-5", "151"):
        with pytest.raises(SystemExit):
            sweep.main(["dip", "--fill-height", bad, "--emit-slurm",
                        "--dir", str(tmp_path / ("bad" + bad))])
        assert "--fill-height %g: must lie in (0, 150]" % float(bad) in \
            capsys.readouterr().err
        assert not os.path.exists(str(tmp_path / ("bad" + bad)))
