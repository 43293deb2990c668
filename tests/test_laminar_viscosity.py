"""Laminar viscosity, eq. 122 (Morris et al. 1997; `parsph.physics.effects.laminar_viscosity`),
against numbers worked out independently of the code:

- on the interior of a regular lattice its sum tends to nu lap(u): u_x = U (y/L)^2 gives
  du_x/dt = 2 nu U / L^2, a linear shear gives 0;
- one pair by hand from eq. 122 as printed, with eta^2 = 0.01 h^2, and equal and opposite forces;
- on a random cloud with wall particles the pass equals the all-pairs sum of eq. 122 (every pair
  found once on the half stencil, walls do not accelerate) and conserves momentum;
- with artificial viscosity on as well, the two accelerations add;
- the case keys reach the pass and the viscous time-step condition.
"""
from __future__ import annotations

import numpy as np
import pytest

import parsph
from parsph.kernels import get_kernel
from parsph.physics.forces import build_pass

from .conftest import ROOT, run_pass

KERNEL = "cubic"
K = get_kernel(KERNEL)
DP = 0.01
H = 1.3 * DP
RHO0 = 1000.0
NU = 1e-3
U = 0.2
MOMENTUM = ("momentum", "eq84", ())
LAMINAR = ("laminar_viscosity", "morris", (NU,))
ARTIFICIAL = ("artificial_viscosity", "monaghan", (0.5, 1.0, 0.1))


def accelerations(specs, x, v, rho, m, p=None, cs=None, kind=None):
    n = len(x)
    p = np.zeros(n) if p is None else p
    cs = np.full(n, 20.0) if cs is None else cs
    kind = np.zeros(n, np.int8) if kind is None else kind
    fp = build_pass(x.shape[1], KERNEL, H, specs)
    return run_pass(fp, x, v, rho, m, p, cs, kind, np.zeros(x.shape[1]), K.support * H)[0]


def lattice(n):
    """An n x n square lattice centred on the origin, density rho0, volume dp^2 each."""
    side = (np.arange(n) - (n - 1) / 2) * DP
    x = np.stack(np.meshgrid(side, side, indexing="ij"), -1).reshape(-1, 2)
    return x, np.full(len(x), RHO0), np.full(len(x), RHO0 * DP * DP)


def interior(x):
    return np.all(np.abs(x) <= np.abs(x).max() - 1.05 * K.support * H, axis=1)


def test_quadratic_profile_gives_nu_laplacian():
    x, rho, m = lattice(41)
    length = 0.2
    v = np.zeros_like(x)
    v[:, 0] = U * (x[:, 1] / length) ** 2
    a = accelerations((MOMENTUM, LAMINAR), x, v, rho, m)
    inside = interior(x)
    assert inside.sum() > 900
    np.testing.assert_allclose(a[inside, 0], 2.0 * NU * U / length ** 2, rtol=0.03)
    assert np.abs(a[inside, 1]).max() < 1e-9 * 2.0 * NU * U / length ** 2


def test_linear_shear_gives_nothing_inside():
    x, rho, m = lattice(41)
    length = 0.2
    v = np.zeros_like(x)
    v[:, 0] = U * x[:, 1] / length
    a = accelerations((MOMENTUM, LAMINAR), x, v, rho, m)
    inside = interior(x)
    scale = 2.0 * NU * U / length ** 2
    assert np.abs(a[inside]).max() < 1e-9 * scale
    assert np.abs(a[~inside, 0]).max() > 0.1 * scale        # the lattice's edges do feel it


def two_particles(dim=2):
    x = np.array([[0.31, 0.207, 0.1], [0.31 + 0.011, 0.207 - 0.006, 0.1 + 0.004]])[:, :dim]
    v = np.array([[0.7, -0.3, 0.2], [-0.4, 0.5, 0.1]])[:, :dim]
    return x, v, np.array([1003.0, 996.5]), np.array([0.17, 0.11])


