"""Global RBF interpolation (reference section 2.4, eqs. 10-12, Example 2 and its Problem)."""
import numpy as np
import pytest

from parsph.interpolate.rbf import RBF

KINDS = ("multiquadric", "reciprocal_multiquadric", "gaussian", "thin_plate")
EXAMPLE_1_X = np.array([0.0, 1.0, 2.0, 3.0])
EXAMPLE_1_Y = np.array([2.0, 0.3975, -0.1126, -0.0986])
EXAMPLE_2 = np.array([
    (0.2, 3.00), (0.38, 2.10), (1.07, -1.86), (1.29, -2.71), (1.84, -2.29), (2.31, 0.39),
    (3.12, 2.91), (3.46, 1.73), (4.12, -2.11), (4.32, -2.79), (4.84, -2.25),
])


def example_2_function(x):
    """3 cos(2 pi x / 3): the function that generated Example 2 (see the test below), not the text's 3 sin."""
    return 3.0 * np.cos(2.0 * np.pi * x / 3.0)


def test_problem_after_example_2_reciprocal_multiquadric_weights():
    """The Problem: Example 1's points, RMQ with c = 0.8, weights 2.295, -0.87, -0.299, -0.160.

    The reading g = 1/sqrt(r^2 + c^2) of eq. 12 gives 2.29572, -0.86962, -0.29914, -0.16056
    (from the printed data; 2.29568, -0.86952, -0.29926, -0.16050 from exact 2 exp(-x) cos x),
    within 1e-3 of every printed weight; the text truncates rather than rounds 2.2957 (and
    -0.16056). The other readings miss by far: 1/sqrt(1 + (r/c)^2) gives 2.870, -1.087,
    -0.374, -0.201; 1/sqrt(1 + (c r)^2) gives 4.323, -2.881, 0.074, -0.292; 1/(r^2 + c^2)
    gives 1.391, -0.220, -0.153, -0.066.
    """
    # Reference slip: 2.295 is 2.2957 truncated, not rounded (so is -0.160 for -0.16056).
    fit = RBF(EXAMPLE_1_X, EXAMPLE_1_Y, kind="reciprocal_multiquadric", c=0.8)
    np.testing.assert_allclose(fit.weights, [2.295, -0.87, -0.299, -0.160], atol=1e-3)
    np.testing.assert_allclose(fit.weights, [2.295716, -0.869622, -0.299137, -0.160561], atol=1e-6)
    r = np.abs(EXAMPLE_1_X[:, None] - EXAMPLE_1_X[None, :])
    for other_reading in (1 / np.sqrt(1 + (r / 0.8) ** 2), 1 / np.sqrt(1 + (0.8 * r) ** 2), 1 / (r**2 + 0.64)):
        assert np.max(np.abs(np.linalg.solve(other_reading, EXAMPLE_1_Y) - fit.weights)) > 0.1


def test_example_2_data_come_from_3_cos_not_3_sin():
    """Example 2 says y = 3 sin(2 pi x/3); Example 3 (same data) says 3 cos(2 pi x/3).

    3 cos fits the last ten points to within 0.021 (the data have two decimals); 3 sin misses
    by up to 4.25. The first point (0.2, 3.00) fits neither: 3 cos(2 pi 0.2/3) = 2.741, 3 sin
    gives 1.22; 3.00 is 3 cos at x = 0 (or 0.02), so its x is likely misprinted.
    """
    # Reference slip: "3 sin" in Example 2 should be 3 cos; the first point's x = 0.2 is likely 0 (or 0.02).
    x, y = EXAMPLE_2.T
    cos_misfit = np.abs(y - example_2_function(x))
    sin_misfit = np.abs(y - 3.0 * np.sin(2.0 * np.pi * x / 3.0))
    assert np.max(cos_misfit[1:]) < 0.022
    assert cos_misfit[0] == pytest.approx(0.259, abs=1e-3)
    assert np.max(sin_misfit) > 4.0
    assert abs(3.00 - example_2_function(0.0)) < 0.005


