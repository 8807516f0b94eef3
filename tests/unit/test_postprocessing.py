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
    path.write_text(FIELD)
    assert foamfield.read_internal_scalar(str(path)) == \
        pytest.approx([1800] * 4)


def test_stagnant_fraction():
    speed = np.array([0.0, 0.005, 0.5, 1.0, 0.0])
    alpha = np.array([1.0, 1.0, 1.0, 0.6, 0.1])     # the last is air
    V = np.array([1.0, 2.0, 1.0, 1.0, 5.0])
    assert snapshot.stagnant_fraction(speed, alpha, V, 0.01) == \
        pytest.approx(3.0 / 5.0)


@pytest.mark.parametrize("wall_share, fraction, kind", [
    (1.0, 1.0, "mass flow"),          # plug flow: the wall moves as the axis
    (0.05, 0.0, "funnel flow"),       # a stagnant band along the wall
    (None, 0.5, "funnel flow"),       # moving below y = 5 only
])
def test_cone_wall_flow(wall_share, fraction, kind):
    """Mass or funnel flow from the speed next to the cone wall: cells on
    the axis (r = 0.5) and on the wall (r = 5) at y = 0.5 ... 9.5, the
    cone 10 d high; a wall cell above the cone is not counted."""
    y = np.arange(0.5, 10.5, 1.0)
    C = np.array([(0.5, h, 0.0) for h in y] + [(5.0, h, 0.0) for h in y]
                 + [(5.0, 11.0, 0.0)])
    axis = np.ones(len(y))
    if wall_share is None:
        wall = np.where(y < 5, 0.5, 0.01)
    else:
        wall = wall_share * axis
    speed = np.concatenate([axis, wall, [0.0]])
    alpha = np.ones(len(C))
    wall_cells = np.arange(len(y), len(C))
    res = snapshot.cone_wall_flow(C, speed, alpha, wall_cells, 10.0)
    assert res["fraction"] == pytest.approx(fraction)
    assert res["kind"] == kind
    assert res["ratio_min"] == pytest.approx(min(wall))
