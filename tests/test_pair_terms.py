"""The pair terms of the force pass against the reference's equations, written out by hand.

Dalrymple (2007) sec. 3.2-3.3 and 3.6: momentum eqs. 79, 83, 84 (with eq. 77's gravity),
continuity eqs. 73 and 75, Monaghan's artificial viscosity eqs. 115-121.  Every expected value
below is the printed equation evaluated with numpy, with grad_i W_ij = dW/dr (x_i - x_j)/r
from `Kernel.dwdr`; nothing is copied from parsph/physics/forces.py.

parsph's gravity argument is the gravity vector (0, -9.81): eq. 77's "- g" with g pointing up.
"""
from __future__ import annotations

import numpy as np
import pytest

from parsph.kernels import get_kernel
from parsph.physics.forces import build_force_pass

from .conftest import run_pass as shared_run_pass

DIM = 2
KERNEL = "cubic"
H = 0.013
K = get_kernel(KERNEL)
SUPPORT = K.support * H
AV = (0.5, 1.0, 0.1)          # alpha, beta, eta (phi^2 of eq. 116 = (eta h)^2)
GRAVITY = np.array([0.0, -9.81])
NOGRAV = np.zeros(DIM)


def run_pass(fp, x, v, rho, m, p, cs, kind, gravity, cell=SUPPORT):
    return shared_run_pass(fp, x, v, rho, m, p, cs, kind, gravity, cell)


def grad_w(xa, xb):
    """grad_a W_ab = dW/dr (x_a - x_b) / r."""
    d = np.asarray(xa, float) - np.asarray(xb, float)
    r = np.linalg.norm(d)
    return K.dwdr(r, H, DIM) * d / r


# --- the reference's momentum pair factors, as printed ------------------------------------
def eq79(p_i, p_j, rho_i, rho_j):
    return (p_i + p_j) / (rho_i * rho_j)


def eq83(p_i, p_j, rho_i, rho_j):
    return 2.0 * np.sqrt(p_i * p_j) / (rho_i * rho_j)


def eq84(p_i, p_j, rho_i, rho_j):
    return p_i / rho_i ** 2 + p_j / rho_j ** 2


MOMENTUM_REF = {"eq79": eq79, "eq83": eq83, "eq84": eq84}


def eq75(i, j, x, v, rho, m):
    """(drho/dt)_i = rho_i sum_j m_j/rho_j (u_i - u_j) . grad_i W_ij"""
    return rho[i] * m[j] / rho[j] * np.dot(v[i] - v[j], grad_w(x[i], x[j]))


def eq73(i, j, x, v, rho, m):
    """(1/rho drho/dt)_i = - sum_j m_j/rho_j u_j . grad_i W_ij"""
    return -rho[i] * m[j] / rho[j] * np.dot(v[j], grad_w(x[i], x[j]))


CONTINUITY_REF = {"eq75": eq75, "eq73": eq73}


def monaghan_pi(i, j, x, v, rho, cs, alpha, beta, eta):
    """eqs. 115-121 with h_i = h_j = H and phi^2 = (eta H)^2 in eq. 116; returns (Pi, phi)."""
    x_ij = x[i] - x[j]
    u_ij = v[i] - v[j]
    phi = H * np.dot(u_ij, x_ij) / (np.dot(x_ij, x_ij) + (eta * H) ** 2)
    if np.dot(u_ij, x_ij) >= 0.0:
        return 0.0, phi
    c_bar = 0.5 * (cs[i] + cs[j])
    rho_bar = 0.5 * (rho[i] + rho[j])
    return -(alpha * c_bar * phi - beta * phi ** 2) / rho_bar, phi


# --- a two-particle state with every quantity different between i and j ---------------------
def two_particles(q, theta, approaching=True):
    x_i = np.array([0.31, 0.207])
    e = np.array([np.cos(theta), np.sin(theta)])
    x = np.array([x_i, x_i + q * H * e])
    t = np.array([-e[1], e[0]])
    sign = 1.0 if approaching else -1.0
    # v_i - v_j has a component along x_j - x_i (approach) or away from it, plus a shear part
    v = np.array([sign * 0.7 * e + 0.3 * t, -sign * 0.4 * e - 0.5 * t])
    rho = np.array([1003.0, 996.5])
    m = np.array([0.17, 0.11])
    p = np.array([150.0, 420.0])
    cs = np.array([21.0, 17.0])
    kind = np.array([0, 0], dtype=np.int8)
    return x, v, rho, m, p, cs, kind


