"""Polynomial collocation, least squares and the best straight line (reference eqs. 2-9)."""
import numpy as np
import pytest

from parsph.interpolate.polynomial import (
    PolynomialFit,
    best_straight_line,
    monomial_exponents,
)

EXAMPLE_1_X = np.array([0.0, 1.0, 2.0, 3.0])
EXAMPLE_1_Y = np.array([2.0, 0.3975, -0.1126, -0.0986])
EXAMPLE_1_PRINTED = np.array([2.0, -2.3380, 0.8302, -0.0947])


def test_example_1_cubic_matches_the_printed_coefficients():
    """Example 1: y_p = 2.0 - 2.3380 x + 0.8302 x^2 - 0.0947 x^3.

    The printed digits are those of the cubic through the exact 2 exp(-x) cos(x) at x = 0..3
    (a = 2, -2.337971, 0.830181, -0.094677). Through the four-digit data as printed the cubic is
    2, -2.338133, 0.830350, -0.094717, whose a_1 and a_2 round to -2.3381 and 0.8303 or 0.8304:
    within the 2e-4 that the data's rounding allows, but not the printed digits.
    """
    # Reference slip: Example 1's coefficients are not those of its own printed data (see above).
    exact = PolynomialFit.collocation(EXAMPLE_1_X, 2.0 * np.exp(-EXAMPLE_1_X) * np.cos(EXAMPLE_1_X))
    np.testing.assert_array_equal(np.round(exact.coefficients, 4), EXAMPLE_1_PRINTED)
    printed = PolynomialFit.collocation(EXAMPLE_1_X, EXAMPLE_1_Y)
    np.testing.assert_allclose(printed.coefficients, [2.0, -2.338133, 0.830350, -0.094717], atol=1e-6)
    np.testing.assert_allclose(printed.coefficients, EXAMPLE_1_PRINTED, atol=2e-4)
    np.testing.assert_allclose(printed(EXAMPLE_1_X), EXAMPLE_1_Y, atol=1e-12)
    assert printed.degree == 3 and printed.condition > 1.0


def test_condition_number_grows_with_degree():
    """The caveat after Example 1: the monomial matrix of eq. 3 grows ill-conditioned with the degree."""
    conditions = [PolynomialFit.collocation(np.linspace(0, 1, n), np.ones(n)).condition for n in range(2, 12)]
    assert np.all(np.diff(conditions) > 0)
    assert conditions[-1] > 1e6 and conditions[0] < 10
    square = np.vander(np.linspace(0, 1, 6), 6, increasing=True)
    assert PolynomialFit.collocation(np.linspace(0, 1, 6), np.ones(6)).condition == pytest.approx(np.linalg.cond(square))


def test_least_squares_of_degree_n_minus_1_is_collocation():
    """Eq. 6 with a square P reduces to eq. 4."""
    x = np.array([0.3, 1.1, 1.7, 2.9, 4.0])
    y = np.cos(x)
    fit = PolynomialFit(x, y, degree=4)
    np.testing.assert_allclose(fit.coefficients, np.linalg.solve(np.vander(x, 5, increasing=True), y), rtol=1e-10)
    np.testing.assert_allclose(fit.coefficients, PolynomialFit.collocation(x, y).coefficients, rtol=1e-12)
    assert fit.residual < 1e-20


def test_least_squares_satisfies_the_normal_equations():
    """Eq. 5: P^T (P a - y) = 0 at the minimum, and no other coefficients give a smaller residual."""
    rng = np.random.default_rng(0)
    x = np.sort(rng.uniform(0, 3, 40))
    y = 1.0 - 0.5 * x + 0.2 * x**2 + 0.05 * rng.standard_normal(40)
    fit = PolynomialFit(x, y, degree=2)
    matrix = np.vander(x, 3, increasing=True)
    np.testing.assert_allclose(matrix.T @ (matrix @ fit.coefficients - y), 0.0, atol=1e-10)
    np.testing.assert_allclose(fit.coefficients, np.linalg.solve(matrix.T @ matrix, matrix.T @ y), rtol=1e-8)
    assert fit.residual == pytest.approx(np.sum((fit(x) - y) ** 2))
    for step in np.eye(3) * 1e-3:
        assert np.sum((matrix @ (fit.coefficients + step) - y) ** 2) > fit.residual


