# SPDX-License-Identifier: GPL-3.0-or-later
"""Restart and parallel runs of the coarse two-orifice silo lose nothing.

Restart: the silo (N = 64) runs 0 -> 4 in one go, and 0 -> 2 then again
from the written time 2 (startFrom latestTime) to 4.  Fields are written
with 17 digits, which round-trips doubles, and the time step is restored
from 2/uniform/time (the time-step sequence after t = 2 is the same), and
the written flux phi is not projected again at start-up (initCorrectPhi.H).
Measured: the fields at t = 4 are identical (difference 0), Q_hat too.
Before the flux was kept, interFoam's start-up pcorr projection changed phi
at its tolerance and the fields differed by 4.9e-6.  Bounds: 1e-12 on the
fields and on Q_hat.

Parallel: decomposePar (simple, 2 x 1) and mpirun -np 2 granularInterFoam
-parallel to t = 4 give Q_hat within 0.5 % of serial; reconstructPar
rebuilds the fields and siloFlowRate reads the parallel postProcessing.
MPI as root needs OMPI_ALLOW_RUN_AS_ROOT(_CONFIRM), set by etc/bashrc.

The same for the courant scheme (preset fast: graded n = 16, SIMPLEC with
4 outer iterations, harmonic face viscosity, no time-derivative flux
correction, dt by maxCo) to t = 2: a restart at t = 1
repeats the uninterrupted run (bound 1e-12) and 2 ranks give Q_hat within
0.5 % of serial.
"""

import os

import pytest

from foamcase import run
from silocase import (DILATANCY_ON, edit, max_relative_difference,
                      silo_case, silo_fields as fields)
from silofoam import flowrate

OUTLETS = ["outletLeft", "outletRight"]
ASCII = {"writeFormat": "ascii", "writePrecision": 17, "writeInterval": 2}


@pytest.fixture(scope="module")
def serial():
    case = silo_case("test_restart_parallel", "serial", cells=64,
                     control=dict(ASCII, endTime=4))
    run("granularInterFoam", case, log="log.granularInterFoam")
    return case


def test_restart_is_exact(serial):
    case = silo_case("test_restart_parallel", "restart", cells=64,
                     control=dict(ASCII, endTime=2))
    run("granularInterFoam", case, log="log.granularInterFoam.1")
    edit(case, "system/controlDict", r"(?m)^endTime\s+[^;]+;", "endTime 4;")
    run("granularInterFoam", case, log="log.granularInterFoam.2")
    a, b = fields(serial, "4"), fields(case, "4")
    worst = max_relative_difference(a, b)
    qa = flowrate.analyse(serial, OUTLETS, t_skip=1.0)[0]["Q_hat"]
    qb = flowrate.analyse(case, OUTLETS, t_skip=1.0)[0]["Q_hat"]
    print("restart: max relative field difference %.3g; Q_hat %.6f vs "
          "%.6f" % (worst, qa, qb))
    assert worst <= 1e-12
    assert abs(qa - qb) <= 1e-12 * qa


def test_parallel_matches_serial(serial):
    case = silo_case("test_restart_parallel", "parallel", cells=64,
                     control=dict(ASCII, endTime=4))
    run("decomposePar", case, log="log.decomposePar")
    run("mpirun -np 2 granularInterFoam -parallel", case,
        log="log.granularInterFoam")
    run("reconstructPar -latestTime", case, log="log.reconstructPar")
    assert os.path.isfile(os.path.join(case, "4", "alpha.grains"))
    qs = flowrate.analyse(serial, OUTLETS, t_skip=1.0)[0]
    qp = flowrate.analyse(case, OUTLETS, t_skip=1.0)[0]
    diff = abs(qp["Q_hat"] - qs["Q_hat"]) / qs["Q_hat"]
    print("parallel: Q_hat %.5f vs serial %.5f (%.2e relative)"
          % (qp["Q_hat"], qs["Q_hat"], diff))
    assert diff <= 0.005
    assert qp["mass_balance_rel_error"] < 1e-6


