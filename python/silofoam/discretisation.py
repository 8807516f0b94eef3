# SPDX-License-Identifier: GPL-3.0-or-later
"""The measured discretisation error of a silo case's flow rate.

siloFlowRate's ± is the fit's statistical error only.  The grid error of the
presets is far larger (first order in dx, docs/accuracy.md), so each run
reports it beside the statistical one: measured for the tutorials' silos at
their presets, "not measured" for anything else.  The grid limit itself
is uncertain (± below); the error is quoted against its central value.

A case counts as a measured silo when its siloDict has the tutorial's
geometry (150 x 150 d, fill 140 d, W = 9.375 d, and for two orifices
L = 18.75 d), a preset, the base mu(I) at medium friction with
etaMax 1800, and no extension; and the preset's numerics, which the case
includes from etc/caseDicts/presets/<name>/, with no entry of them
overridden (silofoam.presets).
The numbers are the preset rows of docs/accuracy.md.
"""

import os

from . import presets, silodict
from .foamdict import FoamDictError, read

#: Grid limits (docs/accuracy.md, revised 2026-12-15 on 2026-12-15): the
#: converged-scheme family (graded meshes, harmonic face viscosity),
#: Q_hat extrapolated to dt -> 0 at 16, 24 and 32 orifice cells, then
#: Richardson over those three levels.  Two orifices: 59.98, ~60.7, ~61.1,
#: observed order 0.85, Q0 62.2-62.5 (62.3 at order 1).  One orifice:
#: 31.43, ~31.89, ~32.06, order 1.85, Q0 32.3 (32.6 at order 1).  The
#: uncertainty spans the order and the assumed dt slopes at 24 and 32
#: cells; it is not one fit's statistical error.
Q0_TWO, DQ0_TWO = 62.2, 0.6
Q0_ONE, DQ0_ONE = 32.4, 0.4


def _row(q, q0, dq0):
    return (q, round(q / q0 - 1, 3), q0, dq0)


#: (orifices, preset): (Q_hat of the preset, relative error, grid limit Q0,
#: its uncertainty)
MEASURED = {
    # the courant scheme (2026-12-19): graded 16, 32 and 48 orifice
    # cells, dt by maxCo 0.5 up to 0.025, t = 0 ... 16 from rest, fit
    # t >= 8; accurate is 40 cells with 8 outer iterations
    # (benchmarks/accuracy_per_second.py, docs/accuracy-per-second.md)
    (2, "fast"): _row(59.87, Q0_TWO, DQ0_TWO),
    (2, "courant32"): _row(60.61, Q0_TWO, DQ0_TWO),
    (2, "accurate"): _row(61.34, Q0_TWO, DQ0_TWO),
    (2, "courant48"): _row(60.62, Q0_TWO, DQ0_TWO),
    (2, "converged8"): _row(58.00, Q0_TWO, DQ0_TWO),
    (2, "converged16"): _row(59.34, Q0_TWO, DQ0_TWO),
    (2, "coarse"): _row(43.63, Q0_TWO, DQ0_TWO),
    (2, "standard"): _row(47.52, Q0_TWO, DQ0_TWO),
    (2, "fine"): _row(51.33, Q0_TWO, DQ0_TWO),
    (2, "graded8"): _row(47.49, Q0_TWO, DQ0_TWO),
    (2, "graded16"): _row(53.49, Q0_TWO, DQ0_TWO),
    (1, "fast"): _row(31.09, Q0_ONE, DQ0_ONE),
    (1, "courant32"): _row(31.76, Q0_ONE, DQ0_ONE),
    (1, "accurate"): _row(31.92, Q0_ONE, DQ0_ONE),
    (1, "courant48"): _row(32.04, Q0_ONE, DQ0_ONE),
    (1, "converged8"): _row(29.83, Q0_ONE, DQ0_ONE),
    (1, "converged16"): _row(31.09, Q0_ONE, DQ0_ONE),
    (1, "coarse"): _row(21.74, Q0_ONE, DQ0_ONE),
    (1, "standard"): _row(23.99, Q0_ONE, DQ0_ONE),
    (1, "fine"): _row(26.18, Q0_ONE, DQ0_ONE),
    (1, "graded8"): _row(23.97, Q0_ONE, DQ0_ONE),
    (1, "graded16"): _row(27.37, Q0_ONE, DQ0_ONE),
}