def test_best_straight_line_equals_degree_1_least_squares():
    """Eqs. 8-9 are eq. 6 for y = m x + b."""
    rng = np.random.default_rng(1)
    x = rng.uniform(-2, 5, 25)
    y = 0.7 * x - 1.3 + 0.3 * rng.standard_normal(25)
    slope, intercept = best_straight_line(x, y)
    b, m = PolynomialFit(x, y, degree=1).coefficients
    assert slope == pytest.approx(m, rel=1e-12) and intercept == pytest.approx(b, rel=1e-12)
    assert best_straight_line([0, 1, 2], [1, 3, 5]) == pytest.approx((2.0, 1.0))


def test_monomial_basis_in_2d_is_eq_22_and_reproduces_quadratics():
    np.testing.assert_array_equal(monomial_exponents(2, 2), [[0, 0], [1, 0], [0, 1], [2, 0], [1, 1], [0, 2]])
    assert len(monomial_exponents(3, 2)) == 10
    rng = np.random.default_rng(2)
    points = rng.uniform(-1, 1, (30, 2))
    quadratic = lambda p: 1 + 2 * p[:, 0] - p[:, 1] + 0.5 * p[:, 0] ** 2 - 3 * p[:, 0] * p[:, 1] + p[:, 1] ** 2
    fit = PolynomialFit(points, quadratic(points), degree=2)
    np.testing.assert_allclose(fit.coefficients, [1, 2, -1, 0.5, -3, 1], atol=1e-12)
    grid = rng.uniform(-1, 1, (5, 7, 2))
    assert fit(grid).shape == (5, 7)
    np.testing.assert_allclose(fit(grid), quadratic(grid.reshape(-1, 2)).reshape(5, 7), atol=1e-12)
    six = PolynomialFit.collocation(points[:6], quadratic(points[:6]))
    np.testing.assert_allclose(six.coefficients, [1, 2, -1, 0.5, -3, 1], atol=1e-9)


def test_linear_fit_in_3d():
    rng = np.random.default_rng(3)
    points = rng.uniform(0, 1, (12, 3))
    fit = PolynomialFit(points, 4 - points @ [1.0, 2.0, 3.0], degree=1)
    np.testing.assert_allclose(fit.coefficients, [4, -1, -2, -3], atol=1e-12)
    np.testing.assert_allclose(fit([0.5, 0.5, 0.5]), [1.0], atol=1e-12)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: PolynomialFit([0, 1, 2], [1, 2, 3], degree=3), "too few points for degree 3"),
        (lambda: PolynomialFit.collocation([0, 1, 1], [1, 2, 3]), "duplicate nodes"),
        (lambda: PolynomialFit([0, 1, 2], [1, 2], degree=1), r"values must have shape \(3,\)"),
        (lambda: PolynomialFit([[0, 0], [1, 1], [2, 2]], [1, 2, 3], degree=1), "singular polynomial system"),
        (lambda: PolynomialFit([0, 0, 0, 1], [1, 2, 3, 4], degree=2), "rank 2 < 3"),
        (lambda: PolynomialFit.collocation([[0, 0], [1, 0], [0, 1], [1, 1]], [1, 2, 3, 4]), "full monomial count"),
        (lambda: PolynomialFit(np.zeros((4, 4)), np.ones(4), degree=1), r"d in 1..3"),
        (lambda: PolynomialFit([[0, 0], [1, 0], [0, 1]], [1, 2, 3], degree=1)([[0, 1, 2]]), r"shape \(\.\.\., 2\)"),
        (lambda: best_straight_line([2, 2, 2], [1, 2, 3]), "all x are equal"),
        (lambda: best_straight_line([1], [1]), "at least 2 points"),
    ],
)
def test_ill_posed_input_is_a_clear_value_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()
