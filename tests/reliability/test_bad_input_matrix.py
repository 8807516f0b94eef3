# SPDX-License-Identifier: GPL-3.0-or-later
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
from solvercase import control, solution
from verification.test_column_at_rest import make_column

TP, GP = "transportProperties", "granularProperties"
NONLOCAL = dict(MEDIUM, A=0.5, xiMax=10)
FRICTION = {"type": "HeleShaw", "F": 0.5, "Ureg": 1e-4}
FRICTION_MU_W = {"type": "HeleShaw", "mu_w": 0.25, "Wd": 1}
DILATANCY = {"type": "linear", "phiMax": 0.6, "phiMin": 0.2, "phiG": 0.2,
             "relaxation": 5}

# (model set-up, dictionary, entry, allowed range as the message states it,
#  bad values, optional entry[, texts that replace the generic ones]).
# An entry "phase.key" is key in that phase's dictionary of
# transportProperties, "sigma" the top-level one.  VALUES_ONLY: the bad
# values alone (the same check, already run with its other cases)
VALUES_ONLY = {"values only": True}
COEFFICIENTS = [
    ("muI", TP, "mu_s", "[0, 1e+15]", [-0.1], False),
    ("muI", TP, "dmu", "[0, 1e+15]", [-1], False),
    ("muI", TP, "I0", "(0, 1e+15]", [0, -0.6], False),
    ("muI", TP, "d", "(0, 1e+15]", [0, -1], False),
    ("muI", TP, "etaMax", "(0, 1e+15]", [0, -1800], False),
    # the phase dictionary is read by OpenFOAM's mixture, which does not
    # reject unknown entries: a misspelled rho is reported missing
    ("muI", TP, "rho", "(0, 1e+15]", [0, -1], False,
     {"misspelled": "Missing entry 'rho'"}),
    ("nonlocal", TP, "A", "[0, 1e+15]", [-0.5], False),
    ("nonlocal", TP, "xiMax", "(0, 1e+15]", [0, -10], False),
    ("nonlocal", TP, "etaMax", "(0, 1e+15]", [0], False),
    ("friction", GP, "F", "[0, 1e+15]", [-0.5], False,
     {"missing": "either 'F' or both 'mu_w' and 'Wd'"}),
    ("friction", GP, "Ureg", "(0, 1e+15]", [0, -1e-4], True),
    ("frictionMuW", GP, "mu_w", "[0, 1e+15]", [-0.25], False),
    ("frictionMuW", GP, "Wd", "(0, 1e+15]", [0, -1], False),
    ("dilatancy", GP, "phiMax", "(0, 1]", [0, 1.2], False),
    ("dilatancy", GP, "phiMin", "(0, 0.6)", [0, 0.6, 0.7], False),
    ("dilatancy", GP, "phiG", "[0, 1e+15]", [-0.2], False),
    ("dilatancy", GP, "relaxation", "(0, 1e+15]", [0, -5], False),
    # the air phase and the surface tension, read by OpenFOAM's mixture
    # without a range (a negative air density crashed the first step):
    # checked by the solver before the mixture, whatever the grain model
    ("muI", TP, "air.rho", "(0, 1e+15]", [0, -1.7e-3], False,
     {"misspelled": "Missing entry 'rho'"}),
    ("muI", TP, "air.nu", "(0, 1e+15]", [0, -0.15], False,
     {"misspelled": "Missing entry 'nu'"}),
    ("muI", TP, "sigma", "[0, 1e+15]", [-0.07], False,
     {"misspelled": "Missing entry 'sigma'"}),
] + [(model, TP, entry, allowed, bad, False, VALUES_ONLY)
     for model in ("nonlocal", "dilatancy")
     for entry, allowed, bad in (("air.rho", "(0, 1e+15]", [-1.7e-3]),
                                 ("air.nu", "(0, 1e+15]", [-0.15]),
                                 ("sigma", "[0, 1e+15]", [-0.07]))]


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
    """The (sub-)dictionary that holds entry, and entry's own key."""
    if "." in entry:
        phase, key = entry.split(".")
        return tp[phase], key
    if entry == "sigma":
        return tp, entry
    return _model_dict(tp, gp, model, entry), entry