def test_example_2_reciprocal_multiquadric_fit():
    """Figure 4: the RMQ interpolant passes through the data and follows the generating function.

    The text gives no c; c = 1.5 is used. All eleven printed points are reproduced to 1e-10.
    Against 3 cos(2 pi x/3) on 2001 points of [0.38, 4.84], the fit to the ten consistent
    points (the first dropped, see above) has max error 0.0736 (at x = 4.675, between the
    last two nodes) and RMS error 0.0232 -- the data's own rounding is 0.02. With the first
    point kept the max error is 0.093, near x = 0.61.
    """
    x, y = EXAMPLE_2.T
    every_point = RBF(x, y, kind="reciprocal_multiquadric", c=1.5)
    np.testing.assert_allclose(every_point(x), y, atol=1e-10)
    consistent = RBF(x[1:], y[1:], kind="reciprocal_multiquadric", c=1.5)
    fine = np.linspace(0.38, 4.84, 2001)
    error = consistent(fine) - example_2_function(fine)
    assert np.max(np.abs(error)) < 0.08
    assert np.sqrt(np.mean(error**2)) < 0.025
    assert np.max(np.abs(every_point(fine) - example_2_function(fine))) < 0.1


@pytest.mark.parametrize("kind", ["multiquadric", "reciprocal_multiquadric"])
def test_example_2_rms_error_has_a_minimum_in_c(kind):
    """One reading of Figures 5-6 (log10 RMS error vs c), which the text cites in Example 2.

    Ten consistent points, RMS against 3 cos on [0.38, 4.84], 21 values of c in [0.1, 10]:
    MQ falls from log10 = -0.67 (c = 0.1) to -1.69 at c = 3.16 and rises to -1.30 (c = 10);
    RMQ from -0.06 to -1.69 at c = 3.16, then -1.33. The rise at large c is ill-conditioning
    (the matrix condition number passes 1e12).
    """
    x, y = EXAMPLE_2[1:].T
    fine = np.linspace(0.38, 4.84, 1001)
    shape_parameters = np.geomspace(0.1, 10.0, 21)
    log_rms = [np.log10(np.sqrt(np.mean((RBF(x, y, kind, c)(fine) - example_2_function(fine)) ** 2)))
               for c in shape_parameters]
    best = int(np.argmin(log_rms))
    assert 0 < best < len(shape_parameters) - 1
    assert 2.0 < shape_parameters[best] < 5.0
    assert log_rms[best] < log_rms[0] - 0.5 and log_rms[best] < log_rms[-1] - 0.3


def test_bases_are_the_functions_of_eq_12():
    """One node, value 1: the weight is 1/g(0) and the interpolant is g(r)/g(0)."""
    r = np.array([0.0, 0.3, 1.0, 2.5])
    c = 0.7
    expected = {
        "multiquadric": np.sqrt(r**2 + c**2) / c,
        "reciprocal_multiquadric": c / np.sqrt(r**2 + c**2),
        "gaussian": np.exp(-(c**2) * r**2),
    }
    for kind, values in expected.items():
        np.testing.assert_allclose(RBF([[0.0, 0.0]], [1.0], kind, c)(np.column_stack([r, 0 * r])), values, rtol=1e-14)
    pair = RBF([0.0, 2.0], [1.0, 0.0], "thin_plate")  # g = r^2 log r: g(0) = 0, g(2) = 4 log 2
    np.testing.assert_allclose(pair.matrix, [[0, 4 * np.log(2)], [4 * np.log(2), 0]], rtol=1e-14)
    np.testing.assert_allclose(pair([1.0]), [0.0], atol=1e-14)  # r = 1 from both nodes, where r^2 log r = 0


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("dim", [1, 2, 3])
def test_every_basis_reproduces_the_nodes(kind, dim):
    rng = np.random.default_rng(dim)
    nodes = rng.uniform(0, 1, (40, dim))
    values = np.sin(3 * nodes).sum(axis=1)
    fit = RBF(nodes if dim > 1 else nodes[:, 0], values, kind, c=3.0 if kind == "gaussian" else 0.3)
    np.testing.assert_allclose(fit(nodes), values, atol=1e-9)
    assert fit.weights.shape == (40,) and np.isfinite(fit.condition)