PLACEMENTS = [(0.6, 0.4), (1.45, 2.3), (1.9, -1.1)]   # both pieces of the cubic, three directions


@pytest.mark.parametrize("q,theta", PLACEMENTS)
@pytest.mark.parametrize("momentum", ["eq79", "eq83", "eq84"])
def test_momentum_forms_two_particles(momentum, q, theta):
    fp = build_force_pass(DIM, KERNEL, H, momentum, "eq75", None)
    x, v, rho, m, p, cs, kind = two_particles(q, theta)
    a, _, phimax = run_pass(fp, x, v, rho, m, p, cs, kind, GRAVITY)
    P = MOMENTUM_REF[momentum]
    # (du/dt)_i = - sum_j m_j P_ij grad_i W_ij + g   (and i <-> j, written separately)
    a_i = -m[1] * P(p[0], p[1], rho[0], rho[1]) * grad_w(x[0], x[1]) + GRAVITY
    a_j = -m[0] * P(p[1], p[0], rho[1], rho[0]) * grad_w(x[1], x[0]) + GRAVITY
    np.testing.assert_allclose(a[0], a_i, rtol=1e-13)
    np.testing.assert_allclose(a[1], a_j, rtol=1e-13)
    assert np.all(phimax == 0.0)                          # no viscosity: nothing recorded


@pytest.mark.parametrize("q,theta", PLACEMENTS)
@pytest.mark.parametrize("continuity", ["eq75", "eq73"])
def test_continuity_forms_two_particles(continuity, q, theta):
    fp = build_force_pass(DIM, KERNEL, H, "eq84", continuity, None)
    x, v, rho, m, p, cs, kind = two_particles(q, theta)
    _, drhodt, _ = run_pass(fp, x, v, rho, m, p, cs, kind, GRAVITY)
    ref = CONTINUITY_REF[continuity]
    expected = [ref(0, 1, x, v, rho, m), ref(1, 0, x, v, rho, m)]
    np.testing.assert_allclose(drhodt, expected, rtol=1e-13)
    assert np.all(np.abs(expected) > 1.0)                 # the state is not degenerate


def test_pair_beyond_support_and_coincident_do_nothing():
    fp = build_force_pass(DIM, KERNEL, H, "eq84", "eq75", AV)
    for q in (2.0, 2.0000001, 3.5):
        x, v, rho, m, p, cs, kind = two_particles(q, 0.3)
        a, drhodt, phimax = run_pass(fp, x, v, rho, m, p, cs, kind, GRAVITY, cell=q * H * 1.01)
        np.testing.assert_array_equal(a, np.tile(GRAVITY, (2, 1)))
        np.testing.assert_array_equal(drhodt, 0.0)
        np.testing.assert_array_equal(phimax, 0.0)
    x, v, rho, m, p, cs, kind = two_particles(1.0, 0.3)
    x[1] = x[0]                                           # coincident: skipped, no NaN
    a, drhodt, phimax = run_pass(fp, x, v, rho, m, p, cs, kind, GRAVITY)
    np.testing.assert_array_equal(a, np.tile(GRAVITY, (2, 1)))
    np.testing.assert_array_equal(drhodt, 0.0)


# --- momentum conservation -----------------------------------------------------------------
def random_cloud(n_side, seed, dim=DIM, spacing=0.77 * H):
    rng = np.random.default_rng(seed)
    grid = np.stack(np.meshgrid(*[np.arange(n_side)] * dim, indexing="ij"), -1).reshape(-1, dim)
    x = (grid + rng.uniform(-0.3, 0.3, grid.shape)) * spacing + 0.05
    n = len(x)
    v = rng.normal(0.0, 1.0, (n, dim))
    rho = rng.uniform(985.0, 1020.0, n)
    m = rng.uniform(0.9, 1.1, n) * 1000.0 * spacing ** dim
    p = rng.uniform(-800.0, 3000.0, n)
    cs = rng.uniform(15.0, 25.0, n)
    kind = np.zeros(n, dtype=np.int8)
    return x, v, rho, m, p, cs, kind


@pytest.mark.parametrize("q,theta", PLACEMENTS)
@pytest.mark.parametrize("momentum,visc", [("eq79", None), ("eq83", None), ("eq84", None),
                                           ("eq84", AV)])
