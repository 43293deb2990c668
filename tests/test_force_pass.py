"""The fused cell-grid force pass against a brute-force O(n^2) numpy evaluation.

The brute force gathers, for every particle i, the sum over all j with 0 < r_ij < support of the
reference's equations (Dalrymple 2007: eq. 84 or 79 with eq. 77's gravity, eq. 75 or 73, the
artificial viscosity of eqs. 115-121), skipping boundary-boundary pairs and setting a = 0 on
boundary particles.  The pass visits each pair once on a half stencil of cells and scatters it
to both particles, so agreement checks the neighbour search (every pair inside the support is
found once, with cells exactly the support wide and with a 30% skin) as well as the algebra.
"""
from __future__ import annotations

import numpy as np
import pytest

from parsph.kernels import KERNELS, get_kernel
from parsph.neighbours import build_grid
from parsph.physics.forces import build_force_pass

from .conftest import run_pass

H = 0.013
AV = (0.5, 1.0, 0.1)      # shared with test_pair_terms.py so the 2D pass compiles once
KERNEL = "cubic"


def brute_force(x, v, rho, m, p, cs, kind, gravity, kernel_name, momentum, continuity, visc):
    """All-pairs gather of the reference's equations.  Returns a, drhodt, phimax and per-particle
    scales (sums of term magnitudes) for the round-off tolerance."""
    kernel = get_kernel(kernel_name)
    n, dim = x.shape
    dx = x[:, None, :] - x[None, :, :]                      # x_ij = x_i - x_j, eq. 121
    r = np.sqrt(np.einsum("ijk,ijk->ij", dx, dx))
    bnd = kind == 1
    pair = (r > 0.0) & (r < kernel.support * H) & ~(bnd[:, None] & bnd[None, :])
    r_safe = np.where(pair, r, 1.0)
    grad = np.where(pair, kernel.dwdr(r_safe, H, dim) / r_safe, 0.0)[:, :, None] * dx
    pi, pj = p[:, None], p[None, :]
    ri, rj = rho[:, None], rho[None, :]
    if momentum == "eq84":
        big_p = pi / ri ** 2 + pj / rj ** 2
    elif momentum == "eq79":
        big_p = (pi + pj) / (ri * rj)
    else:
        raise ValueError(momentum)
    u = v[:, None, :] - v[None, :, :]                        # u_ij, eq. 120
    udx = np.einsum("ijk,ijk->ij", u, dx)
    phimax = np.zeros(n)
    if visc is not None:
        alpha, beta, eta = visc
        phi = H * udx / (r ** 2 + (eta * H) ** 2)                                  # eq. 116
        c_bar = 0.5 * (cs[:, None] + cs[None, :])                                  # eq. 117
        rho_bar = 0.5 * (ri + rj)                                                  # eq. 118
        big_pi = np.where(udx < 0.0, -(alpha * c_bar * phi - beta * phi ** 2) / rho_bar, 0.0)
        big_p = big_p + big_pi
        phimax = np.where(pair & (udx < 0.0), np.abs(phi), 0.0).max(axis=1)
    terms = -(m[None, :] * big_p)[:, :, None] * grad
    a = terms.sum(axis=1) + np.where(bnd[:, None], 0.0, gravity)   # walls: the fluid's force
    a_scale = np.linalg.norm(terms, axis=2).sum(axis=1) + np.linalg.norm(gravity)
    vol = m[None, :] / rho[None, :]
    if continuity == "eq75":
        dterms = rho[:, None] * vol * np.einsum("ijk,ijk->ij", u, grad)
    elif continuity == "eq73":
        dterms = -rho[:, None] * vol * np.einsum("jk,ijk->ij", v, grad)
    else:
        raise ValueError(continuity)
    return a, dterms.sum(axis=1), phimax, a_scale, np.abs(dterms).sum(axis=1), pair.sum()


def cloud(shape, seed, boundary_fraction=0.3, spacing=H / 1.3):
    """A perturbed lattice with random velocities, densities, pressures and kinds."""
    rng = np.random.default_rng(seed)
    dim = len(shape)
    lattice = np.stack(np.meshgrid(*[np.arange(s) for s in shape], indexing="ij"), -1)
    lattice = lattice.reshape(-1, dim).astype(float)
    x = (lattice + rng.uniform(-0.35, 0.35, lattice.shape)) * spacing + 0.3
    x = x[rng.permutation(len(x))]                  # not in lattice (cell) order to start with
    n = len(x)
    v = rng.normal(0.0, 1.0, (n, dim))
    rho = rng.uniform(980.0, 1025.0, n)
    m = rng.uniform(0.9, 1.1, n) * 1000.0 * spacing ** dim
    p = rng.uniform(-1000.0, 4000.0, n)
    cs = rng.uniform(15.0, 25.0, n)
    kind = (rng.random(n) < boundary_fraction).astype(np.int8)
    return x, v, rho, m, p, cs, kind