def test_interpolation_between_scattered_2d_nodes():
    """100 random nodes of sin(pi x) cos(pi y) in the unit square, checked on [0.1, 0.9]^2.

    Measured max errors: MQ (c = 0.3) 0.0119, RMQ (c = 0.3) 0.0278, Gaussian (c = 3) 0.00139,
    thin plate 0.0413.
    """
    rng = np.random.default_rng(3)
    f = lambda p: np.sin(np.pi * p[:, 0]) * np.cos(np.pi * p[:, 1])
    nodes = rng.uniform(0, 1, (100, 2))
    g = np.linspace(0.1, 0.9, 31)
    grid = np.stack(np.meshgrid(g, g), axis=-1)
    bounds = {"multiquadric": (0.3, 0.015), "reciprocal_multiquadric": (0.3, 0.03),
              "gaussian": (3.0, 0.002), "thin_plate": (1.0, 0.05)}
    for kind, (c, bound) in bounds.items():
        fit = RBF(nodes, f(nodes), kind, c)
        assert fit(grid).shape == (31, 31)
        assert np.max(np.abs(fit(grid) - f(grid.reshape(-1, 2)).reshape(31, 31))) < bound, kind


def test_per_node_shape_parameter():
    """c_j belongs to basis j (eq. 12): column j of the matrix uses c_j."""
    rng = np.random.default_rng(4)
    nodes = rng.uniform(0, 1, (30, 2))
    values = nodes[:, 0] ** 2 - nodes[:, 1]
    c = np.linspace(0.1, 0.6, 30)
    fit = RBF(nodes, values, "multiquadric", c)
    np.testing.assert_allclose(fit(nodes), values, atol=1e-10)
    r2 = np.sum((nodes[:, None] - nodes[None]) ** 2, axis=2)
    np.testing.assert_allclose(fit.matrix, np.sqrt(r2 + c[None, :] ** 2), rtol=1e-14)
    constant = RBF(nodes, values, "multiquadric", np.full(30, 0.25))
    np.testing.assert_allclose(constant.weights, RBF(nodes, values, "multiquadric", 0.25).weights, rtol=1e-12)
    assert np.max(np.abs(fit.weights - constant.weights)) > 1e-3


def test_constant_data_weights_do_not_sum_to_one():
    """Section 2.4.2 claims that with g(0) = 1 (Gaussian, Wendland) constant data give sum alpha_j = 1.

    Eq. 19 does not imply it: for bases that vanish at the other nodes (cardinal) every alpha_j
    is 1 and the sum is N; for overlapping Gaussians it is neither 1 nor N. Measured here: 5.0
    for narrow Gaussians (c = 100) on 5 evenly spaced nodes of [0, 1], 1.955 for c = 1.
    """
    # Reference slip: sum_j alpha_j = 1 (after eq. 19) does not follow from g_j(x_j) = 1.
    nodes = np.linspace(0.0, 1.0, 5)
    assert RBF(nodes, np.ones(5), "gaussian", c=100.0).weights.sum() == pytest.approx(5.0)
    wide = RBF(nodes, np.ones(5), "gaussian", c=1.0).weights.sum()
    assert wide == pytest.approx(1.955, abs=1e-3)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: RBF([0.0, 1.0, 1.0], [1, 2, 3]), r"duplicate nodes: 1 repeated, e.g. \[1.0\]"),
        (lambda: RBF([[0, 0], [1, 0]], [1, 2, 3]), r"values must have shape \(2,\)"),
        (lambda: RBF([0, 1], [1, 2], kind="cubic"), "unknown RBF kind 'cubic'"),
        (lambda: RBF([0, 1], [1, 2], c=[1.0, 2.0, 3.0]), r"c must be a scalar or have shape \(2,\)"),
        (lambda: RBF([0, 1], [1, 2], c=-1.0), "c must be positive"),
        (lambda: RBF([0, 1], [1, 2], kind="thin_plate"), "singular thin_plate RBF matrix"),
        (lambda: RBF([[0, 0], [1, 0]], [1, 2])([0.0, 0.5, 1.0]), r"shape \(\.\.\., 2\)"),
    ],
)
def test_ill_posed_input_is_a_clear_value_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()
