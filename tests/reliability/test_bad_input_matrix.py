"""Bad input, generated: every coefficient of every model, and the case's
structure, broken one way at a time.

A grain column is run first to t = 0.2 (time directories 0, 0.1 and 0.2
and a postProcessing log): these are the "existing results".  Each broken
case is a copy of that case with one change; granularInterFoam (restarting
from 0.2) must

- exit non-zero,
- name the dictionary and the entry, and for a bad value also the value
  and the allowed range,
- leave every file it found untouched (content, size and modification time)
  and write no new file.

The coefficient table below generates, for each entry: each listed bad
value, not-a-number, a word instead of a number, the entry missing (unless
it is optional) and the entry misspelled (last letter's case flipped; an
optional entry misspelled must not be ignored).  The structural cases add
misspelled time-step controls, wrong model type names, a missing field file,
a patch name that does not exist and a missing granularProperties.
Inconsistent siloDict geometry is refused by silomesh, before any OpenFOAM
dictionary exists (tests/unit/test_silomesh.py).
"""

import hashlib
import os
import shutil

import pytest

from conftest import MEDIUM, WORK, transport_properties
from foamcase import run, write_dict
from solvercase import control
from verification.test_column_at_rest import make_column

TP, GP = "transportProperties", "granularProperties"
NONLOCAL = dict(MEDIUM, A=0.5, xiMax=10)
FRICTION = {"type": "HeleShaw", "F": 0.5, "Ureg": 1e-4}
FRICTION_MU_W = {"type": "HeleShaw", "mu_w": 0.25, "Wd": 1}
DILATANCY = {"type": "linear", "phiMax": 0.6, "phiMin": 0.2, "phiG": 0.2,
             "relaxation": 5}

# (model set-up, dictionary, entry, allowed range as the message states it,
#  bad values, optional entry[, texts that replace the generic ones])
COEFFICIENTS = [
    ("muI", TP, "mu_s", "[0, inf)", [-0.1], False),
    ("muI", TP, "dmu", "[0, inf)", [-1], False),
    ("muI", TP, "I0", "(0, inf)", [0, -0.6], False),
    ("muI", TP, "d", "(0, inf)", [0, -1], False),
    ("muI", TP, "etaMax", "(0, inf)", [0, -1800], False),
    # the phase dictionary is read by OpenFOAM's mixture, which does not
    # reject unknown entries: a misspelled rho is reported missing
    ("muI", TP, "rho", "(0, inf)", [0, -1], False,
     {"misspelled": "Missing entry 'rho'"}),
    ("nonlocal", TP, "A", "[0, inf)", [-0.5], False),
    ("nonlocal", TP, "xiMax", "(0, inf)", [0, -10], False),
    ("nonlocal", TP, "etaMax", "(0, inf)", [0], False),
    ("friction", GP, "F", "[0, inf)", [-0.5], False,
     {"missing": "either 'F' or both 'mu_w' and 'Wd'"}),
    ("friction", GP, "Ureg", "(0, inf)", [0, -1e-4], True),
    ("frictionMuW", GP, "mu_w", "[0, inf)", [-0.25], False),
    ("frictionMuW", GP, "Wd", "(0, inf)", [0, -1], False),
    ("dilatancy", GP, "phiMax", "(0, 1]", [0, 1.2], False),
    ("dilatancy", GP, "phiMin", "(0, 0.6)", [0, 0.6, 0.7], False),
    ("dilatancy", GP, "phiG", "[0, inf)", [-0.2], False),
    ("dilatancy", GP, "relaxation", "(0, inf)", [0, -5], False),
]


def model_dicts(model):
    """transportProperties and granularProperties of a model set-up."""
    tp = transport_properties(NONLOCAL if model == "nonlocal" else MEDIUM,
                              model="nonlocalFluidity"
                              if model == "nonlocal" else "muI")
    gp = {}
    if model == "friction":
        gp["wallFriction"] = dict(FRICTION)
    elif model == "frictionMuW":
        gp["wallFriction"] = dict(FRICTION_MU_W)
    elif model == "dilatancy":
        gp["dilatancy"] = dict(DILATANCY)
    return tp, gp


