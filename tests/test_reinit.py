"""Density re-initialisation: Shepard (eq. 76) and first-order MLS (sec. 2.5), `build_reinit`.

On a perturbed lattice of fluid particles with volumes m/rho = dp^d:
  * a uniform density is returned unchanged by both (any masses);
  * a linear density rho = 1000 (1 + 0.01 x/L) is reproduced exactly by MLS, while Shepard
    (exact only for constants) is off by 1.7e-4 (2D) to 4e-4 (3D) relative where the
    neighbourhood is one-sided, at the edge of the cloud (numbers in `test_linear_field`);
  * boundary-kind particles are neither updated nor used; rows >= n_update are left alone.
"""
from __future__ import annotations

import numpy as np
import pytest

from parsph.kernels import get_kernel
from parsph.neighbours import build_grid
from parsph.physics.reinit import build_reinit

H = 0.013
DP = H / 1.3
KERNEL = "cubic"
SUPPORT = get_kernel(KERNEL).support * H
SHAPES = {2: (20, 20), 3: (9, 9, 9)}


def lattice(dim, seed, amplitude=0.25):
    rng = np.random.default_rng(seed)
    shape = SHAPES[dim]
    pts = np.stack(np.meshgrid(*[np.arange(s) for s in shape], indexing="ij"), -1)
    pts = pts.reshape(-1, dim).astype(float)
    x = (pts + rng.uniform(-amplitude, amplitude, pts.shape)) * DP
    length = (shape[0] - 1) * DP
    return x[rng.permutation(len(x))], length


def run_reinit(method, x, rho, m, kind, n_update=None, cell=SUPPORT):
    """Sort, re-initialise, return the new densities in the caller's row order."""
    dim = x.shape[1]
    order, grid = build_grid(x, cell, n_active=n_update)   # rows >= n_update: passive block
    fn = build_reinit(dim, KERNEL, H, method)
    out = fn(np.ascontiguousarray(x[order]), np.ascontiguousarray(rho[order]),
             np.ascontiguousarray(m[order]), np.ascontiguousarray(kind[order].astype(np.int8)),
             grid.origin, grid.shape, grid.cell_start, grid.size)
    inv = np.empty_like(order)
    inv[order] = np.arange(len(x))
    return out[inv], order


def distance_to_edge(x, length):
    """Distance of each particle from the lattice's bounding box (0 .. length per axis)."""
    return np.minimum(x, length - x).min(axis=1)


@pytest.mark.parametrize("method", ["shepard", "mls"])
@pytest.mark.parametrize("dim", [2, 3])
def test_uniform_density_unchanged(dim, method):
    x, _ = lattice(dim, seed=1)
    rng = np.random.default_rng(2)
    rho = np.full(len(x), 1000.0)
    m = 1000.0 * DP ** dim * rng.uniform(0.8, 1.2, len(x))     # masses need not be equal
    kind = np.zeros(len(x), dtype=np.int8)
    for cell in (SUPPORT, 1.3 * SUPPORT):
        out, _ = run_reinit(method, x, rho, m, kind, cell=cell)
        np.testing.assert_allclose(out, 1000.0, rtol=1e-12)


