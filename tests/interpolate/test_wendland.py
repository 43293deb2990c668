"""Wendland's compactly supported RBFs on a sparse matrix (reference eqs. 17-18)."""
import numpy as np
import pytest
import scipy.sparse

from parsph.interpolate.rbf import WendlandRBF, wendland


def test_the_functions_of_eqs_17_and_18():
    r = np.array([0.0, 0.25, 0.5, 1.0, 1.5, -0.5])
    np.testing.assert_allclose(wendland(r, 1.0, 1), [1, 0.75**3 * 1.75, 0.3125, 0, 0, 0.3125], rtol=1e-14)
    np.testing.assert_allclose(wendland(2 * r, 2.0, 3), [1, 0.75**4 * 2.0, 0.1875, 0, 0, 0.1875], rtol=1e-14)
    np.testing.assert_array_equal(wendland(r, 1.0, 2), wendland(r, 1.0, 3))
    q = np.linspace(0.0, 0.999, 50)  # falls monotonically to 0 at r = h
    assert np.all(np.diff(wendland(q, 1.0, 1)) < 0) and wendland(0.999, 1.0, 3) < 1e-10


@pytest.mark.parametrize("dim, count, h", [(1, 60, 0.1), (2, 400, 0.2), (3, 500, 0.4)])
def test_sparse_solve_matches_dense_and_reproduces_the_nodes(dim, count, h):
    rng = np.random.default_rng(dim)
    nodes = rng.uniform(0, 1, (count, dim))
    values = np.cos(2 * nodes).prod(axis=1)
    sparse = WendlandRBF(nodes if dim > 1 else nodes[:, 0], values, h)
    dense = WendlandRBF(nodes, values, h, sparse=False)
    np.testing.assert_allclose(sparse.weights, dense.weights, rtol=1e-10, atol=1e-10 * np.abs(dense.weights).max())
    np.testing.assert_allclose(sparse(nodes), values, atol=1e-10)
    np.testing.assert_allclose(dense(nodes), values, atol=1e-10)
    assert scipy.sparse.issparse(sparse.matrix)


def test_matrix_holds_exactly_the_pairs_within_h():
    """The neighbour search against brute force: one entry per pair closer than h (and the diagonal)."""
    rng = np.random.default_rng(5)
    nodes = rng.uniform(0, 1, (300, 2))
    fit = WendlandRBF(nodes, np.ones(300), 0.15)
    distances = np.sqrt(np.sum((nodes[:, None] - nodes[None]) ** 2, axis=2))
    assert fit.matrix.nnz == np.count_nonzero(distances < 0.15)
    assert fit.matrix.nnz < 0.1 * 300**2
    np.testing.assert_allclose(fit.matrix.toarray(), wendland(distances, 0.15, 2), atol=1e-15)
    assert np.min(np.linalg.eigvalsh(fit.matrix.toarray())) > 0  # eq. 18 is positive definite in 2D


def test_interpolation_between_scattered_nodes_in_2d():
    """800 random nodes of sin(pi x) cos(pi y), h = 0.5: measured max error 0.00074 on [0.1, 0.9]^2."""
    rng = np.random.default_rng(3)
    f = lambda p: np.sin(np.pi * p[:, 0]) * np.cos(np.pi * p[:, 1])
    nodes = rng.uniform(0, 1, (800, 2))
    fit = WendlandRBF(nodes, f(nodes), 0.5)
    g = np.linspace(0.1, 0.9, 31)
    grid = np.stack(np.meshgrid(g, g), axis=-1)
    assert fit(grid).shape == (31, 31)
    assert np.max(np.abs(fit(grid).ravel() - f(grid.reshape(-1, 2)))) < 0.001


def test_far_points_get_zero():
    fit = WendlandRBF([[0.0, 0.0], [0.1, 0.0]], [1.0, 2.0], 0.5)
    np.testing.assert_array_equal(fit([[5.0, 5.0], [-1.0, 0.0]]), [0.0, 0.0])


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: WendlandRBF([0.0, 0.5, 0.5], [1, 2, 3], 1.0), "duplicate nodes"),
        (lambda: WendlandRBF([0.0, 0.5], [1, 2, 3], 1.0), r"values must have shape \(2,\)"),
        (lambda: WendlandRBF([0.0, 0.5], [1, 2], 0.0), "h must be positive"),
        (lambda: wendland(0.5, 1.0, 4), "dim 1, 2, 3"),
    ],
)
def test_ill_posed_input_is_a_clear_value_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()