def test_pair_momentum_conservation(momentum, visc, q, theta):
    """Without gravity, m_i a_i = -m_j a_j to round-off (sec. 3.5.1: equal and opposite)."""
    fp = build_force_pass(DIM, KERNEL, H, momentum, "eq75", visc)
    x, v, rho, m, p, cs, kind = two_particles(q, theta)
    a, _, _ = run_pass(fp, x, v, rho, m, p, cs, kind, NOGRAV)
    f_i, f_j = m[0] * a[0], m[1] * a[1]
    assert np.linalg.norm(f_i) > 0.0
    np.testing.assert_allclose(f_i, -f_j, rtol=1e-14, atol=1e-15 * np.linalg.norm(f_i))


@pytest.mark.parametrize("momentum,visc", [("eq79", None), ("eq83", None), ("eq84", None),
                                           ("eq84", AV)])
def test_cloud_total_momentum_conserved(momentum, visc):
    """sum_i m_i a_i = 0 to round-off on a cloud with mixed-sign pressures and random velocities."""
    fp = build_force_pass(DIM, KERNEL, H, momentum, "eq75", visc)
    x, v, rho, m, p, cs, kind = random_cloud(9, seed=11)
    a, _, _ = run_pass(fp, x, v, rho, m, p, cs, kind, NOGRAV)
    forces = m[:, None] * a
    scale = np.abs(forces).sum()
    assert scale > 0.0
    assert np.all(np.abs(forces.sum(axis=0)) < 1e-13 * scale)


def test_eq83_sign_convention_for_negative_pressures():
    """Code-defined extension of eq. 83 (derived for p >= 0; see `momentum_eq83`): for two negative
    pressures the root takes their sign, for mixed signs the pressure pair term vanishes."""
    fp = build_force_pass(DIM, KERNEL, H, "eq83", "eq75", None)
    x, v, rho, m, p, cs, kind = two_particles(1.2, 0.9)
    p = np.array([-150.0, -420.0])
    a, _, _ = run_pass(fp, x, v, rho, m, p, cs, kind, NOGRAV)
    big_p = -2.0 * np.sqrt(150.0 * 420.0) / (rho[0] * rho[1])
    np.testing.assert_allclose(a[0], -m[1] * big_p * grad_w(x[0], x[1]), rtol=1e-13)
    a, _, _ = run_pass(fp, x, v, rho, m, np.array([-150.0, 420.0]), cs, kind, NOGRAV)
    np.testing.assert_array_equal(a, 0.0)


# --- Galilean invariance of the continuity equation ------------------------------------------
def test_eq75_galilean_invariant_eq73_not():
    """A uniform translation u = U gives drho/dt = 0 with eq. 75 (it depends on u_i - u_j only);
    eq. 73 (which uses u_j alone) gives a spurious density rate."""
    x, _, rho, m, p, cs, kind = random_cloud(8, seed=5)
    U = np.array([1.7, -0.6])
    v = np.tile(U, (len(x), 1))
    fp75 = build_force_pass(DIM, KERNEL, H, "eq84", "eq75", None)
    fp73 = build_force_pass(DIM, KERNEL, H, "eq84", "eq73", None)
    _, d75, _ = run_pass(fp75, x, v, rho, m, p, cs, kind, GRAVITY)
    _, d73, _ = run_pass(fp73, x, v, rho, m, p, cs, kind, GRAVITY)
    # natural scale of one term: rho |U| (m/rho) |dW/dr|max
    scale = np.linalg.norm(U) * m.mean() * np.abs(K.dwdr(np.linspace(0, SUPPORT, 200), H, DIM)).max()
    assert np.abs(d75).max() <= 1e-12 * scale
    assert np.abs(d73).max() > 0.1 * scale
    # and eq. 75 is unchanged by adding U to an arbitrary velocity field
    _, v_rand, *_ = random_cloud(8, seed=6)
    _, d_a, _ = run_pass(fp75, x, v_rand, rho, m, p, cs, kind, GRAVITY)
    _, d_b, _ = run_pass(fp75, x, v_rand + U, rho, m, p, cs, kind, GRAVITY)
    np.testing.assert_allclose(d_b, d_a, rtol=0, atol=1e-12 * np.abs(d_a).max())
    _, d_a, _ = run_pass(fp73, x, v_rand, rho, m, p, cs, kind, GRAVITY)
    _, d_b, _ = run_pass(fp73, x, v_rand + U, rho, m, p, cs, kind, GRAVITY)
    assert np.abs(d_b - d_a).max() > 0.1 * scale


