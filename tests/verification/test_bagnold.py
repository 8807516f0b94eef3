# SPDX-License-Identifier: GPL-3.0-or-later
"""Steady mu(I) flow down an inclined plane (Bagnold profile).

A layer of depth h on a rough (no-slip) bed inclined at theta, periodic
along the slope, air above and a no-slip lid.  With mu_s < tan(theta) <
mu_s + dmu, mu(I) = tan(theta) fixes a uniform inertial number

    I_theta = I0 (tan(theta) - mu_s)/(mu_s + dmu - tan(theta)),

the pressure is lithostatic, p = rho g cos(theta) (h - y), and

    u(y) = (2/3) I_theta sqrt(g cos(theta)) / d  (h^1.5 - (h - y)^1.5).

Gravity along the slope is applied as the explicit body force of
granularInterFoam (bodyForceDirection), so p_rgh stays periodic.

Checks, for both face interpolations of eta (fvSchemes interpolate(muEff)
linear and grainHarmonic), and with the courant scheme's converged steps
(SIMPLEC, 4 outer iterations, viscousTranspose wallTraction zero,
ddtFluxCorrection none): RMS(u - u_exact)/u_surface <= 0.02
over the grain cells and
max|p - p_exact| <= 1 % of rho g cos(theta) h.
"""

import math
import os

import numpy as np
import pytest

from conftest import MEDIUM
from foamcase import block_box, read_internal_scalar, read_internal_vector
from foamcase import run, write_dict
from silofoam import presets
from solvercase import control, fill_fields, schemes, write_common

TAN_THETA = 0.8
H_GRAIN = 20.0
H_DOMAIN = 25.0
NY = 50
END = 1200.0


def bagnold(y, c=MEDIUM, tan=TAN_THETA, h=H_GRAIN):
    cos = 1 / math.sqrt(1 + tan ** 2)
    I = c["I0"] * (tan - c["mu_s"]) / (c["mu_s"] + c["dmu"] - tan)
    u = (2.0 / 3.0) * I * math.sqrt(cos) / c["d"] * (
        h ** 1.5 - np.clip(h - y, 0, None) ** 1.5)
    p = cos * np.clip(h - y, 0, None)
    return u, p


#: The courant scheme's coupling and transpose term, as the presets give
#: them (etc/caseDicts/schemes/courant): converged steps without the
#: time-derivative flux correction
COURANT_PIMPLE = presets.numerics("fast")["fvSolution"]["PIMPLE"]
COURANT_TRANSPOSE = presets.numerics("fast")["fvSchemes"]["viscousTranspose"]
#: fvSchemes interpolate(muEff) of the two face viscosities
FACE_VISCOSITY = {"linear": "linear",
                  "harmonic": presets.face_viscosity("fast")}
#: The courant scheme's fvSchemes
COURANT_SCHEMES = schemes(FACE_VISCOSITY["harmonic"], COURANT_TRANSPOSE)


def make_bagnold_case(path, face_viscosity="linear", scheme="viscousLimit"):
    make_incline_case(path, TAN_THETA, H_GRAIN, H_DOMAIN, NY, END, END / 3,
                      0.1, {"type": "noSlip"}, face_viscosity, scheme)


def make_incline_case(path, tan, h_grain, h_domain, ny, end, write, max_dt,
                      bed, face_viscosity, scheme):
    """A periodic layer of grains of depth h_grain on a bed inclined at
    atan(tan), air above to h_domain and a no-slip lid, ny cells up;
    gravity along the slope as the explicit body force; the bed's U
    condition bed; the viscous-limit or the courant scheme's coupling and
    numerics."""
    theta = math.atan(tan)
    g = (math.sin(theta), -math.cos(theta), 0.0)
    # cyclic needs neighbourPatch of its own half: split into two patches
    patches = {
        "left": ("cyclic", ["xmin"], {"neighbourPatch": "right"}),
        "right": ("cyclic", ["xmax"], {"neighbourPatch": "left"}),
        "bed": ("wall", ["ymin"], {}),
        "lid": ("wall", ["ymax"], {}),
        "frontAndBack": ("empty", ["zmin", "zmax"], {}),
    }
    write_dict(os.path.join(path, "system", "blockMeshDict"),
               block_box(1, ny, 1, 10.0, h_domain, 1.0, patches))
    write_dict(os.path.join(path, "system", "controlDict"),
               control(end, 1e-3, write, max_dt))
    granular = {"bodyForceDirection": "(1 0 0)"}
    pimple = {"pRefPoint": "(5 %r 0.5)" % (h_domain - 0.1), "pRefValue": 0}
    transpose = None
    if scheme == "courant":
        transpose = COURANT_TRANSPOSE
        pimple.update(COURANT_PIMPLE)
    write_common(path, g, granular=granular, pimple_extra=pimple,
                 fv_schemes=schemes(FACE_VISCOSITY[face_viscosity],
                                    transpose))
    wall = {"type": "noSlip"}
    cyc = {"type": "cyclic"}
    empty = {"type": "empty"}
    fill_fields(
        path, h_grain, 10.0,
        {"left": cyc, "right": cyc, "bed": bed, "lid": wall,
         "frontAndBack": empty},
        {"left": cyc, "right": cyc,
         "bed": {"type": "fixedFluxPressure", "value": "uniform 0"},
         "lid": {"type": "fixedFluxPressure", "value": "uniform 0"},
         "frontAndBack": empty},
        {"left": cyc, "right": cyc, "bed": {"type": "zeroGradient"},
         "lid": {"type": "zeroGradient"}, "frontAndBack": empty})


def latest_time(path):
    times = [d for d in os.listdir(path)
             if d.replace(".", "").replace("e-", "").isdigit()]
    return max(times, key=float)


@pytest.mark.parametrize("face_viscosity,scheme", [
    ("linear", "viscousLimit"), ("harmonic", "viscousLimit"),
    ("harmonic", "courant")])
def test_bagnold_profile(case_dir, face_viscosity, scheme):
    make_bagnold_case(case_dir, face_viscosity, scheme)
    run("granularInterFoam", case_dir, log="log.granularInterFoam")
    t = latest_time(case_dir)
    assert abs(float(t) - END) < 1e-6
    run("postProcess -func writeCellCentres -time %s" % t, case_dir,
        log="log.cellCentres")
    C = read_internal_vector(os.path.join(case_dir, t, "C"))
    U = read_internal_vector(os.path.join(case_dir, t, "U"))
    p = read_internal_scalar(os.path.join(case_dir, t, "p"))
    y = C[:, 1]
    grain = y < H_GRAIN
    u_ex, p_ex = bagnold(y)
    u_s = bagnold(np.array([H_GRAIN]))[0][0]
    rms = math.sqrt(np.mean((U[grain, 0] - u_ex[grain]) ** 2)) / u_s
    cos = 1 / math.sqrt(1 + TAN_THETA ** 2)
    perr = np.max(np.abs(p[grain] - p_ex[grain])) / (cos * H_GRAIN)
    with open(os.path.join(case_dir, "result.txt"), "w") as f:
        f.write("rms_u_over_us %.6g\nmax_p_err %.6g\nu_s_exact %.6g\n"
                "u_s_sim %.6g\n" % (rms, perr, u_s, U[grain, 0].max()))
    print("Bagnold: RMS(u-u_exact)/u_s = %.4g, max p error = %.4g of "
          "rho g cos h" % (rms, perr))
    assert rms <= 0.02
    assert perr <= 0.01
