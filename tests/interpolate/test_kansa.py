"""Kansa's RBF collocation for the Laplace equation with Dirichlet data (reference eqs. 13-16)."""
import numpy as np
import pytest

from parsph.interpolate.rbf import KansaLaplace, unit_square_nodes

EVALUATION = np.stack(np.meshgrid(np.linspace(0, 1, 41), np.linspace(0, 1, 41)), axis=-1).reshape(-1, 2)
SHAPE_PARAMETERS = np.geomspace(0.1, 5.0, 18)


def harmonic(p):
    """u = e^x sin y, harmonic in the plane: the exact solution the errors are measured against."""
    return np.exp(p[:, 0]) * np.sin(p[:, 1])


def log10_rms_error(per_side, kind, c):
    """log10 RMS error on a 41 x 41 grid of the unit square, nodes jittered by 0.3 spacings (seed 1)."""
    interior, boundary = unit_square_nodes(per_side, jitter=0.3, seed=1)
    solution = KansaLaplace(interior, boundary, harmonic(boundary), kind, c)
    return np.log10(np.sqrt(np.mean((solution(EVALUATION) - harmonic(EVALUATION)) ** 2)))


@pytest.mark.parametrize("kind", ["multiquadric", "reciprocal_multiquadric", "gaussian"])
@pytest.mark.parametrize("dim", [2, 3])
def test_interior_rows_are_the_laplacian_of_the_basis(kind, dim):
    """Eq. 15's entries against a finite-difference Laplacian of g(|x - x_j|; c_j), per-node c."""
    rng = np.random.default_rng(dim)
    interior, boundary = rng.uniform(0, 1, (6, dim)), rng.uniform(0, 1, (4, dim))
    c = rng.uniform(0.5, 1.5, 10)
    solution = KansaLaplace(interior, boundary, np.zeros(4), kind, c)
    g = {
        "multiquadric": lambda r2: np.sqrt(r2 + c**2),
        "reciprocal_multiquadric": lambda r2: 1 / np.sqrt(r2 + c**2),
        "gaussian": lambda r2: np.exp(-(c**2) * r2),
    }[kind]
    step = 1e-4
    for i, x in enumerate(interior):
        laplacian = -2 * dim * g(np.sum((x - solution.nodes) ** 2, axis=1))
        for shift in np.eye(dim) * step:
            laplacian += g(np.sum((x + shift - solution.nodes) ** 2, axis=1))
            laplacian += g(np.sum((x - shift - solution.nodes) ** 2, axis=1))
        np.testing.assert_allclose(solution.matrix[i], laplacian / step**2, rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(solution.matrix[6:], g(np.sum((boundary[:, None] - solution.nodes) ** 2, axis=2)))


@pytest.mark.parametrize("kind", ["multiquadric", "reciprocal_multiquadric"])
def test_rms_error_falls_as_nodes_are_added(kind):
    """Fixed c = 0.5, 5^2 ... 15^2 nodes. Measured log10 RMS error:

    per side   5      7      9      11     13     15
    MQ        -2.19  -2.89  -3.22  -3.65  -4.50  -4.92
    RMQ       -1.63  -2.23  -2.61  -2.93  -3.70  -4.16
    """
    errors = [log10_rms_error(per_side, kind, 0.5) for per_side in (5, 7, 9, 11, 13, 15)]
    assert np.all(np.diff(errors) < -0.2)
    assert errors[-1] < errors[0] - 2.5
    assert errors[-1] < -4.0


def test_rms_error_against_c_has_an_interior_minimum():
    """Figures 5-6: log10 RMS error against c for MQ and RMQ.

    The text gives no setup for the figures (and cites them in Example 2's 1D paragraph; that
    reading is checked in test_rbf.py). Here: 11 x 11 jittered nodes of e^x sin y on the unit
    square, 18 values of c in [0.1, 5]. Measured log10 RMS error:
    MQ   -2.38 at c = 0.1, minimum -6.20 at c = 1.58, -2.70 at c = 5;
    RMQ  -1.66 at c = 0.1, minimum -6.07 at c = 1.99, -3.09 at c = 5.
    The error falls with c until the matrix becomes ill-conditioned. As the text says, RMQ is
    the less accurate: its error is larger than MQ's at every c <= 1.
    """
    curves = {kind: np.array([log10_rms_error(11, kind, c) for c in SHAPE_PARAMETERS])
              for kind in ("multiquadric", "reciprocal_multiquadric")}
    for kind, curve in curves.items():
        best = int(np.argmin(curve))
        assert 0 < best < len(SHAPE_PARAMETERS) - 1, kind
        assert 1.0 < SHAPE_PARAMETERS[best] < 3.0, kind
        assert curve[best] < min(curve[0], curve[-1]) - 2.0, kind
    small_c = SHAPE_PARAMETERS <= 1.0
    assert np.all(curves["reciprocal_multiquadric"][small_c] > curves["multiquadric"][small_c])


def test_boundary_data_are_matched_and_solution_is_harmonic_at_the_nodes():
    interior, boundary = unit_square_nodes(9, jitter=0.3, seed=2)
    solution = KansaLaplace(interior, boundary, harmonic(boundary), "multiquadric", 1.0)
    np.testing.assert_allclose(solution(boundary), harmonic(boundary), atol=1e-9)
    np.testing.assert_allclose(solution.matrix[: len(interior)] @ solution.weights, 0.0, atol=1e-9)
    assert solution.n_interior == 49 and solution.nodes.shape == (81, 2)
    assert solution(np.array([0.5, 0.5])).shape == ()
    assert solution.condition > 1.0


def test_unit_square_nodes():
    interior, boundary = unit_square_nodes(6, jitter=0.4, seed=0)
    assert interior.shape == (16, 2) and boundary.shape == (20, 2)
    assert np.all((interior > 0) & (interior < 1))
    assert np.all(np.min(np.minimum(boundary, 1 - boundary), axis=1) == 0)
    assert len(np.unique(np.vstack([interior, boundary]), axis=0)) == 36


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: KansaLaplace([[0.5, 0.5]], [[0, 0], [1, 0]], [0.0], "multiquadric"), r"boundary_values must have shape \(2,\)"),
        (lambda: KansaLaplace([[0.5, 0.5]], [[0, 0], [1, 0]], [0.0, 1.0], "thin_plate"), "no Laplacian at r = 0"),
        (lambda: KansaLaplace([[0.5, 0.5]], [[0.5, 0.5], [1, 0]], [0.0, 1.0]), "duplicate nodes"),
        (lambda: KansaLaplace([[0.5, 0.5]], np.zeros((0, 2)), []), "needs boundary nodes"),
        (lambda: KansaLaplace([[0.5, 0.5]], [[0, 0, 0]], [1.0]), "one d"),
        (lambda: unit_square_nodes(5, jitter=0.5), "jitter must be in"),
    ],
)
def test_ill_posed_input_is_a_clear_value_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()