def _model_dict(tp, gp, model, entry):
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
        key = entry.split(".")[-1]
        for v in bad:
            yield ("%s=%g" % (label, v), model, entry, v,
                   [dict_name, "'%s'" % key, "%g" % v, allowed])
        if special.get("values only"):
            continue
        for word in ("nan", "abc"):
            yield ("%s=%s" % (label, word), model, entry, word,
                   [dict_name, "'%s'" % key, "'%s', not a number" % word,
                    allowed])
        if not optional:
            yield (label + "-missing", model, entry, None,
                   [dict_name, special.get("missing",
                                           "Missing entry '%s'" % key)])
        yield (label + "-misspelled", model, entry, ("typo",),
               [dict_name, special.get("misspelled", "Unknown entry '%s'"
                                       % typo(key))])


COEFFICIENT_CASES = list(coefficient_cases()) + [
    # (label, model set-up, entry, value, texts)
    ("muI-etaMax=two_tokens", "muI", "etaMax", "1800 2",
     [TP, "etaMax", "tokens"]),
    ("muI-air.rho=dimensioned_negative", "muI", "air.rho",
     "[1 -3 0 0 0 0 0] -0.0017", [TP, "'rho'", "-0.0017", "(0, 1e+15]"]),
    ("muI-air.nu=wrong_dimensions", "muI", "air.nu",
     "[1 -3 0 0 0 0 0] 0.15", [TP, "nu", "dimensions"]),
    ("muI-sigma=constant_model_negative", "muI", "sigma",
     {"type": "constant", "sigma": -0.07},
     [TP, "'sigma'", "-0.07", "[0, 1e+15]"]),
    ("muI-writeFields=maybe", "muI", "writeFields", "maybe",
     [TP, "writeFields", "not a switch"]),
    ("nonlocal-dmu=0_with_A", "nonlocal", "dmu", 0, [TP, "dmu", "A > 0"]),
    ("nonlocal-writeFields=maybe", "nonlocal", "writeFields", "maybe",
     [TP, "writeFields", "not a switch"]),
    ("nonlocal-wallFluidity=zerogradient", "nonlocal", "wallFluidity",
     "zerogradient", [TP, "wallFluidity", "zerogradient", "zeroGradient",
                      "local"]),
]

# (label, granularProperties entries, texts)
GRANULAR_CASES = [
    ("unknown_key", {"bodyForceDirectoin": "(1 0 0)"},
     [GP, "Unknown entry 'bodyForceDirectoin'"]),
    ("zero_body_force_direction", {"bodyForceDirection": "(0 0 0)"},
     [GP, "bodyForceDirection", "zero length"]),
    ("moved_faceViscosity", {"faceViscosity": "harmonic"},
     [GP, "faceViscosity", "numerical choice", "system/fvSchemes",
      "interpolate(muEff)"]),
    ("moved_viscousTranspose", {"viscousTranspose": "none"},
     [GP, "viscousTranspose", "numerical choice", "system/fvSchemes"]),
    ("moved_ddtFluxCorrection", {"ddtFluxCorrection": "full"},
     [GP, "ddtFluxCorrection", "numerical choice", "system/fvSolution PIMPLE"]),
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
    ("dilatancy_bad_divergenceSign",
     {"dilatancy": dict(DILATANCY, divergenceSign="Paper")},
     [GP, "divergenceSign", "Paper", "massConserving", "paper"]),
    ("dilatancy_none_with_phiG", {"dilatancy": {"type": "none",
                                                "phiG": 0.2}},
     [GP, "Unknown entry 'phiG'"]),
]


ETA_DIFFERENCE = {"type": "etaDifference"}