def assert_matches(got, ref):
    a, drhodt, phimax = got
    a_ref, d_ref, ph_ref, a_scale, d_scale, _ = ref
    err_a = np.linalg.norm(a - a_ref, axis=1)
    assert np.all(err_a <= 1e-10 * a_scale), err_a.max()
    assert np.all(np.abs(drhodt - d_ref) <= 1e-10 * d_scale + 1e-300)
    np.testing.assert_allclose(phimax, ph_ref, rtol=1e-12, atol=0.0)


COMBOS = [("eq84", "eq75", AV), ("eq79", "eq73", None)]
CASES = [(dim, shape) for dim, shape in ((2, (20, 20)), (3, (7, 7, 6)))]


@pytest.mark.parametrize("momentum,continuity,visc", COMBOS, ids=["eq84-eq75-av", "eq79-eq73"])
@pytest.mark.parametrize("dim,shape", CASES, ids=["2d-400", "3d-294"])
def test_pass_equals_brute_force(dim, shape, momentum, continuity, visc):
    x, v, rho, m, p, cs, kind = cloud(shape, seed=dim)
    gravity = np.zeros(dim)
    gravity[-1] = -9.81
    support = get_kernel(KERNEL).support * H
    ref = brute_force(x, v, rho, m, p, cs, kind, gravity, KERNEL, momentum, continuity, visc)
    n_pairs = ref[-1] // 2
    assert n_pairs > 8 * len(x)                     # a well-connected cloud (2D: ~10 per particle)
    fp = build_force_pass(dim, KERNEL, H, momentum, continuity, visc)
    for cell in (support, 1.3 * support):
        got = run_pass(fp, x, v, rho, m, p, cs, kind, gravity, cell)
        assert_matches(got, ref)
        walls = kind == 1                            # a wall's a is the fluid's force on it:
        pull = m[:, None] * (got[0] - np.where(walls[:, None], 0.0, gravity))
        assert np.abs(pull.sum(axis=0)).max() < 1e-9 * np.abs(pull).sum()   # momentum kept
        assert np.abs(got[0][walls]).max() > 0.0
        assert np.all(got[1][walls] != 0.0)          # ... and their density evolves


@pytest.mark.parametrize("dim", [2, 3])
def test_boundary_boundary_pairs_contribute_nothing(dim):
    """An all-boundary cloud (random velocities, eq. 73 so a counted pair would show): no rates."""
    shape = (10, 10) if dim == 2 else (5, 5, 5)
    x, v, rho, m, p, cs, _ = cloud(shape, seed=7)
    kind = np.ones(len(x), dtype=np.int8)
    fp = build_force_pass(dim, KERNEL, H, "eq79", "eq73", None)
    a, drhodt, phimax = run_pass(fp, x, v, rho, m, p, cs, kind, np.full(dim, -9.81),
                                 get_kernel(KERNEL).support * H)
    assert np.all(a == 0.0) and np.all(drhodt == 0.0) and np.all(phimax == 0.0)
    # the same cloud as fluid does interact
    _, drhodt, _ = run_pass(fp, x, v, rho, m, p, cs, np.zeros_like(kind), np.zeros(dim),
                            get_kernel(KERNEL).support * H)
    assert np.all(drhodt != 0.0)


