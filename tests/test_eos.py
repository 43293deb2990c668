"""Tait equation of state and hydrostatic density, Dalrymple (2007) sec. 3.4, eqs. 85-89.

parsph writes eq. 85 with DualSPHysics' B = c0^2 rho0 / gamma (a pressure); the reference's
B_ref = C_s^2 / gamma is a squared speed, so B = B_ref rho_s.  Both forms are checked.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad, solve_ivp

from parsph.physics.eos import build_tait, hydrostatic_density, sound_speed_at_rest, tait_b

RHO0 = 1000.0
C0 = 20.0
G = 9.81


def _tait(rho, gamma, c0=C0, rho0=RHO0):
    """Run parsph's compiled Tait on an array; returns (p, cs)."""
    rho = np.atleast_1d(np.asarray(rho, dtype=float))
    p = np.full_like(rho, np.nan)
    cs = np.full_like(rho, np.nan)
    build_tait(rho0, tait_b(c0, rho0, gamma), gamma)(rho, p, cs)
    return p, cs


# --- constants -------------------------------------------------------------------------------
def test_tait_b_and_sound_speed_at_rest():
    assert tait_b(20.0, 1000.0, 7.0) == pytest.approx(400.0 * 1000.0 / 7.0, rel=1e-15)
    assert tait_b(20.0, 1000.0, 1.0) == pytest.approx(400000.0, rel=1e-15)
    # eq. 86 at rho = rho_s: C_s^2 = B_ref gamma, i.e. B = C_s^2 rho_s / gamma
    assert tait_b(31.0, 998.0, 7.0) * 7.0 / 998.0 == pytest.approx(31.0 ** 2, rel=1e-15)
    # c0 = coefficient * sqrt(g H)
    assert sound_speed_at_rest(10.0, 9.81, 0.4) == pytest.approx(10.0 * math.sqrt(3.924), rel=1e-15)
    assert sound_speed_at_rest(10.0, 9.81, 0.4) == pytest.approx(19.809088823063014, rel=1e-14)


# --- eq. 85 and eq. 86 against hand-computed numbers ----------------------------------------
def test_tait_gamma7_hand_numbers():
    p, cs = _tait([1010.0], 7.0)
    # B = 20^2 * 1000 / 7 = 57142.857...; (1.01)^7 = 1.07213535210701
    assert p[0] == pytest.approx(400000.0 / 7.0 * (1.01 ** 7 - 1.0), rel=1e-13)
    assert p[0] == pytest.approx(4122.020120400574, rel=1e-12)
    # C = C_s (rho/rho_s)^((gamma-1)/2) = 20 * 1.01^3 = 20.60602
    assert cs[0] == pytest.approx(20.60602, rel=1e-13)


def test_tait_non_integer_gamma_hand_numbers():
    p, cs = _tait([1010.0], 1.4)
    assert p[0] == pytest.approx(400000.0 / 1.4 * (1.01 ** 1.4 - 1.0), rel=1e-13)
    assert p[0] == pytest.approx(4007.9840636691856, rel=1e-12)
    assert cs[0] == pytest.approx(20.0 * 1.01 ** 0.2, rel=1e-13)
    assert cs[0] == pytest.approx(20.039840953330668, rel=1e-12)


def test_tait_gamma1_is_linear():
    rho = np.array([990.0, 1000.0, 1010.0, 1100.0])
    p, cs = _tait(rho, 1.0)
    # gamma = 1: p = C_s^2 (rho - rho_s), C = C_s everywhere
    np.testing.assert_allclose(p, [-4000.0, 0.0, 4000.0, 40000.0], rtol=1e-13, atol=1e-9)
    np.testing.assert_allclose(cs, 20.0, rtol=1e-14)


@pytest.mark.parametrize("gamma", [7.0, 1.4, 1.0, 3.0])
def test_tait_matches_reference_form_on_an_array(gamma):
    """eq. 85 as printed, p = B_ref rho_s ((rho/rho_s)^gamma - 1), B_ref = C_s^2/gamma, and
    eq. 86, C^2 = B_ref gamma (rho/rho_s)^(gamma-1); zero pressure at rho_s, negative below."""
    rho = np.linspace(970.0, 1060.0, 37)
    p, cs = _tait(rho, gamma)
    b_ref = C0 ** 2 / gamma
    np.testing.assert_allclose(p, b_ref * RHO0 * ((rho / RHO0) ** gamma - 1.0), rtol=1e-12,
                               atol=1e-9)
    np.testing.assert_allclose(cs ** 2, b_ref * gamma * (rho / RHO0) ** (gamma - 1.0), rtol=1e-12)
    p0, cs0 = _tait([RHO0], gamma)
    assert p0[0] == 0.0 and cs0[0] == pytest.approx(C0, rel=1e-15)
    assert np.all(p[rho < RHO0] < 0.0) and np.all(p[rho > RHO0] > 0.0)


