# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared fixtures: the tests run inside the environment of etc/bashrc
(./Alltest sources it and builds first)."""

import os
import shutil
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "python"))

WORK = os.path.join(HERE, "_work")

MEDIUM = {"mu_s": 0.62, "dmu": 0.48, "I0": 0.6, "d": 1, "etaMax": 1800}


def benchmark_module(name):
    """Import benchmarks/NAME.py (not a package) as a module."""
    import importlib.util
    spec = importlib.util.spec_from_file_location(
        name, os.path.join(ROOT, "benchmarks", name + ".py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def pytest_configure(config):
    if shutil.which("granularInterFoam") is None:
        raise pytest.UsageError(
            "granularInterFoam not on PATH: run ./Alltest (it sources "
            "etc/bashrc and builds) instead of pytest directly")


@pytest.fixture
def case_dir(request):
    """A fresh, empty case directory named after the test."""
    name = request.node.name.replace("[", "_").replace("]", "")
    path = os.path.join(WORK, request.module.__name__.split(".")[-1], name)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def transport_properties(coeffs=None, rho_grains=1, nu_air=0.15,
                         rho_air=1.7e-3, model="muI"):
    c = dict(MEDIUM if coeffs is None else coeffs)
    return {
        "phases": "(grains air)",
        "grains": {"transportModel": model, "rho": rho_grains,
                   model + "Coeffs": c},
        "air": {"transportModel": "Newtonian", "nu": nu_air,
                "rho": rho_air},
        "sigma": 0,
    }
