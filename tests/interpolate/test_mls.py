"""Moving least squares, `parsph.interpolate.mls.MLS` (reference sec. 2.5, eqs. 20-32).

* consistency (sec. 2.4.2): a basis of degree k reproduces degree-k polynomials to ~1e-13 on
  scattered nodes in 1D, 2D and 3D for three kernels; a linear basis misses a quadratic;
* Example 3 and Figure 10 on Example 2's eleven points (see `test_example3_readings`);
* on a jittered SPH-like lattice (h = 1.3 dp) quadratic beats linear beats Shepard;
* points with too few nodes in reach are NaN (and counted), duplicate nodes raise ValueError.
"""
from __future__ import annotations

import warnings
from itertools import combinations_with_replacement

import numpy as np
import pytest

from parsph.interpolate.mls import MLS, Shepard

KERNELS = ["cubic", "wendland_c2", "gaussian"]
# (nodes, h): ~12 nodes in reach in 1D, ~30 in 2D, ~110 in 3D (cubic), box [3, 4]^d.
CLOUDS = {1: (60, 0.05), 2: (400, 0.08), 3: (1000, 0.15)}


def random_polynomial(dim, degree, rng):
    """A function summing every monomial of total degree <= `degree` with random weights."""
    terms = [t for k in range(degree + 1) for t in combinations_with_replacement(range(dim), k)]
    coef = rng.normal(size=len(terms))

    def poly(p):
        p = np.asarray(p).reshape(-1, dim)
        return sum(c * np.prod(p[:, list(t)], axis=1) for c, t in zip(coef, terms))
    return poly


def cloud(dim, seed):
    rng = np.random.default_rng(seed)
    n, h = CLOUDS[dim]
    nodes = 3.0 + rng.random((n, dim))                  # away from 0: tests the centring
    points = 3.0 + rng.uniform(0.1, 0.9, (200, dim))
    return nodes, points, h, rng


@pytest.mark.parametrize("kernel", KERNELS)
@pytest.mark.parametrize("dim", [1, 2, 3])
@pytest.mark.parametrize("degree", [1, 2])
def test_reproduces_polynomials_of_its_degree(degree, dim, kernel):
    nodes, points, h, rng = cloud(dim, seed=10 * dim + degree)
    poly = random_polynomial(dim, degree, rng)
    interp = MLS(nodes, poly(nodes), h, degree=degree, kernel=kernel)
    got = interp(points)
    assert interp.n_undefined == 0
    np.testing.assert_allclose(got, poly(points), rtol=0, atol=1e-12 * np.abs(poly(points)).max())


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_linear_basis_misses_a_quadratic(dim):
    nodes, points, h, rng = cloud(dim, seed=5)
    quadratic = random_polynomial(dim, 2, rng)
    linear = MLS(nodes, quadratic(nodes), h, degree=1)(points)
    assert np.abs(linear - quadratic(points)).max() > 1e-4
    exact = MLS(nodes, quadratic(nodes), h, degree=2)(points)
    assert np.abs(exact - quadratic(points)).max() < 1e-11


def test_per_node_h_keeps_consistency_and_scalar_h_matches():
    nodes, points, h, rng = cloud(2, seed=7)
    poly = random_polynomial(2, 2, rng)
    varying = h * rng.uniform(0.9, 1.4, len(nodes))
    np.testing.assert_allclose(MLS(nodes, poly(nodes), varying, 2)(points), poly(points),
                               atol=1e-11)
    np.testing.assert_array_equal(MLS(nodes, poly(nodes), np.full(len(nodes), h), 2)(points),
                                  MLS(nodes, poly(nodes), h, 2)(points))


def test_several_fields_at_once():
    nodes, points, h, rng = cloud(2, seed=8)
    fields = rng.normal(size=(len(nodes), 3))
    both = MLS(nodes, fields, h, degree=2)(points)
    assert both.shape == (len(points), 3)
    for k in range(3):
        np.testing.assert_allclose(both[:, k], MLS(nodes, fields[:, k], h, 2)(points), atol=1e-13)


