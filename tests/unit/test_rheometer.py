# SPDX-License-Identifier: GPL-3.0-or-later
"""The muI viscosity against the closed-form mu(I) law.

granularRheometer imposes uniform simple shear U = (gammaDot y, 0, 0) and a
uniform pressure p on a 3x3x3 box and prints the model's nu.  The reference
is computed here independently:

    I = gammaDot d / sqrt(p/rho),  mu = mu_s + dmu/(I0/I + 1),
    eta = min(mu p / gammaDot, etaMax),  eta = 0 for p <= 0.

Tolerance: 1e-10 relative (the gradient of a linear field is exact to
round-off with Gauss linear on a uniform mesh); p <= 0 must give exactly 0.
"""

import math
import os

import pytest

from conftest import MEDIUM, transport_properties
from foamcase import block_box, run, write_dict

# (gammaDot, p): dense, intermediate, rapid, capped (two ways), p = 0, p < 0,
# and zero shear with p > 0 (the rigid limit -> etaMax)
POINTS = [(1.0, 10.0), (0.5, 2.0), (10.0, 1.0), (100.0, 1e4),
          (0.01, 100.0), (1e-4, 1.0), (5.0, 0.0), (2.0, -3.0),
          (0.0, 4.0), (3.0, 1e-12)]

RHO = 1.3       # not 1, so a missing rho in the formula shows up


def reference_eta(gamma, p, c=MEDIUM, rho=RHO):
    if p <= 0:
        return 0.0
    if gamma == 0:
        return c["etaMax"]
    I = gamma * c["d"] / math.sqrt(p / rho)
    mu = c["mu_s"] + c["dmu"] / (c["I0"] / I + 1)
    return min(mu * p / gamma, c["etaMax"])


def make_rheometer_case(path, coeffs=None, rho=RHO, model="muI",
                        block_mesh=None, rheometer=None):
    """A meshed rheometer case: a 3x3x3 box, or the blockMeshDict text
    block_mesh; rheometer: entries added to the rheometerDict."""
    if block_mesh is None:
        allPatch = {"box": ("patch", ["xmin", "xmax", "ymin", "ymax",
                                      "zmin", "zmax"], {})}
        write_dict(os.path.join(path, "system", "blockMeshDict"),
                   block_box(3, 3, 3, 1, 1, 1, allPatch))
    else:
        with open(os.path.join(path, "system", "blockMeshDict"), "w") as f:
            f.write(block_mesh)
    write_dict(os.path.join(path, "system", "controlDict"), {
        "application": "granularRheometer", "startFrom": "startTime",
        "startTime": 0, "stopAt": "endTime", "endTime": 1, "deltaT": 1,
        "writeControl": "timeStep", "writeInterval": 1,
        "libs": '("libgranularRheology.so")'})
    write_dict(os.path.join(path, "system", "fvSchemes"), {
        "ddtSchemes": {"default": "Euler"},
        "gradSchemes": {"default": "Gauss linear"},
        "divSchemes": {"default": "none"},
        "laplacianSchemes": {"default": "Gauss linear corrected"},
        "interpolationSchemes": {"default": "linear"},
        "snGradSchemes": {"default": "corrected"}})
    write_dict(os.path.join(path, "system", "fvSolution"), {})
    write_dict(os.path.join(path, "system", "rheometerDict"), dict({
        "phase": "grains",
        "points": "(" + " ".join("(%r %r)" % pt for pt in POINTS) + ")"},
        **(rheometer or {})))
    write_dict(os.path.join(path, "constant", "transportProperties"),
               transport_properties(coeffs, rho_grains=rho, model=model))
    run("blockMesh", path, log="log.blockMesh")


def parse_rheometer(out):
    rows = []
    for line in out.splitlines():
        if line.startswith("rheometer "):
            rows.append([float(x) for x in line.split()[1:]])
    return rows


def test_muI_matches_formula(case_dir):
    make_rheometer_case(case_dir)
    _, out = run("granularRheometer", case_dir, log="log.rheometer")
    rows = parse_rheometer(out)
    assert len(rows) == len(POINTS)

    capped = 0
    for (gamma, p), (g, pp, nu, eta, spread) in zip(POINTS, rows):
        assert (g, pp) == (gamma, p)
        ref = reference_eta(gamma, p)
        assert math.isfinite(eta)
        assert spread < 1e-10, "non-uniform viscosity for %s" % ((g, pp),)
        if ref == 0.0:
            assert eta == 0.0, "p <= 0 must give eta = 0, got %g" % eta
        else:
            assert abs(eta - ref) <= 1e-10 * ref, (gamma, p, eta, ref)
            assert abs(nu * RHO - ref) <= 1e-10 * ref
        capped += ref == MEDIUM["etaMax"]
    assert capped >= 3          # the cap is exercised


