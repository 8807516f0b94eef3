# SPDX-License-Identifier: GPL-3.0-or-later
"""The converged-step mode (PIMPLE consistent yes, nOuterCorrectors > 1;
outerIterationMonitor.H, docs/numerics.md "Converged steps").

- The grain column at rest keeps its exact solution (lithostatic p, u = 0),
  with the linear and the harmonic face viscosity,
  with SIMPLEC coupling at dt = 0.05, a viscous number etaMax dt/dx^2 of
  90, under the same tolerances as tests/verification/test_column_at_rest.
- Every step logs its outer iterations and final residuals.
- A step whose outer iterations miss the residualControl criteria is
  reported and the next step is half as long.
- The courant scheme (preset fast) runs the two-orifice silo at a
  viscous number of 130, where the converged scheme's cell-gradient wall
  traction makes the guard stop it.
- On the coarse uniform silo the courant scheme's flow rate is within 1 %
  of the viscous-limit scheme's dt -> 0 value (the converged steps target).
"""

import os
import re

import pytest

from foamcase import run
from silofoam import case as silofoam_case, presets
from solvercase import schemes
from verification.test_column_at_rest import make_column, run_column

#: fvSchemes interpolate(muEff) of the two face viscosities
FACE = {"linear": "linear",
        "harmonic": presets.face_viscosity("converged8")}
#: the fvSchemes entry that makes the face viscosity linear
LINEAR_FACE = {"interpolationSchemes": {"interpolate(muEff)": "linear"}}

CONVERGED = {"consistent": "yes", "nOuterCorrectors": 4,
             # U's normalised residual of a column at rest is noise at
             # 1e-4 (velocities of 1e-11): 1e-3 is the meaningful level
             "residualControl": {"U": {"tolerance": 1e-3, "relTol": 0},
                                 "p_rgh": {"tolerance": 1e-4, "relTol": 0},
                                 "nu1": {"tolerance": 1e-2, "relTol": 0}}}


@pytest.mark.parametrize("stabilisation,face,flux,faces", [
    (0, "linear", "standard", "all"), (1, "linear", "standard", "all"),
    (1, "harmonic", "standard", "all"), (1, "harmonic", "none", "all"),
    (1, "harmonic", "none", "bulk")])
def test_column_at_rest_converged_steps(case_dir, stabilisation, face, flux,
                                        faces):
    """With and without both-sides diffusion of the transpose term
    (fvSchemes viscousTranspose stabilisation): it cancels in a
    converged step, so the exact solution is kept; also with the
    harmonic face viscosity of the converged presets, and without the
    time-derivative flux correction of the courant scheme
    (ddtFluxCorrection none), and with the diffusion on the bulk faces
    only (stabilisationFaces bulk)."""
    transpose = {"stabilisationFaces": faces}
    pimple = dict(CONVERGED, ddtFluxCorrection=flux)
    if stabilisation:
        # the lagged Laplacian of velocities of 1e-11 keeps U's normalised
        # residual at round-off level 1e-2: the criteria are p_rgh and eta
        # here, and the exactness of U is checked below (umax)
        transpose["stabilisation"] = stabilisation
        pimple["residualControl"] = {
            k: v for k, v in CONVERGED["residualControl"].items()
            if k != "U"}
    perr, umax, Ueta = run_column(case_dir, pimple_extra=pimple,
                                  fv_schemes=schemes(FACE[face], transpose))
    assert perr <= 0.01
    assert umax <= 1e-3 * Ueta
    log = open(os.path.join(case_dir, "log.granularInterFoam")).read()
    steps = len(re.findall(r"(?m)^Time = ", log))
    lines = re.findall(r"(?m)^Outer iterations: (\d+) of 4, residuals U "
                       r"(\S+), p_rgh (\S+), eta change (\S+)", log)
    assert len(lines) == steps > 0
    # only the first step from rest may miss the criteria
    halvings = re.findall(r"(?m)^deltaT halved to", log)
    assert len(halvings) <= 1, halvings