# ---- Example 3 and Figure 10 ------------------------------------------------------------------
# Reference slip: Example 2 says its data are y = 3 sin(2 pi x / 3); Example 3 says 3 cos(...).
# The cosine fits ten of the eleven points to +-0.021; the first, (0.2, 3.00), fits neither
# (3 cos -> 2.74, 3 sin -> 1.22).  Against 3 sin every reading below has MSE ~7.
X2 = np.array([0.2, 0.38, 1.07, 1.29, 1.84, 2.31, 3.12, 3.46, 4.12, 4.32, 4.84])
Y2 = np.array([3.00, 2.10, -1.86, -2.71, -2.29, 0.39, 2.91, 1.73, -2.11, -2.79, -2.25])
GRID = np.linspace(0.2, 4.84, 465)                      # the data's range, step 0.01


def cosine(x):
    return 3.0 * np.cos(2.0 * np.pi * x / 3.0)


def cubic_spline_eq32(r, h):
    """Eq. 32 written out, with its 1D factor 2/(3h)."""
    q = np.abs(r) / h
    f = np.where(q <= 1.0, 1.0 - 1.5 * q ** 2 + 0.75 * q ** 3,
                 0.25 * np.clip(2.0 - q, 0.0, None) ** 3)
    return 2.0 / (3.0 * h) * f


def wls_numpy(x, h, degree, cut_q=2.0, normalised=True):
    """Independent MLS: global monomials [1, x, x^2] (eq. 20 as written), np.linalg.lstsq on
    sqrt(W)-scaled rows (eq. 23); NaN where fewer than degree + 1 nodes have weight.
    `cut_q` < 2 truncates W at q = cut_q (the literal "zero for q > 2h" reading: cut_q = 2h)."""
    out = np.full(len(x), np.nan)
    for k, xe in enumerate(x):
        q = np.abs(xe - X2) / h
        w = np.where(q < cut_q, cubic_spline_eq32(xe - X2, h), 0.0)
        w = w if normalised else w * 1.5 * h
        if np.count_nonzero(w) <= degree:
            continue
        rows = np.sqrt(w)[:, None] * np.vander(X2, degree + 1, increasing=True)
        a = np.linalg.lstsq(rows, np.sqrt(w) * Y2, rcond=None)[0]
        out[k] = np.polyval(a[::-1], xe)
    return out


# Reference slip: no reading reproduces Example 3's "mean squared error is 0.0051" (below).
# (degree, where, against, MSE): h = 0.51, W = eq. 32 with support |x - x_i| < 2h.
EXAMPLE3_READINGS = [
    (1, "data", "data", 0.05305), (1, "data", "cos", 0.05716), (1, "data[1:]", "cos", 0.05563),
    (1, "grid", "cos", 0.15984),
    (2, "data", "data", 0.00148), (2, "data", "cos", 0.00784), (2, "data[1:]", "cos", 0.00190),
    (2, "grid", "cos", 0.01152),
]


def example3_mse(u, where, against):
    x = {"data": X2, "data[1:]": X2[1:], "grid": GRID}[where]
    ref = Y2 if against == "data" else cosine(x)
    return np.mean((u - ref) ** 2)


def test_example3_readings():
    """Which reading of Example 3 gives its 'mean squared error is 0.0051'?  None does.

    MSE (RMS) at h = 0.51, eq. 32 weight, support 2h; "data[1:]" leaves out (0.2, 3.00):
                           vs data          vs 3 cos         data[1:] vs 3 cos  grid vs 3 cos
      linear (Ex. 3's A)   0.0530 (0.230)   0.0572 (0.239)   0.0556 (0.236)     0.1598 (0.400)
      quadratic            0.0015 (0.038)   0.0078 (0.089)   0.0019 (0.044)     0.0115 (0.107)
    (grid: 465 points over the data's range 0.2..4.84; over 0..5 linear 0.169, quadratic 0.018
    with 6 undefined points past the last node.)  The literal "W = 0 for q > 2h" reading
    (support 1.02 h): linear at the data 0.0097 vs data, 0.0159 vs 3 cos; quadratic undefined at
    10 of 11 data points.  The kernel's normalisation cancels (checked below); RMS values are
    all >= 0.038; 3 sin gives ~7.  A wider search (grids of step 0.01-0.25, mean absolute
    error, squared weights, h read as the support radius) found 0.0051 only in readings with
    most points undefined.  So each reading's number is asserted against `wls_numpy` instead.
    """
    for degree, where, against, mse in EXAMPLE3_READINGS:
        x = {"data": X2, "data[1:]": X2[1:], "grid": GRID}[where]
        interp = MLS(X2, Y2, 0.51, degree=degree)
        u = interp(x)
        assert interp.n_undefined == 0
        np.testing.assert_allclose(u, wls_numpy(x, 0.51, degree), rtol=0, atol=1e-10)
        assert example3_mse(u, where, against) == pytest.approx(mse, abs=6e-6)
        for value in (mse, np.sqrt(mse)):
            assert round(value, 4) != 0.0051
    np.testing.assert_allclose(wls_numpy(GRID, 0.51, 2, normalised=False),
                               wls_numpy(GRID, 0.51, 2), atol=1e-12)
    literal = wls_numpy(X2, 0.51, 1, cut_q=2 * 0.51)
    assert np.mean((literal - Y2) ** 2) == pytest.approx(0.00965, abs=6e-6)
    assert np.isnan(wls_numpy(X2, 0.51, 2, cut_q=2 * 0.51)).sum() == 10


