"""Every muI coefficient with an invalid value: non-zero exit and a message
that names the entry (and, for a bad value, the allowed range)."""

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


@pytest.mark.parametrize("label,edits,expect", BAD, ids=[b[0] for b in BAD])
def test_bad_coefficient(case_dir, label, edits, expect):
    coeffs = dict(MEDIUM)
    for k, v in edits.items():
        if v is None:
            coeffs.pop(k, None)
        else:
            coeffs[k] = v
    make_rheometer_case(case_dir, coeffs=coeffs)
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