@pytest.mark.parametrize("gamma", [7.0, 1.4, 1.0])
def test_sound_speed_is_dp_drho(gamma):
    """eq. 86: C^2 = dp/drho, by a central finite difference of the compiled pressure."""
    rho = np.array([985.0, 1000.0, 1012.5, 1040.0])
    d = 1e-3
    p_plus, _ = _tait(rho + d, gamma)
    p_minus, _ = _tait(rho - d, gamma)
    _, cs = _tait(rho, gamma)
    np.testing.assert_allclose(cs ** 2, (p_plus - p_minus) / (2.0 * d), rtol=1e-7)


# --- eq. 89: hydrostatic density ------------------------------------------------------------
# A strongly compressible setting (g H / c0^2 = 0.245) so that the density variation matters:
# the incompressible p = rho0 g |y| is ~12% off at the bottom and would fail the 1e-6 checks.
DEPTH = 10.0
YS = np.array([-DEPTH, -7.3, -4.0, -1.0, -0.25, -1e-3])


def _inverse_tait(p, gamma):
    """rho(p) from eq. 85 solved for rho (written here from the printed equation)."""
    b_ref = C0 ** 2 / gamma
    return RHO0 * (1.0 + p / (b_ref * RHO0)) ** (1.0 / gamma)


@pytest.mark.parametrize("gamma", [7.0, 1.0])
def test_hydrostatic_density_integrates_dp_dy(gamma):
    """p(rho(y)) equals int_y^0 rho(y') g dy' (eq. 87 integrated) to 1e-6 relative."""
    rho = hydrostatic_density(YS, RHO0, C0, gamma, G)
    p, _ = _tait(rho, gamma)
    for y, p_y in zip(YS, p):
        integral, _ = quad(lambda s: hydrostatic_density(s, RHO0, C0, gamma, G) * G, y, 0.0,
                           epsabs=0.0, epsrel=1e-12)
        assert p_y == pytest.approx(integral, rel=1e-6), y
    # the density varies: the constant-density pressure is far off (guards the test's power)
    assert abs(p[0] - RHO0 * G * DEPTH) / p[0] > 0.05


@pytest.mark.parametrize("gamma", [7.0, 1.0])
def test_hydrostatic_density_solves_the_ode(gamma):
    """Independent solution of dp/dy = -rho(p) g from p(0) = 0 (scipy ODE, Tait inverted by
    hand) gives the same density as eq. 89 (gamma = 7) or its exp branch (gamma = 1)."""
    sol = solve_ivp(lambda y, p: -_inverse_tait(p, gamma) * G, (0.0, -DEPTH), [0.0],
                    t_eval=YS[::-1], rtol=1e-12, atol=1e-9, method="DOP853")
    assert sol.success
    rho_ode = _inverse_tait(sol.y[0], gamma)[::-1]
    np.testing.assert_allclose(hydrostatic_density(YS, RHO0, C0, gamma, G), rho_ode, rtol=1e-6)
    # and the closed forms themselves
    if gamma == 1.0:
        expected = RHO0 * np.exp(-G * YS / C0 ** 2)
    else:
        b_ref = C0 ** 2 / gamma
        expected = RHO0 * (1.0 - (gamma - 1.0) / gamma * G * YS / b_ref) ** (1.0 / (gamma - 1.0))
    np.testing.assert_allclose(hydrostatic_density(YS, RHO0, C0, gamma, G), expected, rtol=1e-14)


@pytest.mark.parametrize("gamma", [7.0, 1.0, 1.4])
def test_hydrostatic_density_at_and_above_surface(gamma):
    y = np.array([0.0, 1e-9, 0.5, 3.0])
    np.testing.assert_array_equal(hydrostatic_density(y, RHO0, C0, gamma, G), RHO0)
    assert float(np.asarray(hydrostatic_density(0.0, RHO0, C0, gamma, G))) == RHO0
    below = hydrostatic_density(np.array([-0.5, -1.0, -2.0]), RHO0, C0, gamma, G)
    assert np.all(np.diff(below) > 0.0) and np.all(below > RHO0)   # grows with depth