def test_outer_iterations_stop_on_the_mean_change(case_dir):
    """residualControl nu1 with norm cellMean: a step's outer iterations
    stop once p_rgh's initial residual and the mean change of the grain
    viscosity per grain cell are below their tolerances, so every step
    that stopped before its limit logs a mean change (and a p_rgh
    residual) within them; the column from rest settles in fewer
    iterations than the limit.  The logged values are those of the
    step's last iteration, which PIMPLE runs after the criteria held:
    the first step from rest, where that iteration caps every grain
    cell for the first time, is left out.  (U's normalised residual
    stays at round-off level in a column at rest: not a criterion
    here.)"""
    tol_p, tol_eta, limit = 1e-4, 1e-4, 12
    pimple = dict(CONVERGED, nOuterCorrectors=limit, residualControl={
        "p_rgh": {"tolerance": tol_p, "relTol": 0},
        "nu1": {"tolerance": tol_eta, "relTol": 0, "norm": "cellMean"}})
    make_column(case_dir, pimple_extra=pimple, end=2)
    _, log = run("granularInterFoam", case_dir, log="log.granularInterFoam")
    assert "in the norm cellMean, is its residual" in log
    lines = re.findall(r"(?m)^Outer iterations: (\d+) of %d, residuals U "
                       r"\S+, p_rgh (\S+), eta change \S+ \(per grain "
                       r"cell: mean (\S+), max \S+\)" % limit, log)
    assert lines
    early = [(float(p), float(m)) for n, p, m in lines[1:]
             if int(n) < limit]
    assert len(early) >= len(lines) // 2, lines[-5:]
    for p, mean in early:
        assert p <= tol_p and mean <= tol_eta, (p, mean)


def test_unconverged_step_halves_the_next(case_dir):
    """Criteria that no step can meet: each step halves the next, and after
    10 such steps in a row the run stops with the residuals named."""
    strict = dict(CONVERGED, nOuterCorrectors=2,
                  residualControl={"U": {"tolerance": 1e-30, "relTol": 0}})
    make_column(case_dir, pimple_extra=strict, end=1)
    rc, log = run("granularInterFoam", case_dir, check=False)
    assert rc != 0
    assert "did not converge in 10 time steps in a row" in log
    assert "last residuals U" in log and "residualControl" in log
    assert len(re.findall(r"(?m)^Time = ", log)) == 10
    assert "Outer iterations: 2 of 2" in log
    assert "NOT CONVERGED: the next deltaT is halved" in log
    before = [float(v) for v in re.findall(r"(?m)^deltaT = (\S+)", log)]
    halved = [float(v) for v in re.findall(
        r"(?m)^deltaT halved to (\S+) \(outer iterations not converged\)",
        log)]
    assert halved, log[-2000:]
    # each halving follows the controller's step of the same time step
    assert abs(halved[0] - 0.5 * before[1]) <= 1e-12 * before[1]


@pytest.mark.parametrize("traction", ["zero", "cellGradient"])
def test_courant_scheme_beyond_the_viscous_limit(traction):
    """The courant scheme (preset fast, 16 cells across each orifice: the
    converged scheme with the exact, zero, transpose traction on the walls
    and no time-derivative flux correction, dt set by maxCo) on the
    two-orifice silo, t = 0 ... 1.5, at dt up to 0.025 (maxDeltaT 0.025
    here, to compare at one dt), a viscous number 1800 dt/dx_o^2 of 130
    at the orifice cells: it runs, every step converged in its 4 outer
    iterations logged.  With the extrapolated cell-gradient traction
    (wallTraction cellGradient, the converged presets' own) the guard
    stops the same run (measured at t = 0.51, in a floor cell)."""
    from silocase import silo_case
    case = silo_case("test_converged_steps", "courant_" + traction,
                     preset="fast",
                     control={"endTime": 1.5, "writeInterval": 1.5})
    silofoam_case.set_entries(case, "controlDict", {"maxDeltaT": 0.025})
    numerics = presets.case_numerics(case)["fvSchemes"]
    assert numerics["viscousTranspose"]["wallTraction"] == "zero"
    if traction != "zero":
        silofoam_case.set_entries(case, "fvSchemes", {
            "viscousTranspose": {"wallTraction": traction}})
    code, out = run("granularInterFoam", case, log="log.granularInterFoam",
                    check=False)
    steps = [float(t) for t in re.findall(r"(?m)^deltaT = (\S+)", out)]
    if traction == "zero":
        assert code == 0, out[-2000:]
        assert max(steps) == pytest.approx(0.025, rel=0.01)
        dxo = 9.375 / 16
        print("fast: %d steps, dt up to %g (viscous number %.0f)"
              % (len(steps), max(steps), 1800 * max(steps) / dxo ** 2))
        assert len(re.findall(r"(?m)^Outer iterations: \d+ of 4", out)) \
            == len(re.findall(r"(?m)^Time = ", out))
        return
    assert code != 0
    m = re.search(r"Numerical trouble at time (\S+)", out)
    assert m and float(m.group(1)) < 1.5