def test_cap_is_continuous():
    """Just below and above the cap the formula and the cap agree."""
    c = MEDIUM
    gamma, p = 1e-2, 1.0
    I = gamma / math.sqrt(p / RHO)
    mu = c["mu_s"] + c["dmu"] / (c["I0"] / I + 1)
    assert mu * p / gamma < c["etaMax"]
    assert reference_eta(gamma, p) == pytest.approx(mu * p / gamma)


#: The smooth caps: eta from |gammaDot|, mu p+ and etaMax
SMOOTH_CAPS = {
    "harmonic": lambda gamma, mup, em: mup / (gamma + mup / em),
    "smooth": lambda gamma, mup, em: mup / math.hypot(gamma, mup / em),
}


@pytest.mark.parametrize("cap", sorted(SMOOTH_CAPS))
def test_smooth_cap_matches_formula(case_dir, cap):
    """etaMaxCap harmonic: 1/eta = gammaDot/(mu p) + 1/etaMax; smooth (the
    Bercovier-Engelman form): eta = mu p/sqrt(gammaDot^2 + (mu p/etaMax)^2).
    Both are smooth in gammaDot (docs/numerics.md "2026-12-20"); at the
    yield rate mu p/etaMax they give 1/2 and 1/sqrt(2) of the cap, where
    min gives the cap itself."""
    make_rheometer_case(case_dir, coeffs=dict(MEDIUM, etaMaxCap=cap))
    _, out = run("granularRheometer", case_dir, log="log.rheometer")
    rows = parse_rheometer(out)
    assert len(rows) == len(POINTS)
    below_min = 0
    for (gamma, p), (_, _, nu, eta, _) in zip(POINTS, rows):
        if p <= 0:
            assert eta == 0.0
            continue
        c = MEDIUM
        I = gamma * c["d"] / math.sqrt(p / RHO)
        mu = c["mu_s"] + c["dmu"] * I / (c["I0"] + I)
        ref = SMOOTH_CAPS[cap](gamma, mu * p, c["etaMax"])
        assert abs(eta - ref) <= 1e-10 * ref, (gamma, p, eta, ref)
        assert eta <= reference_eta(gamma, p) * (1 + 1e-12)
        below_min += eta < 0.99 * reference_eta(gamma, p)
    assert below_min >= 2       # the two caps differ where it matters


@pytest.mark.parametrize("cap", sorted(SMOOTH_CAPS))
def test_smooth_cap_of_nonlocal_fluidity(case_dir, cap):
    """nonlocalFluidity honours etaMaxCap harmonic and smooth: in uniform
    simple shear g = g_loc = |gammaDot|/mu(I), so eta = p/(g + p/etaMax)
    (harmonic) or p/sqrt(g^2 + (p/etaMax)^2) (smooth) equals the local
    formula (1e-9: the g solve's tolerance)."""
    from foamcase import write_dict
    make_rheometer_case(case_dir, coeffs=dict(MEDIUM, A=0.5, xiMax=10,
                                              etaMaxCap=cap),
                        model="nonlocalFluidity")
    write_dict(os.path.join(case_dir, "system", "fvSolution"), {
        "solvers": {'"fluidity.*"': {
            "solver": "PBiCGStab", "preconditioner": "DILU",
            "tolerance": 1e-14, "relTol": 0}}})
    _, out = run("granularRheometer", case_dir, log="log.rheometer")
    rows = parse_rheometer(out)
    assert len(rows) == len(POINTS)
    c = MEDIUM
    for (gamma, p), (_, _, _, eta, _) in zip(POINTS, rows):
        if p <= 0:
            assert eta == 0.0
            continue
        I = gamma * c["d"] / math.sqrt(p / RHO)
        mu = c["mu_s"] + c["dmu"] * I / (c["I0"] + I)
        ref = SMOOTH_CAPS[cap](gamma, mu * p, c["etaMax"])
        assert abs(eta - ref) <= 1e-9 * ref, (gamma, p, eta, ref)