# --- artificial viscosity, eqs. 115-121 ------------------------------------------------------
@pytest.mark.parametrize("q,theta", PLACEMENTS)
def test_viscosity_zero_for_separating_pair(q, theta):
    x, v, rho, m, p, cs, kind = two_particles(q, theta, approaching=False)
    assert np.dot(v[0] - v[1], x[0] - x[1]) > 0.0
    a_v, d_v, ph_v = run_pass(build_force_pass(DIM, KERNEL, H, "eq84", "eq75", AV),
                              x, v, rho, m, p, cs, kind, GRAVITY)
    a_0, d_0, _ = run_pass(build_force_pass(DIM, KERNEL, H, "eq84", "eq75", None),
                           x, v, rho, m, p, cs, kind, GRAVITY)
    np.testing.assert_array_equal(a_v, a_0)
    np.testing.assert_array_equal(d_v, d_0)
    np.testing.assert_array_equal(ph_v, 0.0)


@pytest.mark.parametrize("q,theta", PLACEMENTS)
def test_viscosity_for_approaching_pair(q, theta):
    x, v, rho, m, p, cs, kind = two_particles(q, theta, approaching=True)
    assert np.dot(v[0] - v[1], x[0] - x[1]) < 0.0
    a, drhodt, phimax = run_pass(build_force_pass(DIM, KERNEL, H, "eq84", "eq75", AV),
                                 x, v, rho, m, p, cs, kind, GRAVITY)
    pi_ij, phi = monaghan_pi(0, 1, x, v, rho, cs, *AV)
    pi_ji, phi_ji = monaghan_pi(1, 0, x, v, rho, cs, *AV)
    assert pi_ij > 0.0 and pi_ij == pytest.approx(pi_ji, rel=1e-15) and phi == phi_ji
    # (du/dt)_i = - sum_j m_j (P_ij + Pi_ij) grad_i W_ij + g
    a_i = -m[1] * (eq84(p[0], p[1], rho[0], rho[1]) + pi_ij) * grad_w(x[0], x[1]) + GRAVITY
    a_j = -m[0] * (eq84(p[1], p[0], rho[1], rho[0]) + pi_ji) * grad_w(x[1], x[0]) + GRAVITY
    np.testing.assert_allclose(a[0], a_i, rtol=1e-13)
    np.testing.assert_allclose(a[1], a_j, rtol=1e-13)
    # the viscous part alone is a sizeable, distinct contribution
    visc_i = -m[1] * pi_ij * grad_w(x[0], x[1])
    assert np.linalg.norm(visc_i) > 0.05 * np.linalg.norm(a_i - GRAVITY)
    # |phi_ij| is recorded for both particles (viscous time-step condition)
    np.testing.assert_allclose(phimax, abs(phi), rtol=1e-14)
    # viscosity does not enter the continuity equation
    np.testing.assert_allclose(drhodt, [eq75(0, 1, x, v, rho, m), eq75(1, 0, x, v, rho, m)],
                               rtol=1e-13)


def test_viscosity_compiled_out_equals_zero_coefficients():
    x, v, rho, m, p, cs, kind = random_cloud(9, seed=3)
    kind[::5] = 1
    a_n, d_n, ph_n = run_pass(build_force_pass(DIM, KERNEL, H, "eq84", "eq75", None),
                              x, v, rho, m, p, cs, kind, GRAVITY)
    a_z, d_z, ph_z = run_pass(build_force_pass(DIM, KERNEL, H, "eq84", "eq75", (0.0, 0.0, AV[2])),
                              x, v, rho, m, p, cs, kind, GRAVITY)
    np.testing.assert_allclose(a_z, a_n, rtol=0, atol=1e-13 * np.abs(a_n).max())
    np.testing.assert_allclose(d_z, d_n, rtol=0, atol=1e-13 * np.abs(d_n).max())
    assert np.all(ph_n == 0.0) and ph_z.max() > 0.0   # phi is still measured for the time step
    # and with the real coefficients the result is different (the comparison has power)
    a_v, _, _ = run_pass(build_force_pass(DIM, KERNEL, H, "eq84", "eq75", AV),
                         x, v, rho, m, p, cs, kind, GRAVITY)
    assert np.abs(a_v - a_n).max() > 1e-3 * np.abs(a_n).max()
