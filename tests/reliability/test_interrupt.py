"""SIGTERM and SIGINT: granularInterFoam finishes the step, writes it and
exits 0; a restart continues from that time."""

import os
import re
import signal
import subprocess
import time

import pytest

from foamcase import run, write_dict
from solvercase import control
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
