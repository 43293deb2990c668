"""Shepard interpolation, `parsph.interpolate.mls.Shepard` (reference eq. 57 = MLS of degree 0).

It reproduces constants exactly but not linear functions on scattered nodes, and equals a
direct numpy evaluation of eq. 57, u(s) = sum_j W(s - x_j, h_j) u_j / sum_j W(s - x_j, h_j),
with the normalised kernel (which matters only when h varies from node to node).
"""
from __future__ import annotations

import numpy as np
import pytest

from parsph.interpolate.mls import MLS, Shepard
from parsph.kernels import get_kernel


def scattered(dim, seed, n=300):
    rng = np.random.default_rng(seed)
    return rng.random((n, dim)), rng.uniform(0.1, 0.9, (100, dim)), rng


def eq57(points, nodes, values, h, kernel):
    """Eq. 57 by brute force over all node-point pairs."""
    r = np.linalg.norm(points[:, None, :] - nodes[None, :, :], axis=-1)
    w = get_kernel(kernel).value(r, np.broadcast_to(h, len(nodes))[None, :], nodes.shape[1])
    return (w @ values) / w.sum(axis=1)


@pytest.mark.parametrize("kernel", ["cubic", "wendland_c2", "gaussian"])
@pytest.mark.parametrize("dim", [1, 2, 3])
def test_constant_exact_linear_not(dim, kernel):
    nodes, points, rng = scattered(dim, seed=dim)
    h = 2.0 * len(nodes) ** (-1.0 / dim)                # 2 mean spacings
    constant = Shepard(nodes, np.full(len(nodes), 2.5), h, kernel=kernel)(points)
    np.testing.assert_allclose(constant, 2.5, rtol=1e-14)
    slope = rng.normal(size=dim)
    linear = Shepard(nodes, nodes @ slope, h, kernel=kernel)(points)
    # Scattered nodes off-centre the weights by a fraction of h: errors 0.28-0.67 |slope| h.
    assert np.abs(linear - points @ slope).max() > 0.1 * np.linalg.norm(slope) * h


@pytest.mark.parametrize("per_node_h", [False, True])
@pytest.mark.parametrize("dim", [1, 2, 3])
def test_equals_eq57(dim, per_node_h):
    nodes, points, rng = scattered(dim, seed=10 + dim)
    h = 2.0 * len(nodes) ** (-1.0 / dim)
    if per_node_h:
        h = h * rng.uniform(0.8, 1.5, len(nodes))
    values = np.sin(3.0 * nodes).sum(axis=1)
    got = Shepard(nodes, values, h)(points)
    np.testing.assert_allclose(got, eq57(points, nodes, values, h, "cubic"), rtol=1e-12)
    np.testing.assert_array_equal(got, MLS(nodes, values, h, degree=0)(points))


def test_point_outside_every_support_is_nan():
    nodes = np.array([[0.0, 0.0], [0.1, 0.0]])
    with pytest.warns(RuntimeWarning, match="1 outside every support"):
        got = Shepard(nodes, [1.0, 2.0], 0.1)([[0.05, 0.0], [5.0, 5.0]])
    assert np.isfinite(got[0]) and np.isnan(got[1])
