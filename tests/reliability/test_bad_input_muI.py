"""Every coefficient of the muI and nonlocalFluidity viscosity models with
an invalid value: non-zero exit and a message that names the entry (and,
for a bad value, the allowed range).  The shared mu(I) coefficients are
checked for both models."""

import os

import pytest

from conftest import MEDIUM, transport_properties
from foamcase import run, write_dict
from unit.test_rheometer import make_rheometer_case

BAD = [
    # (label, coefficient edits, text the message must contain)
    ("mu_s_negative", {"mu_s": -0.1}, ["mu_s", "[0, inf)"]),
    ("dmu_negative", {"dmu": -1}, ["dmu", "[0, inf)"]),
    ("I0_zero", {"I0": 0}, ["I0", "(0, inf)"]),
    ("I0_negative", {"I0": -0.6}, ["I0", "(0, inf)"]),
    ("d_zero", {"d": 0}, ["'d'", "(0, inf)"]),
    ("etaMax_zero", {"etaMax": 0}, ["etaMax", "(0, inf)"]),
    ("etaMax_negative", {"etaMax": -1800}, ["etaMax", "(0, inf)"]),
    ("mu_s_word", {"mu_s": "abc"}, ["mu_s", "not a number"]),
    ("etaMax_two_tokens", {"etaMax": "1800 2"}, ["etaMax", "tokens"]),
    ("etaMax_missing", {"etaMax": None}, ["Missing entry 'etaMax'"]),
    ("I0_misspelled", {"I0": None, "i0": 0.6}, ["Unknown entry 'i0'"]),
    ("writeFields_bad", {"writeFields": "maybe"}, ["writeFields",
                                                   "not a switch"]),
    ("mu_s_nan", {"mu_s": "nan"}, ["mu_s"]),
]


NONLOCAL = dict(MEDIUM, A=0.5, xiMax=10)

BAD_NONLOCAL = [
    ("A_negative", {"A": -0.5}, ["'A'", "-0.5", "[0, inf)"]),
    ("A_missing", {"A": None}, ["Missing entry 'A'"]),
    ("A_word", {"A": "strong"}, ["'A'", "not a number"]),
    ("xiMax_zero", {"xiMax": 0}, ["xiMax", "(0, inf)"]),
    ("xiMax_negative", {"xiMax": -10}, ["xiMax", "(0, inf)"]),
    ("xiMax_missing", {"xiMax": None}, ["Missing entry 'xiMax'"]),
    ("xiMax_misspelled", {"xiMax": None, "ximax": 10},
     ["Unknown entry 'ximax'"]),
    ("dmu_zero_with_A", {"dmu": 0}, ["dmu", "A > 0"]),
]

CASES = ([("muI", MEDIUM) + b for b in BAD]
         + [("nonlocalFluidity", NONLOCAL) + b for b in BAD]
         + [("nonlocalFluidity", NONLOCAL) + b for b in BAD_NONLOCAL])


@pytest.mark.parametrize("model,base,label,edits,expect", CASES,
                         ids=["%s-%s" % (c[0], c[2]) for c in CASES])
def test_bad_coefficient(case_dir, model, base, label, edits, expect):
    coeffs = dict(base)
    for k, v in edits.items():
        if v is None:
            coeffs.pop(k, None)
        else:
            coeffs[k] = v
    make_rheometer_case(case_dir, coeffs=coeffs, model=model)
    rc, out = run("granularRheometer", case_dir, check=False)
    assert rc != 0, out[-2000:]
    for text in expect:
        assert text in out, "message lacks %r:\n%s" % (text, out[-2000:])
    assert "transportProperties" in out     # names the dictionary


def test_bad_rho(case_dir):
    make_rheometer_case(case_dir, rho=1)
    tp = transport_properties()
    tp["grains"]["rho"] = -1
    write_dict(os.path.join(case_dir, "constant", "transportProperties"), tp)
    rc, out = run("granularRheometer", case_dir, check=False)
    assert rc != 0 and "rho" in out and "(0, inf)" in out