#: Converged steps's check that the steps are converged: the viscous-limit scheme
#: (PISO, linear face viscosity) on the coarse uniform silo (N = 96),
#: t = 0 ... 16 from rest, Q_hat over t >= 8, at maxViscousNo 10, 5 and
#: 2.5 gives 43.628, 43.910 and 44.003 (benchmarks/converged_steps.py,
#: 2026-12-18): observed order 1.6 in dt, Richardson limit 44.05.  Both
#: schemes discretise the same time-continuous problem in space, so the
#: courant scheme at its own dt must land on that limit.
COARSE_DT_LIMIT = 44.05
COARSE_TOLERANCE = 0.01                 # the converged steps target


def test_courant_scheme_reaches_the_dt_limit_on_the_coarse_silo():
    """The courant scheme on the coarse uniform silo (cellsAcross 96,
    scheme courant, the linear face viscosity of the viscous-limit scheme
    so that only the time stepping differs): 652 steps of up to 0.025
    (viscous number 1800 dt/dx^2 = 18, against 10 for the coarse preset)
    give Q_hat within 1 % of the viscous-limit scheme's dt -> 0 value
    (measured 44.013, -0.08 %, in 67 s with another run beside;
    43.997 with the 2026-12-18 scheme); mass balance 1e-6."""
    from silocase import silo_case
    from silofoam import flowrate
    case = silo_case("test_converged_steps", "coarse_courant", cells=96,
                     scheme="courant",
                     control={"endTime": 16, "writeInterval": 16})
    silofoam_case.set_entries(case, "fvSchemes", LINEAR_FACE)
    out = run("granularInterFoam", case, log="log.granularInterFoam")[1]
    res, _ = flowrate.analyse(case, ["outletLeft", "outletRight"],
                              t_skip=8.0)
    q = res["Q_hat"]
    print("coarse, courant scheme: Q_hat %.3f against the dt -> 0 value "
          "%.2f (%+.2f %%)" % (q, COARSE_DT_LIMIT,
                               100 * (q / COARSE_DT_LIMIT - 1)))
    assert abs(q / COARSE_DT_LIMIT - 1) <= COARSE_TOLERANCE
    assert res["mass_balance_rel_error"] < 1e-6
    steps = len(re.findall(r"(?m)^Time = ", out))
    assert len(re.findall(r"(?m)^Outer iterations: \d+ of 4", out)) == steps


def test_bulk_stabilisation_keeps_the_air_calm():
    """viscousTranspose stabilisationFaces bulk (part of the courant scheme since
    2026-12-19): the both-sides diffusion only between grain-bulk cells.
    On the free surface its coefficient |eta_N - eta_P| is about etaMax,
    and with 4 outer iterations at dt 0.025 its lag drives the air: the
    standard silo (N = 128, courant scheme, linear face viscosity)
    measured a largest air velocity component (alpha < 0.01) of
    4.27 sqrt(g d) at t = 4 with all faces, 0.40 at dt 0.005, and 0.47
    with bulk (docs/numerics.md "2026-12-18").  Checked: the scheme
    writes bulk, the air stays below 1, and no grains (alpha > 1e-3) are
    in the top 5 d."""
    import numpy as np
    from foamcase import read_internal_scalar, read_internal_vector
    from silocase import silo_case
    case = silo_case("test_converged_steps", "air_bulk", cells=128,
                     scheme="courant",
                     control={"endTime": 4, "writeInterval": 4,
                              "writeFormat": "ascii"})
    numerics = presets.case_numerics(case)["fvSchemes"]
    assert numerics["viscousTranspose"]["stabilisationFaces"] == "bulk"
    silofoam_case.set_entries(case, "fvSchemes", LINEAR_FACE)
    out = run("granularInterFoam", case, log="log.granularInterFoam")[1]
    assert "stabilisationFaces bulk" in out
    run("postProcess -func writeCellCentres -time 4", case,
        log="log.writeCellCentres")
    alpha = read_internal_scalar(os.path.join(case, "4", "alpha.grains"))
    U = read_internal_vector(os.path.join(case, "4", "U"))
    C = read_internal_vector(os.path.join(case, "4", "C"))
    air = alpha < 0.01
    speed = np.abs(U[air]).max()
    lifted = int((alpha[C[:, 1] > 145] > 1e-3).sum())
    print("bulk: largest air velocity component %.2f, grain cells in the "
          "top 5 d: %d"
          % (speed, lifted))
    assert speed < 1.0
    assert lifted == 0