@pytest.mark.parametrize("dim", [2, 3])
def test_linear_field(dim):
    """rho = 1000 (1 + 0.01 x/L), volumes m/rho = dp^d, cubic kernel, h = 1.3 dp.

    MLS reproduces it to round-off (measured max rel. error 7e-16 in 2D, 2e-15 in 3D) at every
    particle, the interior and the cloud's edges and corners alike.  Shepard is exact only for
    a constant: measured relative errors (seed 1)
                                      2D                 3D
      regular lattice, x-edge rows    1.70e-4 .. 1.73e-4 3.8e-4 .. 4.0e-4   (+ at x = 0, - at x = L)
      regular lattice, interior       4e-16              2e-15             (symmetric neighbourhoods)
      perturbed +-0.25 dp, x-edge     0.97e-4 .. 2.3e-4  2.3e-4 .. 5.5e-4
      perturbed +-0.25 dp, interior   mean 2.4e-5, max 7.8e-5  mean 4.7e-5, max 1.7e-4
    ("x-edge rows": within dp/2 of x = 0 or x = L; "interior": more than one support from both.)
    """
    for amplitude in (0.25, 0.0):
        x, length = lattice(dim, seed=1, amplitude=amplitude)
        rho = 1000.0 * (1.0 + 0.01 * x[:, 0] / length)
        m = rho * DP ** dim
        kind = np.zeros(len(x), dtype=np.int8)
        interior = distance_to_edge(x, length) > SUPPORT        # away from every face
        assert interior.sum() >= 27
        x_from_edge = np.minimum(x[:, 0], length - x[:, 0])
        x_interior = x_from_edge > SUPPORT                      # away from the x faces
        lo_edge = x[:, 0] < 0.5 * DP
        hi_edge = x[:, 0] > length - 0.5 * DP
        for cell in (SUPPORT, 1.3 * SUPPORT):
            mls, _ = run_reinit("mls", x, rho, m, kind, cell=cell)
            np.testing.assert_allclose(mls[interior], rho[interior], rtol=1e-10)
            np.testing.assert_allclose(mls, rho, rtol=1e-10)       # also at the cloud's edge
            shep, _ = run_reinit("shepard", x, rho, m, kind, cell=cell)
            err = shep / rho - 1.0
            # one-sided neighbourhoods: too high at x = 0, too low at x = L, O(h |grad rho|/rho)
            assert np.all(err[lo_edge] > 5e-5) and np.all(err[hi_edge] < -5e-5)
            edge_err = np.abs(err[lo_edge | hi_edge])
            assert 1e-4 < edge_err.max() < 1e-3
            if amplitude == 0.0:
                assert np.abs(err[x_interior]).max() < 1e-13
                assert edge_err.min() > 1e-4
            else:
                assert edge_err.mean() > 4.0 * np.abs(err[x_interior]).mean()
                assert np.abs(err[x_interior]).max() > 1e-6   # disorder costs Shepard accuracy


@pytest.mark.parametrize("dim", [2, 3])
def test_shepard_is_eq76(dim):
    """Shepard against eq. 76 at s = x_i written with numpy over all fluid pairs."""
    x, length = lattice(dim, seed=4)
    rng = np.random.default_rng(5)
    rho = rng.uniform(990.0, 1015.0, len(x))
    m = rng.uniform(0.9, 1.1, len(x)) * 1000.0 * DP ** dim
    kind = np.zeros(len(x), dtype=np.int8)
    out, _ = run_reinit("shepard", x, rho, m, kind)
    r = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2)
    w = get_kernel(KERNEL).value(r, H, dim)
    expected = (w * m[None, :]).sum(axis=1) / (w * (m / rho)[None, :]).sum(axis=1)
    np.testing.assert_allclose(out, expected, rtol=1e-12)


@pytest.mark.parametrize("method", ["shepard", "mls"])
@pytest.mark.parametrize("dim", [2, 3])
def test_boundary_particles_not_updated_nor_used(dim, method):
    x, length = lattice(dim, seed=1)
    rng = np.random.default_rng(9)
    rho = 1000.0 * (1.0 + 0.01 * x[:, 0] / length) + rng.uniform(-2.0, 2.0, len(x))
    m = rho * DP ** dim
    kind = (rng.random(len(x)) < 0.25).astype(np.int8)
    rho_b = rho.copy()
    rho_b[kind == 1] = 1234.5                                  # absurd wall densities
    out, _ = run_reinit(method, x, rho_b, m, kind)
    np.testing.assert_array_equal(out[kind == 1], 1234.5)      # not updated
    # fluid values are as if the boundary particles were not there (they are not summed)
    fluid = kind == 0
    alone, _ = run_reinit(method, x[fluid], rho[fluid], m[fluid], kind[fluid])
    np.testing.assert_allclose(out[fluid], alone, rtol=1e-13)
    # and the fluid values did change (smoothing happened)
    assert np.abs(out[fluid] - rho[fluid]).max() > 1e-3


@pytest.mark.parametrize("method", ["shepard", "mls"])
def test_rows_beyond_n_update_unchanged(method):
    x, length = lattice(2, seed=1)
    rng = np.random.default_rng(3)
    rho = rng.uniform(990.0, 1010.0, len(x))
    m = rho * DP ** 2
    kind = np.zeros(len(x), dtype=np.int8)
    full, _ = run_reinit(method, x, rho, m, kind)
    n_update = len(x) // 3
    part, _ = run_reinit(method, x, rho, m, kind, n_update=n_update)
    updated = np.arange(len(x)) < n_update             # the active block: rows [0, n_update)
    np.testing.assert_array_equal(part[~updated], rho[~updated])
    np.testing.assert_array_equal(part[updated], full[updated])