@pytest.mark.parametrize("dim", [2, 3])
def test_pairs_at_the_edge_of_the_support_in_every_direction(dim):
    """Two fluid particles r = (1 - 1e-9) support apart, in many directions and with random
    grid phases (set by a far boundary particle), always interact; at (1 + 1e-9) support never.

    The MPS kernel (eq. 43) is used because its gradient does not vanish at the support
    (f'(2) = -1/2), so a missed pair always shows.
    """
    kernel = get_kernel("mps")
    support = kernel.support * H
    fp = build_force_pass(dim, "mps", H, "eq84", "eq75", None)
    rng = np.random.default_rng(42 + dim)
    m = np.array([0.2, 0.3, 0.25])
    rho = np.array([1000.0, 1010.0, 1000.0])
    p = np.array([500.0, 800.0, 0.0])
    cs = np.full(3, 20.0)
    kind = np.array([0, 0, 1], dtype=np.int8)
    v = np.zeros((3, dim))
    g = np.zeros(dim)
    n_dir = 48 if dim == 2 else 120
    for k in range(n_dir):
        e = rng.normal(size=dim)
        e /= np.linalg.norm(e)
        if dim == 2 and k < 8:                       # the 8 lattice directions exactly
            e = np.array([np.cos(k * np.pi / 4), np.sin(k * np.pi / 4)])
        for cell in (support, 1.3 * support):
            for factor, inside in ((1.0 - 1e-9, True), (1.0 + 1e-9, False)):
                x = np.zeros((3, dim))
                x[0] = 0.5 + rng.uniform(0.0, 1.0, dim) * support
                x[1] = x[0] + factor * support * e
                x[2] = np.minimum(x[0], x[1]) - rng.uniform(1.2, 2.5, dim) * support
                a, _, _ = run_pass(fp, x, v, rho, m, p, cs, kind, g, cell)
                assert np.all(a[2] == 0.0)
                if inside:
                    r = np.linalg.norm(x[0] - x[1])
                    grad = kernel.dwdr(r, H, dim) * (x[0] - x[1]) / r
                    expected = -m[1] * (p[0] / rho[0] ** 2 + p[1] / rho[1] ** 2) * grad
                    np.testing.assert_allclose(a[0], expected, rtol=1e-9)
                    np.testing.assert_allclose(m[0] * a[0], -m[1] * a[1], rtol=1e-13)
                else:
                    assert np.all(a == 0.0)


@pytest.mark.parametrize("name", list(KERNELS))
def test_every_kernel_runs_conserves_momentum_and_matches(name):
    """Each kernel in 2D: the pass equals the brute force and sum_i m_i a_i = 0 (no gravity)."""
    x, v, rho, m, p, cs, kind = cloud((10, 10), seed=3, boundary_fraction=0.0)
    support = get_kernel(name).support * H
    fp = build_force_pass(2, name, H, "eq84", "eq75", None)
    got = run_pass(fp, x, v, rho, m, p, cs, kind, np.zeros(2), support)
    ref = brute_force(x, v, rho, m, p, cs, kind, np.zeros(2), name, "eq84", "eq75", None)
    assert_matches(got, ref)
    forces = m[:, None] * got[0]
    assert np.abs(forces).sum() > 0.0
    assert np.all(np.abs(forces.sum(axis=0)) < 1e-13 * np.abs(forces).sum())


@pytest.mark.parametrize("dim", [2])
def test_split_passes_equal_the_fused_pass(dim):
    """momentum=None (continuity only) and continuity=None (momentum only) passes, as a split
    step uses them: together they equal the fused pass, and each writes only its own outputs."""
    x, v, rho, m, p, cs, kind = cloud((20, 20), seed=2)
    gravity = np.array([0.0, -9.81])
    support = get_kernel(KERNEL).support * H
    fused = run_pass(build_force_pass(dim, KERNEL, H, "eq84", "eq75", AV),
                     x, v, rho, m, p, cs, kind, gravity, support)
    n = len(x)
    order, grid = build_grid(x, support)
    cols = [np.ascontiguousarray(arr[order]) for arr in (x, v, rho, m, p, cs)]
    kind_s = np.ascontiguousarray(kind[order])
    inv = np.empty_like(order)
    inv[order] = np.arange(n)
    a = np.full((n, dim), 7.0)
    drhodt = np.full(n, 7.0)
    phimax = np.full(n, 7.0)
    build_force_pass(dim, KERNEL, H, None, "eq75", AV)(
        *cols, kind_s, grid.origin, grid.shape, grid.cell_start, gravity, a, drhodt, phimax)
    assert np.all(a == 7.0) and np.all(phimax == 7.0)          # untouched
    np.testing.assert_allclose(drhodt[inv], fused[1], rtol=1e-14, atol=0.0)
    drhodt[:] = 7.0
    build_force_pass(dim, KERNEL, H, "eq84", None, AV)(
        *cols, kind_s, grid.origin, grid.shape, grid.cell_start, gravity, a, drhodt, phimax)
    assert np.all(drhodt == 7.0)                               # untouched
    np.testing.assert_allclose(a[inv], fused[0], rtol=1e-14, atol=1e-14 * np.abs(fused[0]).max())
    np.testing.assert_allclose(phimax[inv], fused[2], rtol=1e-14, atol=0.0)
