# SPDX-License-Identifier: GPL-3.0-or-later
"""granularRheometer reads the same viscosity models as the solver and
refuses bad coefficients the same way: non-zero exit and a message that
names the dictionary, the entry and the allowed range.  The full generated
set of broken cases runs through the solver (test_bad_input_matrix.py)."""

import pytest

from conftest import MEDIUM
from foamcase import run
from unit.test_rheometer import make_rheometer_case

CASES = [
    ("muI", dict(MEDIUM, I0=0), ["I0", "(0, 1e+15]"]),
    ("muI", dict(MEDIUM, etaMax=-1800), ["etaMax", "-1800", "(0, 1e+15]"]),
    ("nonlocalFluidity", dict(MEDIUM, A=-0.5, xiMax=10),
     ["'A'", "-0.5", "[0, 1e+15]"]),
    ("nonlocalFluidity", dict(MEDIUM, A=0.5, ximax=10),
     ["Unknown entry 'ximax'"]),
    ("muI", dict(MEDIUM, etaMaxCap="harmonc"),
     ["etaMaxCap", "harmonc", "min", "harmonic", "smooth"]),
]


@pytest.mark.parametrize("model,coeffs,expect", CASES,
                         ids=["%s-%d" % (c[0], i) for i, c in enumerate(CASES)])
def test_rheometer_refuses_bad_coefficient(case_dir, model, coeffs, expect):
    make_rheometer_case(case_dir, coeffs=coeffs, model=model)
    rc, out = run("granularRheometer", case_dir, check=False)
    assert rc != 0, out[-2000:]
    for text in expect + ["transportProperties"]:
        assert text in out, "message lacks %r:\n%s" % (text, out[-2000:])
