# SPDX-License-Identifier: GPL-3.0-or-later
"""Kinematic model: the fit recovers known parameters, the flux integral is
the prescribed Q, and bad input is refused with a clear message."""

import math
import os
import shutil

import numpy as np
import pytest

from conftest import ROOT
from silofoam import kinematic


@pytest.mark.parametrize("centres", [[75.0], [61.0, 89.0]],
                         ids=["one", "two"])
def test_fit_recovers_B_and_Q(centres):
    B, Q = 3.7, 21.5
    x = np.tile(np.linspace(0, 150, 121), 4)
    y = np.repeat([10.0, 20.0, 40.0, 80.0], 121)
    v = kinematic.velocity(x, y, B, Q, centres)
    Bf, Qf, rms = kinematic.fit(x, y, v, centres, B0=1.0, Q0=5.0)
    assert Bf == pytest.approx(B, rel=1e-6)
    assert Qf == pytest.approx(Q, rel=1e-6)
    assert rms < 1e-9


@pytest.mark.parametrize("centres,factor", [([0.0], 1), ([-14.0, 14.0], 2)],
                         ids=["Q", "2Q"])
@pytest.mark.parametrize("y", [5.0, 50.0])
def test_flux_integral_is_prescribed(centres, factor, y):
    B, Q = 4.0, 10.0
    half = 40 * math.sqrt(B * y) + 20
    x = np.linspace(-half, half, 200001)
    v = kinematic.velocity(x, y, B, Q, centres)
    assert -np.trapz(v, x) == pytest.approx(factor * Q, rel=1e-6)


@pytest.mark.parametrize("B", [0.0, -1.0])
def test_bad_B(B):
    with pytest.raises(kinematic.KinematicError, match="B = .*allowed"):
        kinematic.velocity([0.0], [1.0], B, 1.0, [0.0])


def test_height_at_floor():
    with pytest.raises(kinematic.KinematicError, match="above the floor"):
        kinematic.velocity([0.0], [0.0], 1.0, 1.0, [0.0])


@pytest.mark.parametrize("h", [0.0, -5.0, 150.0, 200.0])
def test_height_outside_silo(case_dir, h):
    shutil.copytree(os.path.join(ROOT, "tutorials", "silo", "twoOrifice",
                                 "system"), os.path.join(case_dir, "system"))
    with pytest.raises(kinematic.KinematicError,
                       match="height %g d is outside the silo" % h):
        kinematic.sample_case(case_dir, [20.0, h])


def test_cli_bad_input(capsys):
    assert kinematic.main(["nocase", "--heights", "10,abc"]) == 1
    assert "--heights" in capsys.readouterr().err
    assert kinematic.main(["nocase", "--fix-Q", "-1"]) == 1
    assert "--fix-Q" in capsys.readouterr().err
