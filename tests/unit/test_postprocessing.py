# SPDX-License-Identifier: GPL-3.0-or-later
"""The engineer's outputs on synthetic data with known answers.

- Janssen fit (siloWallLoads): data made from the planar law with K = 0.45
  and mu_w = 0.3 on a slab of width 150, with 0.3 % noise, give K and
  K mu_w back within 2 %; the lithostatic column sigma_n = rho g z gives
  K = 1 and K mu_w = 0 (the kappa -> 0 limit stays well posed);
- the profile average on a common depth grid of two shifted profiles;
- Janda fit (siloOrificeProfile): v0 and nu of a made profile within 1 %;
  an opening's centre and width from its face centres, exactly;
- foamfield: the compact 'N{value}' list, a patch's 'value' entry, and a
  patch without one (zeroGradient) read from the cells beside it;
- the stagnant fraction of the grain volume (siloSnapshot);
- the mass/funnel-flow classification of a conical hopper from the speed
  next to its cone wall (siloSnapshot), on made columns of cells.
"""

import numpy as np
import pytest

from silofoam import foamfield, orifice, snapshot, walls


def test_janssen_fit_recovers_K_and_mu_w():
    rho, g, D, K, mu_w = 1.0, 1.0, 150.0, 0.45, 0.3
    z = np.linspace(0.5, 140, 120)
    kappa = 2 * K * mu_w / D
    sigma = walls.janssen(z, K * rho * g, kappa)
    rng = np.random.default_rng(1)
    sigma = sigma * (1 + 0.003 * rng.standard_normal(len(z)))
    fit = walls.fit_janssen(z, sigma, D, rho, g)
    assert fit["K"] == pytest.approx(K, rel=0.02)
    assert fit["K_mu_w"] == pytest.approx(K * mu_w, rel=0.02)
    assert fit["mu_w"] == pytest.approx(mu_w, rel=0.03)
    assert fit["rms_rel_residual"] < 0.01


def test_janssen_lithostatic_limit():
    z = np.linspace(0.5, 20, 40)
    fit = walls.fit_janssen(z, 2.0 * 9.81 * z, 10.0, 2.0, 9.81)
    assert fit["K"] == pytest.approx(1.0, abs=1e-6)
    assert abs(fit["K_mu_w"]) < 1e-6
    # the law itself at kappa = 0 is the straight line
    assert walls.janssen(z, 3.0, 0.0) == pytest.approx(3.0 * z)


def test_profile_average_on_common_grid():
    z1 = np.linspace(0, 10, 11)
    z2 = z1 + 0.5
    a = (z1, 2 * z1, np.ones(11))
    b = (z2, 2 * z2 + 1, 3 * np.ones(11))
    grid, sig, tau = walls.average_profiles([a, b], 1.0)
    assert grid[0] == pytest.approx(0.5) and grid[-1] == pytest.approx(9.5)
    assert sig == pytest.approx(2 * grid + 0.5)
    assert tau == pytest.approx(2.0)


def test_janda_fit():
    xc, W = 70.3125, 9.375
    n = 16
    x = xc - W / 2 + W / n * (np.arange(n) + 0.5)
    v = orifice.janda(x, 2.4, 0.62, xc, W)
    c, w = orifice._opening(x)
    assert c == pytest.approx(xc, abs=1e-12)
    assert w == pytest.approx(W, abs=1e-12)
    fit = orifice.fit_janda(x, v, c, w)
    assert fit["v0"] == pytest.approx(2.4, rel=0.01)
    assert fit["nu"] == pytest.approx(0.62, rel=0.01)
    assert fit["rms_residual_over_v0"] < 1e-6


FIELD = """FoamFile
{
    version     2.0;
    format      ascii;
    class       volScalarField;
    object      nu1;
}
dimensions      [0 2 -1 0 0 0 0];
internalField   nonuniform List<scalar> 4{1800};
boundaryField
{
    walls
    {
        type            calculated;
        value           nonuniform List<scalar> 2(5 6);
    }
    outlet
    {
        type            zeroGradient;
    }
}
"""


