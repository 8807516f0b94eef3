# SPDX-License-Identifier: GPL-3.0-or-later
"""Interrupts lose nothing: SIGTERM, SIGINT and `stopAt writeNow` make
granularInterFoam finish the step, write it and exit 0, and a restart
continues from that time (on the coarse silo: exactly as if never
interrupted)."""

import os
import re
import signal
import subprocess
import time

import pytest

from foamcase import run, write_dict
from solvercase import control
from silocase import (DILATANCY_ON, edit, max_relative_difference,
                      silo_case, silo_fields)
from verification.test_column_at_rest import make_column


def time_dirs(case):
    out = []
    for d in os.listdir(case):
        try:
            out.append((float(d), d))
        except ValueError:
            pass
    return sorted(out)


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT],
                         ids=["SIGTERM", "SIGINT"])
def test_signal_writes_and_restarts(case_dir, sig):
    make_column(case_dir)
    # long run, nothing written before the signal
    write_dict(os.path.join(case_dir, "system", "controlDict"),
               control(1e4, 1e-3, 1e4, 0.05))
    log = open(os.path.join(case_dir, "log.run1"), "w")
    proc = subprocess.Popen(["granularInterFoam"], cwd=case_dir,
                            stdout=log, stderr=subprocess.STDOUT)
    deadline = time.time() + 60
    while time.time() < deadline:
        time.sleep(0.5)
        text = open(os.path.join(case_dir, "log.run1")).read()
        if len(re.findall(r"^Time = ", text, re.M)) > 50:
            break
    proc.send_signal(sig)
    rc = proc.wait(timeout=60)
    log.close()
    text = open(os.path.join(case_dir, "log.run1")).read()
    assert rc == 0, text[-2000:]
    m = re.search(r"Signal received: writing time (\S+) and stopping", text)
    assert m, text[-2000:]
    t_stop = m.group(1)
    assert [d for _, d in time_dirs(case_dir)][-1] == t_stop
    for f in ("U", "p_rgh", "alpha.grains", "alphaPhi0.grains"):
        assert os.path.exists(os.path.join(case_dir, t_stop, f)), f

    # restart from the written time and run a little further
    t_end = float(t_stop) + 0.5
    write_dict(os.path.join(case_dir, "system", "controlDict"),
               control(t_end, 1e-3, 1e4, 0.05))
    _, out = run("granularInterFoam", case_dir, log="log.run2")
    assert re.search(r"Create time", out)
    first = re.search(r"^Time = (\S+)", out, re.M).group(1)
    assert float(t_stop) < float(first) < float(t_stop) + 0.06
    last = re.findall(r"^Time = (\S+)", out, re.M)[-1]
    assert abs(float(last) - t_end) < 1e-6 and out.rstrip().endswith("End")


# --- the coarse silo, with and without the extensions ----------------------

# writeControl timeStep: no time step is shortened to hit a write time.
# With adjustable writes the restart's write schedule counts from the
# restart time (OpenFOAM's rule), which changes the step sequence after the
# interrupt: the fields at t = 2 then differ by 5.5e-3 (measured), a
# time-discretisation difference, not a loss.
SILO_CONTROL = {"writeFormat": "ascii", "writePrecision": 17,
                "writeControl": "timeStep", "writeInterval": 100000,
                "endTime": 2, "runTimeModifiable": "true"}


def silo(name, setup):
    kw = dict(cells=64, control=SILO_CONTROL)
    if setup == "extensions":
        kw.update(model="nonlocalFluidity", friction=1 / 30)
    case = silo_case("test_interrupt", name, **kw)
    if setup == "extensions":
        edit(case, "constant/granularProperties", *DILATANCY_ON)
    return case


_uninterrupted = {}


def uninterrupted(setup):
    if setup not in _uninterrupted:
        case = silo("%s_uninterrupted" % setup, setup)
        run("granularInterFoam", case, log="log.granularInterFoam")
        _uninterrupted[setup] = case
    return _uninterrupted[setup]


@pytest.mark.parametrize("how", ["SIGTERM", "writeNow"])
@pytest.mark.parametrize("setup", ["base", "extensions"])
def test_interrupted_silo_continues_exactly(setup, how):
    """The N = 64 two-orifice silo (base, or with nonlocal fluidity,
    dilatancy and wall friction together) is stopped after 30 steps by
    SIGTERM or by `stopAt writeNow` written into its controlDict, writes
    that time, and is restarted to t = 2 (the restart lands on and writes
    t = 2, and takes its exact time value from uniform/time).  Its fields at
    t = 2 match the uninterrupted run's: measured 0 for the base; 0 and
    5.5e-11 with the extensions (the fluidity solve converges to its
    tolerance from a restarted initial guess).  Bounds 1e-12 and 1e-9.
    """
    reference = uninterrupted(setup)
    case = silo("%s_%s" % (setup, how), setup)
    # a run that cannot end before the interrupt (the time-step sequence
    # up to t = 2 is the same as the reference's)
    edit(case, "system/controlDict", r"(?m)^endTime\s+[^;]+;",
         "endTime 1000;")
    # OpenFOAM sees a change only if the new time stamp is more than
    # fileModificationSkew (10 s) after the old one: date the file back
    ctrl = os.path.join(case, "system", "controlDict")
    os.utime(ctrl, (time.time() - 60, time.time() - 60))
    logpath = os.path.join(case, "log.run1")
    with open(logpath, "w") as log:
        proc = subprocess.Popen(["granularInterFoam"], cwd=case,
                                stdout=log, stderr=subprocess.STDOUT)
        try:
            deadline = time.time() + 120
            while time.time() < deadline and proc.poll() is None:
                time.sleep(0.05)
                if len(re.findall(r"^Time = ", open(logpath).read(),
                                  re.M)) > 30:
                    break
            assert proc.poll() is None, "run ended before the interrupt"
            if how == "SIGTERM":
                proc.send_signal(signal.SIGTERM)
            else:
                edit(case, "system/controlDict", r"(?m)^stopAt\s+\w+;",
                     "stopAt writeNow;")
            rc = proc.wait(timeout=60)
        finally:
            if proc.poll() is None:
                proc.kill()
    text = open(logpath).read()
    assert rc == 0 and text.rstrip().endswith("End"), text[-2000:]
    stopped = [d for _, d in time_dirs(case)][-1]
    assert 0 < float(stopped) < 2, stopped
    written = ["U", "p_rgh", "alpha.grains", "phi", "alphaPhi0.grains"]
    if setup == "extensions":
        written += ["fluidity.grains", "confiningPressure.grains"]
    for f in written:
        assert os.path.exists(os.path.join(case, stopped, f)), f
    if how == "writeNow":
        edit(case, "system/controlDict", r"(?m)^stopAt\s+\w+;",
             "stopAt endTime;")
    edit(case, "system/controlDict", r"(?m)^endTime\s+[^;]+;", "endTime 2;")
    run("granularInterFoam", case, log="log.run2")
    a, b = silo_fields(reference, "2"), silo_fields(case, "2")
    worst = max_relative_difference(a, b)
    print("%s %s at t = %s: field difference at t = 2 after the restart "
          "%.3g" % (setup, how, stopped, worst))
    assert worst <= (1e-12 if setup == "base" else 1e-9)
