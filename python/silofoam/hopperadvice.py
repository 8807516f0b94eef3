# SPDX-License-Identifier: GPL-3.0-or-later
"""What a conical hopper case is warned of (silomesh prints it): the
eta cap, the viscosity relaxation and the outer iterations that make its
flow rate depend on the loop, too few cells across the orifice, and its
numerics (docs/numerics.md "The conical hopper")."""

import os
import re

from . import presets
from .foamdict import FoamDictError, parse, read

__all__ = ["hopper_eta_relaxation", "viscosity_relaxation",
           "hopper_warnings"]

#: the conical hopper's outer loop (docs/numerics.md "2026-12-21"): the
#: lagged viscosity's fixed-point iteration circles unless the viscosity
#: is relaxed (fvSolution relaxationFactors/fields nu1) by at most
#: HOPPER_ETA_RELAXATION, and converges in HOPPER_OUTER_ITERATIONS
HOPPER_ETA_RELAXATION = 0.3
HOPPER_OUTER_ITERATIONS = 32
#: below this half-angle (degrees) the loop needs HOPPER_ETA_RELAXATION_STEEP
#: (measured at 15 degrees, where 0.3 still circles; the angles between 15
#: and 30 are not measured and get the stricter factor)
HOPPER_STEEP_ANGLE = 30.0
HOPPER_ETA_RELAXATION_STEEP = 0.2


def hopper_eta_relaxation(angle):
    """The weakest viscosity relaxation (the largest nu1 factor) under
    which a conical hopper of this half-angle's loop converged at 16
    cells across the orifice (at 15 degrees it did not with 32 or 48:
    docs/numerics.md "2026-12-21")."""
    return HOPPER_ETA_RELAXATION_STEEP if angle < HOPPER_STEEP_ANGLE \
        else HOPPER_ETA_RELAXATION


def viscosity_relaxation(fv_solution):
    """The grain viscosity's relaxation factor between outer iterations
    (an fvSolution's relaxationFactors/fields nu1; 1 where it has none).
    Only that block is read: the preset files it includes elsewhere need
    not exist yet."""
    with open(fv_solution) as f:
        m = re.search(r"(?ms)^relaxationFactors\s*\{.*?^\}", f.read())
    d = parse(m.group(0)) if m else {}
    return float(d.get("relaxationFactors", {}).get("fields", {}).get(
        "nu1", 1))


#: below this many cells across the orifice the face flux's pressure
#: smoothing chooses a conical hopper's state (docs/numerics.md "2026-12-20")
HOPPER_SMOOTHING_CELLS = 32