@pytest.fixture(scope="module")
def converged_serial():
    case = silo_case("test_restart_parallel", "converged_serial",
                     preset="fast", control=dict(ASCII, endTime=2,
                                                 writeInterval=1))
    run("granularInterFoam", case, log="log.granularInterFoam")
    return case


def test_converged_scheme_restart_is_exact(converged_serial):
    case = silo_case("test_restart_parallel", "converged_restart",
                     preset="fast", control=dict(ASCII, endTime=1,
                                                 writeInterval=1))
    run("granularInterFoam", case, log="log.granularInterFoam.1")
    edit(case, "system/controlDict", r"(?m)^endTime\s+[^;]+;", "endTime 2;")
    run("granularInterFoam", case, log="log.granularInterFoam.2")
    worst = max_relative_difference(fields(converged_serial, "2"),
                                    fields(case, "2"))
    print("converged scheme restart: max relative field difference %.3g"
          % worst)
    assert worst <= 1e-12


def test_converged_scheme_parallel_matches_serial(converged_serial):
    case = silo_case("test_restart_parallel", "converged_parallel",
                     preset="fast", control=dict(ASCII, endTime=2,
                                                 writeInterval=1))
    run("decomposePar", case, log="log.decomposePar")
    run("mpirun -np 2 granularInterFoam -parallel", case,
        log="log.granularInterFoam")
    qs = flowrate.analyse(converged_serial, OUTLETS, t_skip=1.0)[0]
    qp = flowrate.analyse(case, OUTLETS, t_skip=1.0)[0]
    diff = abs(qp["Q_hat"] - qs["Q_hat"]) / qs["Q_hat"]
    print("converged scheme parallel: Q_hat %.5f vs serial %.5f (%.2e)"
          % (qp["Q_hat"], qs["Q_hat"], diff))
    assert diff <= 0.005
    assert qp["mass_balance_rel_error"] < 1e-6


# the state each extension writes, and the file that holds it
EXTENSION_STATE = {"nonlocal": "fluidity.grains",
                   "dilatancy": "confiningPressure.grains"}


@pytest.mark.parametrize("state", ["written", "deleted"])
@pytest.mark.parametrize("extension", ["nonlocal", "dilatancy"])
def test_restart_with_extension(extension, state):
    """The extended silo (N = 64) restarted at t = 1 repeats the
    uninterrupted run at t = 2: measured 1.6e-13 (nonlocal: the g solve is
    iterative) and 0 (dilatancy), bound 1e-10.  Deleting the written file
    before the restart tells state from output:
    - the relaxed confining pressure of dilatancy is state (it relaxes in
      time): without it the restart departs, by 1.7e-3 (more than 1e-6);
    - the fluidity g has no time derivative: it is solved again from U and p
      before its first use, so without the file the restart is as exact
      (1.5e-13); g is written for output and for postProcess."""
    kw = dict(cells=64, control=dict(ASCII, endTime=2, writeInterval=1))
    if extension == "nonlocal":
        kw["model"] = "nonlocalFluidity"
    cases = []
    for name, stops in (("once", [2]), ("restarted_" + state, [1, 2])):
        case = silo_case("test_restart_parallel", "%s_%s" % (extension, name),
                         **kw)
        if extension == "dilatancy":
            edit(case, "constant/granularProperties", *DILATANCY_ON)
        for i, end in enumerate(stops):
            edit(case, "system/controlDict", r"(?m)^endTime\s+[^;]+;",
                 "endTime %d;" % end)
            if i == 1 and state == "deleted":
                os.remove(os.path.join(case, "1", EXTENSION_STATE[extension]))
            run("granularInterFoam", case, log="log.granularInterFoam.%d" % i)
        cases.append(case)
    a, b = fields(cases[0], "2"), fields(cases[1], "2")
    worst = max_relative_difference(a, b)
    print("restart with %s, state %s: max relative field difference %.3g"
          % (extension, state, worst))
    if state == "written" or extension == "nonlocal":
        assert worst <= 1e-10
    else:
        assert worst > 1e-6
