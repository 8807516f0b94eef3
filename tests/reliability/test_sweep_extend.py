# SPDX-License-Identifier: GPL-3.0-or-later
"""silofoam.sweep --extend: a finished case runs on to a later end time and
is fitted again, and gives what a straight run to that time gives.

A sweep case (two orifices, L = 9.375 d, uniform 32 cells across the
silo) runs to t = 2 and is fitted over t >= 1.  Asked again for
t = 3 ... 4 it is refused without --extend (the old result would enter
the sweep unseen), and with --extend it runs on from t = 2.  A second case
runs from rest to t = 4 in one go.  t = 2 is a write time of both (the
tutorials write every 2), so both runs shorten the step to land on it; the
restart keeps the time step and the flux (docs/numerics.md "Restart and
parallel"), so Q_hat over t = 3 ... 4 agrees to 1e-9 (measured:
identical).  Restarted from an end time that is not a write time of the
straight run, the step sequences differ and so does Q_hat (0.14 % at
t = 1 here).
"""

import json
import os

import pytest

from silofoam import sweep

ARGS = ["dip", "--values", "9.375", "--cells", "32", "--jobs", "1"]


def _result(top):
    with open(os.path.join(top, "separation_9.375", "flowRate.json")) as f:
        return json.load(f)


def test_extend_runs_a_finished_case_on(tmp_path, capsys):
    top = str(tmp_path / "extended")
    assert sweep.main(ARGS + ["--dir", top, "--end-time", "2",
                              "--skip", "1"]) == 0
    assert _result(top)["window"] == pytest.approx([1.0, 2.0], abs=0.05)

    with pytest.raises(SystemExit):
        sweep.main(ARGS + ["--dir", top, "--end-time", "4", "--skip", "3"])
    assert "not t = 3 ... 4: pass --extend" in capsys.readouterr().err
    assert _result(top)["window"] == pytest.approx([1.0, 2.0], abs=0.05)

    assert sweep.main(ARGS + ["--dir", top, "--end-time", "4",
                              "--skip", "3", "--extend"]) == 0
    extended = _result(top)
    assert extended["window"] == pytest.approx([3.0, 4.0], abs=0.05)
    assert os.path.exists(os.path.join(top, "separation_9.375",
                                       "log.granularInterFoam.extend"))

    straight = str(tmp_path / "straight")
    assert sweep.main(ARGS + ["--dir", straight, "--end-time", "4",
                              "--skip", "3"]) == 0
    assert extended["Q_hat"] == pytest.approx(_result(straight)["Q_hat"],
                                              rel=1e-9)


def test_extend_refuses_a_case_past_the_end(tmp_path, capsys):
    top = str(tmp_path / "long")
    case = os.path.join(top, "separation_9.375")
    os.makedirs(case)
    with open(os.path.join(case, "flowRate.json"), "w") as f:
        json.dump({"window": [8.0, 16.0]}, f)
    with pytest.raises(SystemExit):
        sweep.main(ARGS + ["--dir", top, "--end-time", "12", "--extend"])
    assert "already runs past --end-time 12" in capsys.readouterr().err