def coefficient_dict(tp, gp, model, entry):
    """The (sub-)dictionary that holds entry."""
    if model in ("muI", "nonlocal"):
        grains = tp["grains"]
        return grains if entry == "rho" else \
            grains[grains["transportModel"] + "Coeffs"]
    return gp["wallFriction" if model.startswith("friction")
              else "dilatancy"]


def typo(entry):
    """entry with the case of its last letter flipped."""
    i = max(i for i, c in enumerate(entry) if c.isalpha())
    return entry[:i] + entry[i].swapcase() + entry[i + 1:]


def coefficient_cases():
    for model, dict_name, entry, allowed, bad, optional, *special \
            in COEFFICIENTS:
        special = special[0] if special else {}
        label = "%s-%s" % (model, entry)
        for v in bad:
            yield ("%s=%g" % (label, v), model, entry, v,
                   [dict_name, "'%s'" % entry, "%g" % v, allowed])
        for word in ("nan", "abc"):
            yield ("%s=%s" % (label, word), model, entry, word,
                   [dict_name, "'%s'" % entry, "'%s', not a number" % word,
                    allowed])
        if not optional:
            yield (label + "-missing", model, entry, None,
                   [dict_name, special.get("missing",
                                           "Missing entry '%s'" % entry)])
        yield (label + "-misspelled", model, entry, ("typo",),
               [dict_name, special.get("misspelled", "Unknown entry '%s'"
                                       % typo(entry))])


COEFFICIENT_CASES = list(coefficient_cases()) + [
    # (label, model set-up, entry, value, texts)
    ("muI-etaMax=two_tokens", "muI", "etaMax", "1800 2",
     [TP, "etaMax", "tokens"]),
    ("muI-writeFields=maybe", "muI", "writeFields", "maybe",
     [TP, "writeFields", "not a switch"]),
    ("nonlocal-dmu=0_with_A", "nonlocal", "dmu", 0, [TP, "dmu", "A > 0"]),
    ("nonlocal-writeFields=maybe", "nonlocal", "writeFields", "maybe",
     [TP, "writeFields", "not a switch"]),
]

# (label, granularProperties entries, texts)
GRANULAR_CASES = [
    ("unknown_key", {"bodyForceDirectoin": "(1 0 0)"},
     [GP, "Unknown entry 'bodyForceDirectoin'"]),
    ("zero_body_force_direction", {"bodyForceDirection": "(0 0 0)"},
     [GP, "bodyForceDirection", "zero length"]),
    ("bad_viscousTranspose", {"viscousTranspose": "explicit"},
     [GP, "viscousTranspose", "explicit", "etaDifference"]),
    ("friction_F_and_mu_w",
     {"wallFriction": dict(FRICTION_MU_W, F=0.5)}, [GP, "not both"]),
    ("friction_no_coefficient", {"wallFriction": {"type": "HeleShaw"}},
     [GP, "either 'F' or both 'mu_w' and 'Wd'"]),
    ("friction_bad_type", {"wallFriction": dict(FRICTION, type="heleShaw")},
     [GP, "heleShaw", "HeleShaw", "none"]),
    ("friction_none_with_F", {"wallFriction": {"type": "none", "F": 0.5}},
     [GP, "Unknown entry 'F'"]),
    ("dilatancy_bad_type", {"dilatancy": dict(DILATANCY, type="quadratic")},
     [GP, "quadratic", "linear", "none"]),
    ("dilatancy_none_with_phiG", {"dilatancy": {"type": "none",
                                                "phiG": 0.2}},
     [GP, "Unknown entry 'phiG'"]),
]


@pytest.fixture(scope="module")
def prior_run():
    """A column case with results: time directories and postProcessing."""
    path = os.path.join(WORK, "test_bad_input_matrix", "prior")
    shutil.rmtree(path, ignore_errors=True)
    make_column(path)
    ctrl = control(0.2, 1e-3, 0.1, 0.05, extra={"functions": {
        "grainVolume": {"type": "volFieldValue",
                        "libs": '("libfieldFunctionObjects.so")',
                        "fields": "(alpha.grains)",
                        "operation": "volIntegrate", "regionType": "all",
                        "writeFields": "false", "log": "false"}}})
    write_dict(os.path.join(path, "system", "controlDict"), ctrl)
    run("granularInterFoam", path, log="log.granularInterFoam")
    assert os.path.isdir(os.path.join(path, "0.2"))
    assert os.path.isdir(os.path.join(path, "postProcessing", "grainVolume"))
    return path


