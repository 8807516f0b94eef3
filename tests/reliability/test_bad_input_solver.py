"""granularInterFoam refuses bad granularProperties entries before it
writes anything: non-zero exit, a message naming the entry, and the case's
time directories untouched."""

import os

import pytest

from foamcase import run, write_dict
from verification.test_column_at_rest import make_column

DIL = {"type": "linear", "phiMax": 0.6, "phiMin": 0.2, "phiG": 0.2,
       "relaxation": 5}

BAD = [
    ("unknown_key", {"bodyForceDirectoin": "(1 0 0)"},
     ["Unknown entry 'bodyForceDirectoin'"]),
    ("zero_direction", {"bodyForceDirection": "(0 0 0)"},
     ["bodyForceDirection", "zero length"]),
    ("bad_transpose", {"viscousTranspose": "explicit"},
     ["viscousTranspose", "explicit", "etaDifference"]),
    # wall friction (HeleShaw.H)
    ("friction_negative_F", {"wallFriction": {"type": "HeleShaw", "F": -0.5}},
     ["wallFriction", "'F'", "-0.5", "[0, inf)"]),
    ("friction_missing_F", {"wallFriction": {"type": "HeleShaw"}},
     ["wallFriction", "either 'F' or both 'mu_w' and 'Wd'"]),
    ("friction_F_and_mu_w", {"wallFriction": {"type": "HeleShaw", "F": 0.5,
                                              "mu_w": 0.25, "Wd": 1}},
     ["wallFriction", "not both"]),
    ("friction_zero_Wd", {"wallFriction": {"type": "HeleShaw", "mu_w": 0.25,
                                           "Wd": 0}},
     ["wallFriction", "'Wd'", "(0, inf)"]),
    ("friction_zero_Ureg", {"wallFriction": {"type": "HeleShaw", "F": 0.5,
                                             "Ureg": 0}},
     ["wallFriction", "'Ureg'", "(0, inf)"]),
    ("friction_F_word", {"wallFriction": {"type": "HeleShaw", "F": "high"}},
     ["wallFriction", "'F'", "high"]),
    ("friction_misspelled", {"wallFriction": {"type": "HeleShaw", "F": 0.5,
                                              "Ureq": 1e-3}},
     ["Unknown entry 'Ureq'", "wallFriction"]),
    ("friction_bad_type", {"wallFriction": {"type": "heleShaw", "F": 0.5}},
     ["wallFriction", "heleShaw", "HeleShaw", "none"]),
    ("friction_none_with_F", {"wallFriction": {"type": "none", "F": 0.5}},
     ["Unknown entry 'F'", "wallFriction"]),
    # dilatancy (linearDilatancy.H)
    ("dilatancy_phiMin_above_phiMax",
     {"dilatancy": dict(DIL, phiMin=0.7)}, ["dilatancy", "'phiMin'", "0.7",
                                            "(0, 0.6)"]),
    ("dilatancy_phiMin_equal_phiMax",
     {"dilatancy": dict(DIL, phiMin=0.6)}, ["'phiMin'", "(0, 0.6)"]),
    ("dilatancy_phiMax_above_one",
     {"dilatancy": dict(DIL, phiMax=1.2)}, ["'phiMax'", "1.2", "(0, 1]"]),
    ("dilatancy_phiMax_zero",
     {"dilatancy": dict(DIL, phiMax=0)}, ["'phiMax'", "(0, 1]"]),
    ("dilatancy_phiG_negative",
     {"dilatancy": dict(DIL, phiG=-0.2)}, ["'phiG'", "-0.2", "[0, inf)"]),
    ("dilatancy_relaxation_zero",
     {"dilatancy": dict(DIL, relaxation=0)}, ["'relaxation'", "(0, inf)"]),
    ("dilatancy_phiG_missing",
     {"dilatancy": {k: v for k, v in DIL.items() if k != "phiG"}},
     ["Missing entry 'phiG'"]),
    ("dilatancy_misspelled",
     {"dilatancy": dict(DIL, phi_g=0.2)}, ["Unknown entry 'phi_g'"]),
    ("dilatancy_bad_type",
     {"dilatancy": dict(DIL, type="quadratic")},
     ["dilatancy", "quadratic", "linear", "none"]),
]


@pytest.mark.parametrize("label,props,expect", BAD, ids=[b[0] for b in BAD])
def test_bad_granular_properties(case_dir, label, props, expect):
    make_column(case_dir)
    write_dict(os.path.join(case_dir, "constant", "granularProperties"),
               props)
    before = sorted(os.listdir(case_dir))
    rc, out = run("granularInterFoam", case_dir, check=False)
    assert rc != 0
    for text in expect:
        assert text in out, "message lacks %r:\n%s" % (text, out[-1500:])
    assert sorted(os.listdir(case_dir)) == before


def test_missing_granular_properties(case_dir):
    make_column(case_dir)
    os.remove(os.path.join(case_dir, "constant", "granularProperties"))
    rc, out = run("granularInterFoam", case_dir, check=False)
    assert rc != 0 and "granularProperties" in out


def _run_refused(case_dir, expect):
    before = {d: sorted(os.listdir(os.path.join(case_dir, d)))
              for d in os.listdir(case_dir)
              if os.path.isdir(os.path.join(case_dir, d))}
    rc, out = run("granularInterFoam", case_dir, check=False)
    assert rc != 0, out[-1500:]
    for text in expect:
        assert text in out, "message lacks %r:\n%s" % (text, out[-1500:])
    after = {d: sorted(os.listdir(os.path.join(case_dir, d)))
             for d in os.listdir(case_dir)
             if os.path.isdir(os.path.join(case_dir, d))}
    assert after == before            # nothing written, nothing removed


@pytest.mark.parametrize("key", ["maxViscosNo", "maxco", "maxDeltaTT",
                                 "adjustTimestep"])
def test_misspelled_time_control(case_dir, key):
    make_column(case_dir)
    path = os.path.join(case_dir, "system", "controlDict")
    with open(path, "a") as f:
        f.write("%s 5;\n" % key)
    _run_refused(case_dir, [key, "misspelled"])


def test_missing_field_file(case_dir):
    make_column(case_dir)
    os.remove(os.path.join(case_dir, "0", "U"))
    _run_refused(case_dir, ["U"])


def test_missing_patch_entry(case_dir):
    make_column(case_dir)
    path = os.path.join(case_dir, "0", "p_rgh")
    with open(path) as f:
        s = f.read()
    s2 = s.replace("atmosphere", "atmosphera", 1)
    assert s2 != s
    with open(path, "w") as f:
        f.write(s2)
    _run_refused(case_dir, ["atmosphere", "p_rgh"])