# (label, fvSchemes entries, texts): the numerics of the viscous stress
SCHEMES_CASES = [
    ("transpose_bad_type", {"viscousTranspose": {"type": "explicit"}},
     ["fvSchemes/viscousTranspose", "explicit", "etaDifference", "interFoam",
      "none"]),
    ("transpose_misspelled_dict", {"viscousTranpose": ETA_DIFFERENCE},
     ["fvSchemes", "Unknown entry 'viscousTranpose'"]),
    ("transpose_bad_wallTraction",
     {"viscousTranspose": dict(ETA_DIFFERENCE, wallTraction="none")},
     ["viscousTranspose", "wallTraction", "none", "cellGradient", "zero"]),
    ("transpose_bad_stabilisationFaces",
     {"viscousTranspose": dict(ETA_DIFFERENCE, stabilisationFaces="inner")},
     ["viscousTranspose", "stabilisationFaces", "inner", "all", "bulk"]),
    ("transpose_negative_stabilisation",
     {"viscousTranspose": dict(ETA_DIFFERENCE, stabilisation=-1)},
     ["viscousTranspose", "stabilisation", "-1", "[0, 10]"]),
    ("transpose_misspelled_entry",
     {"viscousTranspose": dict(ETA_DIFFERENCE, stabilization=1)},
     ["viscousTranspose", "Unknown entry 'stabilization'"]),
    ("transpose_stabilisation_without_etaDifference",
     {"viscousTranspose": {"type": "none", "stabilisation": 1}},
     ["viscousTranspose", "Unknown entry 'stabilisation'"]),
    ("grainHarmonic_alphaBulk_above_1",
     {"interpolationSchemes": {"default": "linear", "interpolate(muEff)":
                               "grainHarmonic alpha.grains 1.5"}},
     ["grainHarmonic", "1.5", "(0, 1]"]),
    ("grainHarmonic_no_alphaBulk",
     {"interpolationSchemes": {"default": "linear", "interpolate(muEff)":
                               "grainHarmonic alpha.grains"}},
     ["grainHarmonic", "alpha.grains 0.99"]),
    ("grainHarmonic_unknown_alpha",
     {"interpolationSchemes": {"default": "linear", "interpolate(muEff)":
                               "grainHarmonic alpha.sand 0.99"}},
     ["grainHarmonic", "no field alpha.sand", "alpha.grains"]),
]