def test_foamfield_compact_list_and_patches(tmp_path):
    path = tmp_path / "nu1"
    path.write_text(FIELD.replace("4{1800}", "4(1 2 3 4)"))
    assert foamfield.read_patch_values(str(path), "walls", [0, 1]) == \
        pytest.approx([5, 6])
    assert foamfield.read_patch_values(str(path), "outlet", [3, 1]) == \
        pytest.approx([4, 2])
    # a noSlip wall writes no value: zero, not the cells next to it
    path.write_text(FIELD.replace("4{1800}", "4(1 2 3 4)").replace(
        "calculated;\n        value           nonuniform List<scalar> "
        "2(5 6);", "noSlip;"))
    assert foamfield.read_patch_values(str(path), "walls", [0, 1]) == \
        pytest.approx([0, 0])
    path.write_text(FIELD)
    assert foamfield.read_internal_scalar(str(path)) == \
        pytest.approx([1800] * 4)


def test_stagnant_fraction():
    speed = np.array([0.0, 0.005, 0.5, 1.0, 0.0])
    alpha = np.array([1.0, 1.0, 1.0, 0.6, 0.1])     # the last is air
    V = np.array([1.0, 2.0, 1.0, 1.0, 5.0])
    assert snapshot.stagnant_fraction(speed, alpha, V, 0.01) == \
        pytest.approx(3.0 / 5.0)


def _cone(n_radial, band, angle=30.0, r0=40.0, height=20.0, rows=None):
    """Cell centres, grain fraction and speed of a cone wall r = R(y) =
    r0 + y tan(angle) on a structured (r, y) grid of n_radial cells
    across R(y), with the wall's faces (speed 0, noSlip).  The speed is
    min(1, (distance from the wall)/band): linear in (r, y) near the wall,
    1 at the axis.  The top two rows are air."""
    t = np.radians(angle)
    rows = rows or n_radial // 2
    dy = height / rows
    cells, faces = [], []
    for j in range(rows + 2):
        y = (j + 0.5) * dy
        R = r0 + y * np.tan(t)
        cells += [((i + 0.5) / n_radial * R, y, 0.0) for i in range(n_radial)]
        faces.append((R, y, 0.0))
    C, Cf = np.array(cells), np.array(faces)
    R = r0 + C[:, 1] * np.tan(t)
    speed = np.minimum(1.0, (R - C[:, 0]) * np.cos(t) / band)
    alpha = np.where(C[:, 1] < height, 1.0, 0.0)
    return C, alpha, speed, Cf


@pytest.mark.parametrize("band, kind", [(10.0, "mass flow"),
                                        (30.0, "funnel flow")])
@pytest.mark.parametrize("n_radial", [20, 40])
def test_cone_wall_flow(band, kind, n_radial):
    """The speed WALL_DEPTH inside the cone wall over the axis speed: a
    shear layer of width band at the noSlip wall gives WALL_DEPTH/band at
    every height, on a coarse and a fine grid alike (the interpolation is
    exact for a field linear near the wall), where the wall cells' own
    speeds differ by the grid's factor of 2; the air rows are not
    counted."""
    C, alpha, speed, Cf = _cone(n_radial, band)
    res = snapshot.cone_wall_flow(C, speed, alpha, Cf, np.zeros(len(Cf)),
                                  30.0, 30.0)
    want = snapshot.WALL_DEPTH / band
    assert res["ratio_median"] == pytest.approx(want, rel=1e-9)
    assert res["ratio_min"] == pytest.approx(want, rel=1e-9)
    assert res["kind"] == kind
    assert res["fraction"] == (1.0 if kind == "mass flow" else 0.0)


def test_cone_wall_flow_part_of_the_wall():
    """Funnel flow when the shear layer of the upper half of the cone
    wall is 20 times slower; the least ratio is in the upper half."""
    C, alpha, speed, Cf = _cone(20, 10.0)
    speed = np.where((C[:, 1] > 10.0) & (speed < 1), 0.05 * speed, speed)
    res = snapshot.cone_wall_flow(C, speed, alpha, Cf, np.zeros(len(Cf)),
                                  30.0, 30.0)
    assert 0.3 < res["fraction"] < 0.7
    assert res["kind"] == "funnel flow"
    assert res["y_min"] > 10.0