def snapshot(case):
    out = {}
    for top, _, files in os.walk(case):
        for name in files:
            p = os.path.join(top, name)
            st = os.stat(p)
            with open(p, "rb") as f:
                digest = hashlib.sha1(f.read()).hexdigest()
            out[os.path.relpath(p, case)] = (st.st_size, st.st_mtime_ns,
                                             digest)
    return out


def copy_prior(prior, case_dir):
    shutil.rmtree(case_dir)
    shutil.copytree(prior, case_dir)
    os.remove(os.path.join(case_dir, "log.granularInterFoam"))


def refused(case_dir, expect, changed=()):
    """Run the solver; check the exit, the message and that nothing the
    case held (except the deliberately changed files) was touched."""
    before = snapshot(case_dir)
    rc, out = run("granularInterFoam", case_dir, check=False)
    after = snapshot(case_dir)
    assert rc != 0, out[-2000:]
    for text in expect:
        assert text in out, "message lacks %r:\n%s" % (text, out[-2000:])
    assert set(after) == set(before), \
        "files added or removed: %s" % (set(after) ^ set(before))
    touched = [p for p in before if before[p] != after[p]
               and p not in changed]
    assert not touched, "files overwritten: %s" % touched


@pytest.mark.parametrize("label,model,entry,value,expect", COEFFICIENT_CASES,
                         ids=[c[0] for c in COEFFICIENT_CASES])
def test_bad_coefficient(prior_run, case_dir, label, model, entry, value,
                         expect):
    copy_prior(prior_run, case_dir)
    tp, gp = model_dicts(model)
    target = coefficient_dict(tp, gp, model, entry)
    if value is None:
        del target[entry]
    elif value == ("typo",):
        target[typo(entry)] = target.pop(entry)
    else:
        target[entry] = value
    write_dict(os.path.join(case_dir, "constant", TP), tp)
    write_dict(os.path.join(case_dir, "constant", GP), gp)
    refused(case_dir, expect, changed=("constant/" + TP, "constant/" + GP))


@pytest.mark.parametrize("label,entries,expect", GRANULAR_CASES,
                         ids=[c[0] for c in GRANULAR_CASES])
def test_bad_granular_properties(prior_run, case_dir, label, entries, expect):
    copy_prior(prior_run, case_dir)
    write_dict(os.path.join(case_dir, "constant", GP), entries)
    refused(case_dir, expect, changed=("constant/" + GP,))


@pytest.mark.parametrize("model", ["muI", "nonlocalFluidity"])
def test_bad_transport_model_name(prior_run, case_dir, model):
    copy_prior(prior_run, case_dir)
    tp = transport_properties(NONLOCAL if model != "muI" else MEDIUM,
                              model=model)
    tp["grains"]["transportModel"] = model.lower()
    write_dict(os.path.join(case_dir, "constant", TP), tp)
    refused(case_dir, [model.lower(), model], changed=("constant/" + TP,))


@pytest.mark.parametrize("key", ["maxViscosNo", "maxco", "maxDeltaTT",
                                 "adjustTimestep"])
def test_misspelled_time_control(prior_run, case_dir, key):
    copy_prior(prior_run, case_dir)
    with open(os.path.join(case_dir, "system", "controlDict"), "a") as f:
        f.write("%s 5;\n" % key)
    refused(case_dir, ["controlDict", key, "misspelled"],
            changed=("system/controlDict",))


def test_missing_field_file(prior_run, case_dir):
    copy_prior(prior_run, case_dir)
    os.remove(os.path.join(case_dir, "0.2", "U"))
    refused(case_dir, ["0.2/U"])


def test_patch_name_that_does_not_exist(prior_run, case_dir):
    copy_prior(prior_run, case_dir)
    path = os.path.join(case_dir, "0.2", "p_rgh")
    with open(path) as f:
        s = f.read()
    s2 = s.replace("atmosphere", "atmosphera", 1)
    assert s2 != s
    with open(path, "w") as f:
        f.write(s2)
    refused(case_dir, ["atmosphere", "p_rgh"], changed=("0.2/p_rgh",))


def test_missing_granular_properties(prior_run, case_dir):
    copy_prior(prior_run, case_dir)
    os.remove(os.path.join(case_dir, "constant", GP))
    refused(case_dir, [GP])

