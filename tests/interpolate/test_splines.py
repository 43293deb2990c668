"""Cubic splines with natural and clamped ends (reference section 2.3)."""
import numpy as np
import pytest

from parsph.interpolate.splines import CubicSpline1D

X = np.array([0.0, 0.4, 1.1, 1.5, 2.6, 3.0])  # unequally spaced, as the text allows
CUBIC = lambda x: 1.0 - 2.0 * x + 0.5 * x**2 + 0.3 * x**3
CUBIC_SLOPE = lambda x: -2.0 + x + 0.9 * x**2


def test_natural_spline_has_zero_second_derivative_at_the_ends():
    spline = CubicSpline1D(X, np.sin(X), bc="natural")
    np.testing.assert_allclose(spline(X[[0, -1]], derivative=2), 0.0, atol=1e-12)
    np.testing.assert_allclose(spline(X), np.sin(X), atol=1e-14)


def test_clamped_spline_matches_the_end_slopes():
    spline = CubicSpline1D(X, np.sin(X), bc="clamped", slopes=(0.25, -4.0))
    np.testing.assert_allclose(spline(X[[0, -1]], derivative=1), [0.25, -4.0], atol=1e-12)
    np.testing.assert_allclose(spline(X), np.sin(X), atol=1e-14)


def test_clamped_spline_with_exact_slopes_reproduces_a_cubic():
    spline = CubicSpline1D(X, CUBIC(X), bc="clamped", slopes=(CUBIC_SLOPE(X[0]), CUBIC_SLOPE(X[-1])))
    fine = np.linspace(X[0], X[-1], 301)
    np.testing.assert_allclose(spline(fine), CUBIC(fine), atol=1e-12)
    natural = CubicSpline1D(X, CUBIC(X), bc="natural")  # y'' = 1 + 1.8 x is not 0 at the ends
    assert np.max(np.abs(natural(fine) - CUBIC(fine))) > 1e-2


def test_value_slope_and_curvature_are_continuous_at_interior_points():
    spline = CubicSpline1D(X, np.exp(-X) * np.cos(3 * X))
    for order in (0, 1, 2):
        left = spline(X[1:-1] - 1e-9, derivative=order)
        right = spline(X[1:-1] + 1e-9, derivative=order)
        np.testing.assert_allclose(left, right, atol=1e-6)
    jumps = spline(X[1:-1] + 1e-9, derivative=3) - spline(X[1:-1] - 1e-9, derivative=3)
    assert np.max(np.abs(jumps)) > 1e-3  # a different cubic on each interval
    assert spline.coefficients.shape == (4, len(X) - 1)


def test_unsorted_points_give_the_same_spline():
    order = np.array([3, 0, 5, 1, 4, 2])
    sorted_spline = CubicSpline1D(X, np.sin(X), bc="clamped", slopes=(1.0, 0.0))
    shuffled = CubicSpline1D(X[order], np.sin(X[order]), bc="clamped", slopes=(1.0, 0.0))
    fine = np.linspace(0, 3, 50)
    np.testing.assert_allclose(shuffled(fine), sorted_spline(fine), atol=1e-14)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"x": [0, 1, 1, 2], "y": [0, 1, 2, 3]}, "duplicate nodes: x = 1"),
        ({"x": [0, 1, 2], "y": [0, 1]}, "same length"),
        ({"x": [0], "y": [1]}, "at least 2 points"),
        ({"x": [0, 1, 2], "y": [0, 1, 2], "bc": "clamped"}, "needs slopes"),
        ({"x": [0, 1, 2], "y": [0, 1, 2], "bc": "clamped", "slopes": (1.0,)}, "needs slopes"),
        ({"x": [0, 1, 2], "y": [0, 1, 2], "slopes": (1.0, 1.0)}, "only used with bc='clamped'"),
        ({"x": [0, 1, 2], "y": [0, 1, 2], "bc": "periodic"}, "unknown end condition"),
    ],
)
def test_ill_posed_input_is_a_clear_value_error(kwargs, message):
    with pytest.raises(ValueError, match=message):
        CubicSpline1D(**kwargs)


def test_derivative_order_beyond_a_cubic_is_refused():
    with pytest.raises(ValueError, match="derivative order"):
        CubicSpline1D([0, 1, 2], [0, 1, 0])(0.5, derivative=4)
