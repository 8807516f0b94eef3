# SPDX-License-Identifier: GPL-3.0-or-later
"""A silo driven unstable on purpose stops by itself, fast and loudly.

The coarse two-orifice silo (N = 64) with a fixed, absurd time step
(deltaT 5, adjustTimeStep off: Courant numbers in the hundreds after the
first step) must exit non-zero within 10 time steps with the solution
guard's message, which names the field, the location and the time, and
write no time directory beyond the initial one.
"""

import os
import re

from foamcase import run
from silocase import silo_case


def test_absurd_time_step_stops(case_dir):
    case = silo_case("test_divergence_guard", "dt5", cells=64,
                     control={"endTime": 500, "deltaT": 5,
                              "adjustTimeStep": "no", "writeInterval": 100})
    rc, out = run("granularInterFoam", case, log="log.granularInterFoam",
                  check=False, timeout=600)
    steps = len(re.findall(r"(?m)^Time = ", out))
    print("divergence guard: exit %d after %d time steps" % (rc, steps))
    assert rc != 0
    assert "Numerical trouble at time" in out
    assert re.search(r"field \S+: ", out) and " at (" in out
    assert steps <= 10
    written = sorted(d for d in os.listdir(case)
                     if re.fullmatch(r"[0-9.e+-]+", d))
    assert written == ["0"], written