def grid_error(h, degree):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        interp = MLS(X2, Y2, h, degree=degree)
        u = interp(GRID)
    ok = np.isfinite(u)
    return np.mean((u[ok] - cosine(GRID[ok])) ** 2), interp.n_undefined


def test_figure10_best_h_near_half():
    """Figure 10: MSE on the grid against 3 cos, h = 0.30..1.50 in steps of 0.02.

    The error must be measured between the data: at the data points a small h just returns
    the data (MSE -> 0 as h -> 0).  On the grid, with the quadratic basis, h must reach 0.46
    before every grid point has 3 nodes within 2h (near x = 2.2 and 3.2, beside the widest gap
    2.31..3.12, only 2 are in reach for smaller h: those points are NaN and left out); the
    error is 0.0113 at 0.46, least at h = 0.48 (0.0112), 0.0114 at 0.50, then grows steadily
    (0.061 at 0.8, 0.125 at 1.0, 0.548 at 1.5): large h smooths.  With the linear basis the
    error only grows with h (0.087 at 0.34, the first h defined everywhere, 0.152 at 0.5).
    """
    hs = np.round(np.arange(0.30, 1.501, 0.02), 2)
    quad = np.array([grid_error(h, 2) for h in hs])
    defined = quad[:, 1] == 0
    assert hs[defined].min() == pytest.approx(0.46)
    assert np.all(defined[hs >= 0.46])
    best = hs[defined][np.argmin(quad[defined, 0])]
    assert 0.44 <= best <= 0.56
    assert quad[defined, 0].min() == pytest.approx(0.01120, abs=5e-5)
    growing = quad[hs >= 0.50, 0]
    assert np.all(np.diff(growing) > 0)
    assert growing[-1] > 40 * quad[defined, 0].min()
    linear = np.array([grid_error(h, 1) for h in hs[hs >= 0.34]])
    assert np.all(linear[:, 1] == 0) and np.all(np.diff(linear[:, 0]) > 0)
    assert linear[0, 0] == pytest.approx(0.0870, abs=5e-4)


# ---- SPH-like data ---------------------------------------------------------------------------
@pytest.mark.parametrize("seed", [0, 3])
def test_quadratic_beats_linear_beats_shepard_on_a_jittered_lattice(seed):
    """40 x 40 lattice, jitter +-dp/4, h = 1.3 dp, u = sin(2 pi x / L) cos(2 pi y / L), L = 20 dp.

    Over the whole cloud (its edges are like a free surface, where Shepard is first order):
    RMS Shepard / linear = 1.3-1.4, linear / quadratic = 10-17 (seeds 0-5).  Inside (0.1..0.9)
    Shepard and linear are closer (ratio 1.08-1.12: both errors are then dominated by the same
    h^2 u'' smoothing term), linear / quadratic ~ 25.
    """
    rng = np.random.default_rng(seed)
    n, dp, wavelength = 40, 1.0 / 40, 0.5
    lattice = np.stack(np.meshgrid(np.arange(n), np.arange(n), indexing="ij"), -1).reshape(-1, 2)
    nodes = (lattice + 0.5 + rng.uniform(-0.25, 0.25, lattice.shape)) * dp

    def u(p):
        return np.sin(2 * np.pi * p[:, 0] / wavelength) * np.cos(2 * np.pi * p[:, 1] / wavelength)

    for lo, hi, shepard_over_linear, linear_over_quadratic in ((0.0, 1.0, 1.2, 5.0),
                                                               (0.1, 0.9, 1.0, 10.0)):
        points = rng.uniform(lo, hi, (2000, 2))
        rms = [np.sqrt(np.mean((MLS(nodes, u(nodes), 1.3 * dp, degree=k)(points) - u(points)) ** 2))
               for k in (0, 1, 2)]
        assert rms[0] > shepard_over_linear * rms[1]
        assert rms[1] > linear_over_quadratic * rms[2]