def hopper_warnings(case, geo):
    """What a conical hopper case should be told (docs/numerics.md "The
    conical hopper" and "2026-12-21"): its eta cap and outer
    iterations where they make the flow rate depend on the count, too few
    cells across the orifice for the flow rate to be the model's, and the
    flow rate's dependence on the time step and the cells."""
    lines = []
    cap = None
    try:
        tp = read(os.path.join(case, "constant", "transportProperties"))
        grains = tp[tp["phases"][0]]
        coeffs = grains.get(grains["transportModel"] + "Coeffs", grains)
        cap = coeffs.get("etaMaxCap", "min")
    except (OSError, FoamDictError, KeyError, IndexError, TypeError):
        pass
    if cap == "min":
        lines.append("etaMaxCap min on a conical hopper: its flow rate "
                     "then depends on the outer iterations' count (30 "
                     "degrees, 16 cells across the orifice: Q_hat 100.4, "
                     "146.0 and 94.3 with 4, 8 and 16); set 'etaMaxCap "
                     "harmonic;' in the grains' coefficients "
                     "(docs/numerics.md \"2026-12-20\", \"2026-12-20\")")
    eta = None
    try:
        eta = viscosity_relaxation(os.path.join(case, "system",
                                                "fvSolution"))
    except (OSError, FoamDictError, AttributeError, TypeError, ValueError):
        pass
    needed = hopper_eta_relaxation(geo.hopper["angle"])
    if eta is not None and eta > needed:
        lines.append("grain viscosity relaxation %g between outer "
                     "iterations on a %g-degree conical hopper: its lagged "
                     "viscosity then circles instead of converging, and "
                     "the flow rate follows the loop (30 degrees, 16 "
                     "cells, step 0.025: Q_hat 123.4 not relaxed with 8 "
                     "iterations, 167.4 with 0.5 and 16, 205.9 with 0.3 "
                     "and 32; below %g degrees 0.3 still circles: 15 "
                     "degrees 210.5 with 0.3, 255.0 with 0.2); set "
                     "'fields { nu1 %g; }' in fvSolution's "
                     "relaxationFactors (docs/numerics.md \"2026-12-21\")"
                     % (eta, geo.hopper["angle"], HOPPER_STEEP_ANGLE,
                        needed))
    try:
        own = presets.case_numerics(case)
    except (OSError, FoamDictError):
        own = {}
    pimple = own.get("fvSolution", {}).get("PIMPLE", {})
    transpose = own.get("fvSchemes", {}).get("viscousTranspose", {})
    outer = pimple.get("nOuterCorrectors", 1)
    if own and outer < HOPPER_OUTER_ITERATIONS:
        lines.append("%s outer iterations per step on a conical hopper: "
                     "with the viscosity relaxed by 0.3, 32 give Q_hat "
                     "205.9 and 64 give 206.3 (30 degrees, 16 cells); set "
                     "'nOuterCorrectors %d;' in fvSolution's PIMPLE"
                     % (outer, HOPPER_OUTER_ITERATIONS))
    if own and (transpose.get("wallTraction") != "zero"
                or pimple.get("ddtFluxCorrection") != "full"):
        lines.append("a conical hopper without its numerics (viscousTranspose "
                     "wallTraction %s, PIMPLE ddtFluxCorrection %s): include "
                     "$SILOFOAM_DIR/etc/caseDicts/conicalHopper/fvSchemes "
                     "and .../fvSolution after the preset (the "
                     "conicalHopper tutorial does; docs/numerics.md \"The "
                     "conical hopper\")" % (transpose.get("wallTraction"),
                                            pimple.get("ddtFluxCorrection")))
    cells = (geo.graded or {}).get("orificeCells")
    if cells is not None and cells < HOPPER_SMOOTHING_CELLS:
        lines.append("%d cells across the orifice of a conical hopper: "
                     "there the face flux's pressure smoothing chooses "
                     "between a flowing and a blocked, creeping orifice "
                     "(45 degrees, 16 cells, step 0.025, converged loops: "
                     "Q_hat 135.9 with the full flux correction, 101.1 "
                     "without it, 25.1 with U's relaxation factor 0.5); from "
                     "%d cells the corrections differ by a few per cent "
                     "(docs/numerics.md \"2026-12-20\")"
                     % (cells, HOPPER_SMOOTHING_CELLS))
    lines.append("conical hopper flow rates are not converged: with the "
                 "viscosity relaxed (0.3; 0.2 below 30 degrees) between 32 "
                 "outer iterations and the full flux correction, the "
                 "45-degree hopper (harmonic cap) gives Q_hat 211.5 and "
                 "221.7 with 32 and 48 cells across the orifice (+4.8 %), "
                 "the 60-degree one 195.6 and 209.3 (+7.0 %), the 30-degree "
                 "one 227.8 and 232.7 with 64 iterations (+2.1 %); "
                 "with 16 cells the 45- and 60-degree ones sit on other "
                 "branches (136.1, 21.4), and a 15-degree hopper's loop "
                 "converges with 16 cells only; compare cases at one mesh "
                 "and one time step only (docs/numerics.md \"2026-12-21\", "
                 "docs/hopper-table.md)")
    return lines