def eq122(i, j, x, v, rho, m, dim):
    """m_j nu (rho_i + rho_j) / rho_ij^2 (x_ij . grad_i W_ij) / (x_ij^2 + eta^2) u_ij."""
    x_ij = x[i] - x[j]
    r = np.linalg.norm(x_ij)
    grad_i = K.dwdr(r, H, dim) * x_ij / r
    rho_bar = 0.5 * (rho[i] + rho[j])
    return (m[j] * NU * (rho[i] + rho[j]) / rho_bar ** 2 * np.dot(x_ij, grad_i)
            / (r * r + 0.01 * H * H) * (v[i] - v[j]))


@pytest.mark.parametrize("dim", [2, 3])
def test_one_pair_by_hand(dim):
    x, v, rho, m = two_particles(dim)
    a = accelerations((MOMENTUM, LAMINAR), x, v, rho, m)     # p = 0: only eq. 122 acts
    np.testing.assert_allclose(a[0], eq122(0, 1, x, v, rho, m, dim), rtol=1e-13)
    np.testing.assert_allclose(a[1], eq122(1, 0, x, v, rho, m, dim), rtol=1e-13)
    np.testing.assert_allclose(m[0] * a[0], -m[1] * a[1], rtol=1e-14)
    assert np.dot(a[0], v[0] - v[1]) < 0.0                    # it slows the relative motion


@pytest.mark.parametrize("dim, shape", [(2, (18, 18)), (3, (7, 7, 6))])
def test_cloud_equals_all_pairs_sum(dim, shape):
    rng = np.random.default_rng(dim)
    grid = np.stack(np.meshgrid(*[np.arange(s) for s in shape], indexing="ij"), -1)
    x = (grid.reshape(-1, dim) + rng.uniform(-0.35, 0.35, (grid.size // dim, dim))) * H / 1.3
    n = len(x)
    v = rng.normal(0.0, 1.0, (n, dim))
    rho = rng.uniform(980.0, 1025.0, n)
    m = rng.uniform(0.9, 1.1, n) * 1000.0 * (H / 1.3) ** dim
    kind = (rng.random(n) < 0.3).astype(np.int8)
    expected = np.zeros((n, dim))
    for i in range(n):
        for j in range(n):
            r = np.linalg.norm(x[i] - x[j])
            if i != j and r < K.support * H and not (kind[i] and kind[j]):
                expected[i] += eq122(i, j, x, v, rho, m, dim)
    got = accelerations((MOMENTUM, LAMINAR), x, v, rho, m, kind=kind)
    scale = np.abs(expected).max()
    assert scale > 0.0 and np.abs(got[kind == 1]).max() > 0.0    # walls: the fluid's force
    np.testing.assert_allclose(got, expected, rtol=0.0, atol=1e-12 * scale)
    fluid = accelerations((MOMENTUM, LAMINAR), x, v, rho, m)
    total = (m[:, None] * fluid).sum(axis=0)
    assert np.all(np.abs(total) < 1e-13 * np.abs(m[:, None] * fluid).sum())


def test_adds_to_artificial_viscosity_and_pressure():
    x, v, rho, m = two_particles()
    p = np.array([150.0, 420.0])
    both = accelerations((MOMENTUM, ARTIFICIAL, LAMINAR), x, v, rho, m, p)
    without = accelerations((MOMENTUM, ARTIFICIAL), x, v, rho, m, p)
    lam = np.array([eq122(0, 1, x, v, rho, m, 2), eq122(1, 0, x, v, rho, m, 2)])
    np.testing.assert_allclose(both, without + lam, rtol=1e-13)
    assert np.abs(lam).max() > 1e-6 * np.abs(without).max()


def test_case_keys_reach_the_pass_and_the_time_step():
    case = parsph.load_case(ROOT / "cases" / "hydrostatic_2d.yaml",
                            ["physics.laminar_viscosity.type=morris",
                             "physics.laminar_viscosity.nu=2e-3", "physics.viscosity.type=none"])
    sim = parsph.Simulation(case, output=None, quiet=True)
    assert ("laminar_viscosity", "morris", (2e-3,)) in sim.effects
    assert not any(name == "artificial_viscosity" for name, _, _ in sim.effects)
    assert sim.nu == 2e-3
    off = parsph.Simulation(parsph.load_case(ROOT / "cases" / "hydrostatic_2d.yaml"), quiet=True)
    assert off.nu == 0.0 and not any(name == "laminar_viscosity" for name, _, _ in off.effects)