# (label, PIMPLE entries, texts)
PIMPLE_CASES = [
    ("bad_ddtFluxCorrection", {"ddtFluxCorrection": "off"},
     ["fvSolution", "ddtFluxCorrection", "off", "standard", "full", "none"]),
    ("misspelled_pimple_entry", {"ddtFluxCorection": "none"},
     ["fvSolution", "Unknown entry 'ddtFluxCorection'"]),
    ("bad_eta_change_norm", {"nOuterCorrectors": 4, "residualControl": {
        "nu1": {"tolerance": 1e-3, "relTol": 0, "norm": "mean"}}},
     ["residualControl.nu1", "norm", "mean", "max", "cellMean", "cellMax"]),
    ("misspelled_eta_change_entry", {"nOuterCorrectors": 4,
                                     "residualControl": {
        "nu1": {"tolerance": 1e-3, "relTol": 0, "nrom": "cellMean"}}},
     ["residualControl.nu1", "Unknown entry 'nrom'"]),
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
    """The prior run, set to continue to t = 0.3: a case that is not
    refused would run and write 0.3 (caught by refused())."""
    shutil.rmtree(case_dir)
    shutil.copytree(prior, case_dir)
    os.remove(os.path.join(case_dir, "log.granularInterFoam"))
    path = os.path.join(case_dir, "system", "controlDict")
    with open(path) as f:
        s = f.read()
    assert "endTime 0.2;" in s
    with open(path, "w") as f:
        f.write(s.replace("endTime 0.2;", "endTime 0.3;"))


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
    return out


@pytest.mark.parametrize("label,model,entry,value,expect", COEFFICIENT_CASES,
                         ids=[c[0] for c in COEFFICIENT_CASES])
def test_bad_coefficient(prior_run, case_dir, label, model, entry, value,
                         expect):
    copy_prior(prior_run, case_dir)
    tp, gp = model_dicts(model)
    target, key = coefficient_dict(tp, gp, model, entry)
    if value is None:
        del target[key]
    elif value == ("typo",):
        target[typo(key)] = target.pop(key)
    else:
        target[key] = value
    write_dict(os.path.join(case_dir, "constant", TP), tp)
    write_dict(os.path.join(case_dir, "constant", GP), gp)
    refused(case_dir, expect, changed=("constant/" + TP, "constant/" + GP))


@pytest.mark.parametrize("label,entries,expect", GRANULAR_CASES,
                         ids=[c[0] for c in GRANULAR_CASES])
def test_bad_granular_properties(prior_run, case_dir, label, entries, expect):
    copy_prior(prior_run, case_dir)
    write_dict(os.path.join(case_dir, "constant", GP), entries)
    refused(case_dir, expect, changed=("constant/" + GP,))


@pytest.mark.parametrize("label,entries,expect", SCHEMES_CASES,
                         ids=[c[0] for c in SCHEMES_CASES])
def test_bad_viscous_stress_numerics(prior_run, case_dir, label, entries,
                                     expect):
    from solvercase import SCHEMES
    copy_prior(prior_run, case_dir)
    schemes = dict(SCHEMES, **entries)
    write_dict(os.path.join(case_dir, "system", "fvSchemes"), schemes)
    refused(case_dir, expect, changed=("system/fvSchemes",))


@pytest.mark.parametrize("label,entries,expect", PIMPLE_CASES,
                         ids=[c[0] for c in PIMPLE_CASES])
def test_bad_pimple_entry(prior_run, case_dir, label, entries, expect):
    copy_prior(prior_run, case_dir)
    write_dict(os.path.join(case_dir, "system", "fvSolution"),
               solution(entries))
    refused(case_dir, expect, changed=("system/fvSolution",))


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


def test_full_ddt_flux_correction_needs_euler(prior_run, case_dir):
    """ddtFluxCorrection full cancels 1/dt of the Euler scheme only."""
    from solvercase import SCHEMES
    copy_prior(prior_run, case_dir)
    write_dict(os.path.join(case_dir, "system", "fvSolution"),
               solution({"ddtFluxCorrection": "full"}))
    schemes = dict(SCHEMES, ddtSchemes={"default": "CrankNicolson 0.9"})
    write_dict(os.path.join(case_dir, "system", "fvSchemes"), schemes)
    refused(case_dir, ["fvSolution", "ddtFluxCorrection", "full", "Euler",
                       "CrankNicolson", "allowed with CrankNicolson: "
                       "standard, none"],
            changed=("system/fvSolution", "system/fvSchemes"))


def test_missing_granular_properties(prior_run, case_dir):
    copy_prior(prior_run, case_dir)
    os.remove(os.path.join(case_dir, "constant", GP))
    refused(case_dir, [GP])



# --- Start-up checks: time controls, solution controls and
# initial fields are refused before the first step (startupChecks.H).
# (label, controlDict entries, texts); each value is set in the prior
# run's controlDict, which restarts from t = 0.2.
POSITIVE = "(0, 1e+15]"
CONTROL_CASES = [
    ("deltaT=-1", {"deltaT": -1}, ["'deltaT'", "-1", POSITIVE]),
    ("deltaT=0", {"deltaT": 0}, ["'deltaT'", "= 0", POSITIVE]),
    ("deltaT=abc", {"deltaT": "abc"}, ["'deltaT'", "'abc', not a number"]),
    ("endTime_before_start", {"endTime": 0.1},
     ["'endTime'", "0.1", "not after the start time 0.2", "nothing to do",
      "(0.2, 1e+15]"]),
    ("endTime_at_start", {"endTime": 0.2},
     ["'endTime'", "not after the start time 0.2", "nothing to do"]),
    ("fixed_step_past_endTime", {"adjustTimeStep": "no", "deltaT": 0.5},
     ["'endTime'", "0.3", "less than half a time step", "nothing to do"]),
    ("writeInterval=0", {"writeInterval": 0},
     ["'writeInterval'", "= 0", POSITIVE]),
    ("writeInterval=-0.1", {"writeInterval": -0.1},
     ["'writeInterval'", "-0.1", POSITIVE]),
    ("purgeWrite=-1", {"purgeWrite": -1},
     ["'purgeWrite'", "-1", "[0, 1e+15]"]),
    ("maxCo=0", {"maxCo": 0}, ["'maxCo'", "= 0", POSITIVE]),
    ("maxCo=-0.5", {"maxCo": -0.5}, ["'maxCo'", "-0.5", POSITIVE]),
    ("maxCo=1e300", {"maxCo": 1e300}, ["'maxCo'", "1e+300", POSITIVE]),
    ("maxAlphaCo=-1", {"maxAlphaCo": -1}, ["'maxAlphaCo'", "-1", POSITIVE]),
    ("maxDeltaT=0", {"maxDeltaT": 0}, ["'maxDeltaT'", "= 0", POSITIVE]),
    ("maxViscousNo=0", {"maxViscousNo": 0},
     ["'maxViscousNo'", "= 0", POSITIVE]),
    ("maxViscousNo=-5", {"maxViscousNo": -5},
     ["'maxViscousNo'", "-5", POSITIVE]),
]


def set_entries(path, entries):
    """Replace (or append) top-level 'key value;' lines of a dictionary."""
    import re
    with open(path) as f:
        s = f.read()
    for key, value in entries.items():
        line = "%s %s;" % (key, value)
        s, n = re.subn(r"(?m)^%s\s+[^;\n]*;" % re.escape(key), line, s)
        if n == 0:
            s += "\n" + line + "\n"
    with open(path, "w") as f:
        f.write(s)


@pytest.mark.parametrize("label,entries,expect", CONTROL_CASES,
                         ids=[c[0] for c in CONTROL_CASES])
def test_bad_time_control(prior_run, case_dir, label, entries, expect):
    copy_prior(prior_run, case_dir)
    set_entries(os.path.join(case_dir, "system", "controlDict"), entries)
    refused(case_dir, ["system/controlDict"] + expect,
            changed=("system/controlDict",))


# (label, where in fvSolution, entry, value, allowed range)
SOLUTION_CASES = [
    ("nOuterCorrectors=0", "PIMPLE", "nOuterCorrectors", 0, "[1, 1000]"),
    ("nCorrectors=0", "PIMPLE", "nCorrectors", 0, "[1, 1000]"),
    ("nCorrectors=-1", "PIMPLE", "nCorrectors", -1, "[1, 1000]"),
    ("nNonOrthogonalCorrectors=-1", "PIMPLE", "nNonOrthogonalCorrectors",
     -1, "[0, 1000]"),
    ("nAlphaCorr=0", '"alpha.grains.*"', "nAlphaCorr", 0, "[1, 1000]"),
    ("nAlphaSubCycles=0", '"alpha.grains.*"', "nAlphaSubCycles", 0,
     "[1, 1000]"),
    ("nLimiterIter=0", '"alpha.grains.*"', "nLimiterIter", 0, "[1, 1000]"),
    ("cAlpha=-1", '"alpha.grains.*"', "cAlpha", -1, "[0, 1e+15]"),
    ("U-tolerance=-1", '"U.*"', "tolerance", -1, "[0, 1e+15]"),
    ("p_rgh-relTol=1", "p_rgh", "relTol", 1, "[0, 1)"),
    ("p_rgh-relTol=-0.01", "p_rgh", "relTol", -0.01, "[0, 1)"),
    ("pcorr-maxIter=0", '"pcorr.*"', "maxIter", 0, "[1, 1e+15]"),
]


@pytest.mark.parametrize("label,where,entry,value,allowed", SOLUTION_CASES,
                         ids=[c[0] for c in SOLUTION_CASES])
def test_bad_solution_control(prior_run, case_dir, label, where, entry,
                              value, allowed):
    from solvercase import solution
    copy_prior(prior_run, case_dir)
    sol = solution()
    target = sol["PIMPLE"] if where == "PIMPLE" else sol["solvers"][where]
    target[entry] = value
    write_dict(os.path.join(case_dir, "system", "fvSolution"), sol)
    refused(case_dir, ["system/fvSolution", "'%s'" % entry, "%g" % value,
                       allowed], changed=("system/fvSolution",))


def replace_internal_field(path, text):
    """Set internalField of an ascii field file to text."""
    import re
    with open(path) as f:
        s = f.read()
    s2, n = re.subn(r"internalField\s+(uniform[^;]*|nonuniform[^;]*\))\s*;",
                    "internalField " + text + ";", s, count=1, flags=re.S)
    assert n == 1, path
    with open(path, "w") as f:
        f.write(s2)


@pytest.mark.parametrize("value", [1.5, -0.5])
def test_initial_alpha_out_of_range(prior_run, case_dir, value):
    copy_prior(prior_run, case_dir)
    replace_internal_field(os.path.join(case_dir, "0.2", "alpha.grains"),
                           "uniform %g" % value)
    out = refused(case_dir, ["0.2/alpha.grains", "of", "cells are outside",
                             "with %g" % value, "[-0.01, 1.01]"],
                  changed=("0.2/alpha.grains",))
    assert "deltaT" not in out, "no time-step advice for a bad initial field"


def set_binary_value(case, field, cell, value):
    """Write the start time's fields in binary (foamFormatConvert) and set
    one value of field's internalField: ascii files cannot carry a
    non-finite number (OpenFOAM's reader refuses 'inf'), a binary one, as
    written by a broken pre-processor, can.  For a vector, the y component
    is set."""
    import struct
    set_entries(os.path.join(case, "system", "controlDict"),
                {"writeFormat": "binary"})
    run("foamFormatConvert -time 0.2", case)
    path = os.path.join(case, "0.2", field)
    with open(path, "rb") as f:
        s = bytearray(f.read())
    i = s.index(b"internalField")
    kind = b"vector" if s.startswith(b"nonuniform List<vector>", i + 16) \
        else b"scalar"
    start = s.index(b"(", i) + 1                    # first byte of the list
    offset = start + (cell*24 + 8 if kind == b"vector" else cell*8)
    s[offset:offset + 8] = struct.pack("<d", value)
    with open(path, "wb") as f:
        f.write(bytes(s))


@pytest.mark.parametrize("field", ["U", "p_rgh", "alpha.grains"])
def test_initial_field_not_finite(prior_run, case_dir, field):
    """A non-finite initial value is refused before the first step, with
    the file, the count and the first cell named."""
    copy_prior(prior_run, case_dir)
    set_binary_value(case_dir, field, 17, float("inf"))
    out = refused(case_dir, ["0.2/" + field, "1 of 300 cells", "not finite",
                             "the first is cell 17"])
    assert "Starting time loop" not in out


def test_initial_fluidity_not_finite(prior_run, case_dir):
    """The nonlocal model's g, read from the start time, must be finite."""
    copy_prior(prior_run, case_dir)
    tp, _ = model_dicts("nonlocal")
    write_dict(os.path.join(case_dir, "constant", TP), tp)
    with open(os.path.join(case_dir, "0.2", "alpha.grains")) as f:
        s = f.read()
    s = s.replace("alpha.grains;", "fluidity.grains;", 1)
    s = s.replace("[0 0 0 0 0 0 0]", "[0 0 -1 0 0 0 0]", 1)
    with open(os.path.join(case_dir, "0.2", "fluidity.grains"), "w") as f:
        f.write(s)
    set_binary_value(case_dir, "fluidity.grains", 5, float("nan"))
    out = refused(case_dir, ["0.2/fluidity.grains", "not finite",
                             "the first is cell 5"])
    assert "Starting time loop" not in out


def test_gravity_out_of_range(prior_run, case_dir):
    """constant/g is read by OpenFOAM without a range: a magnitude past
    1e+15 is refused before the first step."""
    import re
    copy_prior(prior_run, case_dir)
    path = os.path.join(case_dir, "constant", "g")
    with open(path) as f:
        s = f.read()
    s2, n = re.subn(r"value\s+\([^)]*\)", "value (0 -1e300 0)", s)
    assert n == 1, s
    with open(path, "w") as f:
        f.write(s2)
    refused(case_dir, ["constant/g", "'value'", "1e+300", "[0, 1e+15]"],
            changed=("constant/g",))


@pytest.mark.parametrize("phases", ["(grains)", "(grains air water)"],
                         ids=["one", "three"])
def test_phases_not_two(prior_run, case_dir, phases):
    copy_prior(prior_run, case_dir)
    tp, _ = model_dicts("muI")
    tp["phases"] = phases
    write_dict(os.path.join(case_dir, "constant", TP), tp)
    n = len(phases.split())
    refused(case_dir, [TP, "'phases'", "names %d phases" % n,
                       "allowed: two"], changed=("constant/" + TP,))