# ---- undefined points and bad input ----------------------------------------------------------
def test_too_few_nodes_give_nan_and_are_counted():
    nodes = np.array([0.0, 0.4, 0.8, 1.2, 3.0, 3.4, 6.0, 6.4, 6.8])
    points = np.array([0.4, 3.2, 4.5, 6.4, 40.0])      # reach 0.6; 3.2: 2 nodes; 4.5, 40: none
    values = nodes ** 2
    quadratic = MLS(nodes, values, 0.3, degree=2)
    with pytest.warns(RuntimeWarning, match=r"3 of 5 points are NaN: 2 outside every support, "
                                            r"1 with a singular moment matrix"):
        got = quadratic(points)
    assert quadratic.n_undefined == 3
    np.testing.assert_array_equal(quadratic.undefined, [False, True, True, False, True])
    np.testing.assert_allclose(got[[0, 3]], points[[0, 3]] ** 2, atol=1e-12)
    assert np.isnan(got[[1, 2, 4]]).all()
    linear = MLS(nodes, values, 0.3, degree=1)
    with pytest.warns(RuntimeWarning):
        assert np.isfinite(linear(points)).tolist() == [True, True, False, True, False]


def test_nodes_on_a_slanted_line_or_plane_are_singular_not_garbage():
    """Exactly singular A rounds to tiny pivots of either sign: without the relative pivot
    test (SINGULAR_TOL = 0) 22 of these 50 2D points and 6 of the 20 3D points come out
    finite (up to 2.0 where the data are below 1).  Shepard (basis [1]) is still defined."""
    rng = np.random.default_rng(1)
    x = 0.3 + 0.7 * rng.random(40)
    line = np.column_stack([x, 0.1 + 0.37 * x])
    s = np.linspace(0.4, 0.9, 50)
    near_line = np.column_stack([s, 0.11 + 0.37 * s])
    for degree in (1, 2):
        with pytest.warns(RuntimeWarning, match="50 with a singular moment matrix"):
            assert np.isnan(MLS(line, line[:, 0] ** 2, 0.05, degree)(near_line)).all()
    assert np.isfinite(Shepard(line, line[:, 0] ** 2, 0.05)(near_line)).all()
    p = rng.random((200, 2))
    plane = np.column_stack([p, 0.2 * p[:, 0] + 0.3 * p[:, 1] + 0.1])
    for degree in (1, 2):
        with pytest.warns(RuntimeWarning, match="20 with a singular moment matrix"):
            assert np.isnan(MLS(plane, p[:, 0], 0.15, degree)(plane[:20] + [0, 0, 0.01])).all()


def test_shapes_and_no_warning_when_all_defined():
    nodes, points, h, rng = cloud(2, seed=9)
    interp = MLS(nodes, rng.random(len(nodes)), h, degree=1)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert interp(points.reshape(10, 20, 2)).shape == (10, 20)
        assert interp(points[0]).shape == ()
    one_d = MLS(X2, Y2, 0.51)
    assert one_d(GRID[:6].reshape(2, 3)).shape == (2, 3)
    np.testing.assert_array_equal(one_d(GRID[:, None]), one_d(GRID))


def test_bad_input_is_rejected():
    nodes = np.array([[0.0, 0.0], [1.0, 0.0], [0.5, 0.5], [1.0, 0.0]])
    with pytest.raises(ValueError, match=r"duplicate nodes: .* rows 1 and 3 .* \(1\.0, 0\.0\)"):
        MLS(nodes, np.arange(4.0), 1.0)
    good = nodes[:3]
    with pytest.raises(ValueError, match="degree"):
        MLS(good, np.arange(3.0), 1.0, degree=3)
    with pytest.raises(ValueError, match="h must be positive"):
        MLS(good, np.arange(3.0), -1.0)
    with pytest.raises(ValueError, match="values must be"):
        MLS(good, np.arange(4.0), 1.0)
    with pytest.raises(ValueError, match="unknown kernel"):
        MLS(good, np.arange(3.0), 1.0, kernel="nope")
    with pytest.raises(ValueError, match="points must have shape"):
        MLS(good, np.arange(3.0), 1.0)(np.zeros((4, 3)))