GEOMETRY = {"siloWidth": 150, "siloHeight": 150, "fillHeight": 140,
            "orificeWidth": 9.375}
SEPARATION = 18.75
MEDIUM = {"mu_s": 0.62, "dmu": 0.48, "etaMax": 1800}
SOURCE = "docs/accuracy.md"


def _why_not(case):
    """None if the case is a measured silo, else the reason it is not."""
    try:
        silo = read(os.path.join(case, "system", "siloDict"))
    except (OSError, FoamDictError):
        return "no siloDict"
    try:
        silodict.read_silo_dict(case, check_size=False)
    except silodict.GeometryError as err:
        return str(err)
    if silo.get("geometry", "planar") != "planar":
        return "geometry %s" % silo["geometry"]
    for k, v in GEOMETRY.items():
        if silo.get(k) != v:
            return "%s = %s, not the measured %s" % (k, silo.get(k), v)
    n = silo.get("nOrifices")
    if n == 2 and silo.get("separation") != SEPARATION:
        return "separation = %s, not the measured %s" % (
            silo.get("separation"), SEPARATION)
    if "orificeCells" in silo:
        return "orificeCells %s instead of the preset's" % silo["orificeCells"]
    if (n, silo.get("preset")) not in MEASURED:
        return "no measured preset (preset %s, %s orifices)" % (
            silo.get("preset", "none: cellsAcross"), n)
    try:
        tp = read(os.path.join(case, "constant", "transportProperties"))
        gp = read(os.path.join(case, "constant", "granularProperties"))
    except (OSError, FoamDictError) as err:
        return str(err)
    grains = tp.get("grains", {})
    if grains.get("transportModel") != "muI":
        return "transportModel %s, not muI" % grains.get("transportModel")
    coeffs = grains.get("muICoeffs", {})
    for k, v in MEDIUM.items():
        if coeffs.get(k) != v:
            return "%s = %s, not the measured %s" % (k, coeffs.get(k), v)
    for ext in ("wallFriction", "dilatancy"):
        if gp.get(ext, {}).get("type", "none") != "none":
            return "%s on" % ext
    # the preset's numerics as its files give them: nothing overridden
    try:
        name = presets.check(case, silo["preset"])
        changed = presets.changed(case, name)
    except (OSError, presets.PresetError, FoamDictError) as err:
        return str(err)
    if changed:
        file, key, got, want = changed[0]
        return "system/%s %s = %s, not the preset's %s" % (file, key, got,
                                                           want)
    return None


def measured_error(case):
    """{'relative', 'Q0', 'Q0_error', 'preset', 'source'} for a measured
    silo, or {'relative': None, 'note': why it is not measured}."""
    from . import converge
    est = converge.load(case)           # the case's own estimate first
    if est is not None and "relative" in est:
        return {"relative": est["relative"], "Q0": est["Q0"],
                "band": est["band"], "estimate": est["note"],
                "source": "siloConverge, %s" % converge.RESULT}
    why = _why_not(case)
    if why is not None:
        return {"relative": None,
                "note": "not measured for this case (%s); siloConverge "
                        "CASE runs it at three resolutions for an "
                        "estimate" % why}
    silo = read(os.path.join(case, "system", "siloDict"))
    n, preset = silo["nOrifices"], silo["preset"]
    _, rel, q0, dq0 = MEASURED[(n, preset)]
    return {"relative": rel, "Q0": q0, "Q0_error": dq0, "preset": preset,
            "orifices": n, "source": SOURCE}


def describe(err):
    """One line for the text output and the plot."""
    if err["relative"] is None:
        return "discretisation error: " + err["note"]
    if "band" in err:
        return ("discretisation error %+.1f %% against the grid limit %.2f "
                "(band %.2f ... %.2f; %s; %s)"
                % (100 * err["relative"], err["Q0"], err["band"][0],
                   err["band"][1], err["estimate"], err["source"]))
    return ("discretisation error %+.1f %% against the grid limit "
            "%.1f ± %.1f (preset %s, %s)"
            % (100 * err["relative"], err["Q0"], err["Q0_error"],
               err["preset"], err["source"]))
