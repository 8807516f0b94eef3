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


#: where the warnings' numbers are
DOC = 'docs/user-guide.md "What silomesh warns a conical hopper of"'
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
                     "then depends on the outer iterations' count; set "
                     "'etaMaxCap harmonic;' in the grains' coefficients "
                     "(%s)" % DOC)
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
                     "the flow rate follows the loop; set 'fields { nu1 "
                     "%g; }' in fvSolution's relaxationFactors (%g below "
                     "%g degrees; %s)" % (eta, geo.hopper["angle"], needed,
                                          HOPPER_ETA_RELAXATION_STEEP,
                                          HOPPER_STEEP_ANGLE, DOC))
    try:
        own = presets.case_numerics(case)
    except (OSError, FoamDictError):
        own = {}
    pimple = own.get("fvSolution", {}).get("PIMPLE", {})
    transpose = own.get("fvSchemes", {}).get("viscousTranspose", {})
    outer = pimple.get("nOuterCorrectors", 1)
    if own and outer < HOPPER_OUTER_ITERATIONS:
        lines.append("%s outer iterations per step on a conical hopper: "
                     "fewer than %d leave its relaxed loop unconverged; set "
                     "'nOuterCorrectors %d;' in fvSolution's PIMPLE (%s)"
                     % (outer, HOPPER_OUTER_ITERATIONS,
                        HOPPER_OUTER_ITERATIONS, DOC))
    if own and (transpose.get("wallTraction") != "zero"
                or pimple.get("ddtFluxCorrection") != "full"):
        lines.append("a conical hopper without its numerics (viscousTranspose "
                     "wallTraction %s, PIMPLE ddtFluxCorrection %s): include "
                     "$SILOFOAM_DIR/etc/caseDicts/conicalHopper/fvSchemes "
                     "and .../fvSolution after the preset, as the "
                     "conicalHopper tutorial does (%s)"
                     % (transpose.get("wallTraction"),
                        pimple.get("ddtFluxCorrection"), DOC))
    cells = (geo.graded or {}).get("orificeCells")
    if cells is not None and cells < HOPPER_SMOOTHING_CELLS:
        lines.append("%d cells across the orifice of a conical hopper: "
                     "below %d the face flux's pressure smoothing can choose "
                     "between a flowing and a blocked orifice (%s)"
                     % (cells, HOPPER_SMOOTHING_CELLS, DOC))
    lines.append("conical hopper flow rates are not converged: with a "
                 "converged loop they still change by several per cent from "
                 "32 to 48 cells across the orifice, and with 16 cells some "
                 "angles sit on other branches; compare cases at one mesh "
                 "and one time step, or estimate the grid error with "
                 "siloConverge (%s, docs/hopper-table.md)" % DOC)
    return lines
