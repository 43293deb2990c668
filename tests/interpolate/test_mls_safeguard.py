"""The MLS safeguard, `MLS(..., safeguard=True)` and `sample("mls", ...)`.

A gauge's MLS fit at a wall sees a one-sided neighbourhood; during an impact a few wild pressures
there make the linear fit overshoot (a user's gauge read 1786 rho g H beside a Shepard 4.8).
Safeguarded, a point falls back to lower degrees, down to Shepard, where the moment matrix is
ill-conditioned or the value leaves the neighbours' range:

* on a wall (lattice x > 0, points at x = 0 and -0.5 dp) a spike makes the plain fit overshoot;
  the safeguarded value stays in range and the point is counted;
* inside a full neighbourhood a linear field is still reproduced to 1e-10, with no fallback;
* 1.5 dp off a noisy, nearly collinear particle layer the plain fit leaves the range (~20x);
* the conditioning test alone trips 1.5 dp outside the last layer, not on the wall itself, and a
  quadratic at the wall stops at the linear fit;
* on random clouds no value ever leaves its neighbours' range;
* `sample(..., counts=d)` adds the fallbacks to d["mls_fallbacks"].
"""
from __future__ import annotations

import warnings

import numpy as np
import pytest

from parsph.interpolate.mls import MLS
from parsph.interpolate.particles import sample
from parsph.kernels import get_kernel

DP = 0.01
H = 1.3 * DP
REACH = get_kernel("cubic").support * H
DEPTH = 0.3                                   # hydrostatic p / (rho g) = DEPTH - y


def wall_lattice():
    """Particles at ((i + 1/2) dp, (j + 1/2) dp), i >= 0: fluid only at x > 0 (a wall at x = 0)."""
    i, j = np.meshgrid(np.arange(12), np.arange(-12, 12), indexing="ij")
    return np.column_stack([(i.ravel() + 0.5) * DP, (j.ravel() + 0.5) * DP])


def neighbour_range(nodes, values, point):
    near = np.linalg.norm(nodes - point, axis=-1) < REACH
    return values[near].min(), values[near].max()


def spiked(nodes, rng):
    """Hydrostatic field, 1% noise, and an impact spike of 5 rho g H on one particle."""
    values = DEPTH - nodes[:, 1] + 0.01 * DEPTH * rng.standard_normal(len(nodes))
    values[np.argmin(np.linalg.norm(nodes - [1.5 * DP, 0.5 * DP], axis=1))] += 5.0 * DEPTH
    return values


@pytest.mark.parametrize("x0", [0.0, -0.5 * DP])
def test_wall_point_with_a_spike_stays_in_range(x0):
    nodes, point = wall_lattice(), np.array([[x0, 0.0]])
    values = spiked(nodes, np.random.default_rng(1))
    lo, hi = neighbour_range(nodes, values, point)
    plain = MLS(nodes, values, H)(point)[0]
    assert plain < lo - 0.1 * DEPTH                      # the spike's negative weight
    fit = MLS(nodes, values, H, safeguard=True)
    got = fit(point)[0]
    assert lo <= got <= hi
    assert fit.fallbacks == 1 and fit.reached.tolist() == [0]
    assert fit.n_undefined == 0


@pytest.mark.parametrize("degree", [1, 2])
def test_interior_linear_field_exact_without_fallback(degree):
    rng = np.random.default_rng(2)
    i, j = np.meshgrid(np.arange(-10, 10), np.arange(-10, 10), indexing="ij")
    nodes = np.column_stack([i.ravel(), j.ravel()]) * DP + rng.uniform(-0.3, 0.3, (400, 2)) * DP
    slope = np.array([0.4, -1.0])
    points = rng.uniform(-5.0, 5.0, (200, 2)) * DP
    fit = MLS(nodes, DEPTH + nodes @ slope, H, degree=degree, safeguard=True)
    np.testing.assert_allclose(fit(points), DEPTH + points @ slope, rtol=0, atol=1e-10)
    assert fit.fallbacks == 0 and np.all(fit.reached == degree)


def test_noisy_layer_overshoots_without_the_safeguard():
    """Impact: a thin, slightly ragged layer of fluid at the wall, the gauge 1.5 dp beyond it."""
    rng = np.random.default_rng(3)
    y = np.arange(-6, 7) * DP
    nodes = np.column_stack([(0.5 + rng.uniform(-0.03, 0.03, len(y))) * DP,
                             y + rng.uniform(-0.1, 0.1, len(y)) * DP])
    values = rng.uniform(0.0, 5.0, len(y)) * DEPTH
    point = np.array([[2.0 * DP, 0.0]])
    lo, hi = neighbour_range(nodes, values, point)
    with warnings.catch_warnings():
        warnings.simplefilter("error")                    # not singular: a finite wild value
        plain = MLS(nodes, values, H)(point)[0]
    assert not lo <= plain <= hi
    assert abs(plain) > 10.0 * hi
    fit = MLS(nodes, values, H, safeguard=True)
    assert lo <= fit(point)[0] <= hi
    assert fit.fallbacks == 1


def test_conditioning_alone_trips_beyond_the_layer_not_on_the_wall():
    nodes = wall_lattice()
    values = DEPTH - nodes[:, 1]                          # in range wherever the fit is sound
    points = np.array([[0.0, 0.0], [-1.0 * DP, 0.0]])     # on the wall; 1.5 dp off the layer
    fit = MLS(nodes, values, H, safeguard=True)
    got = fit(points)
    assert fit.reached.tolist() == [1, 0] and fit.fallbacks == 1
    np.testing.assert_allclose(got, DEPTH, rtol=0, atol=1e-12)
    quadratic = MLS(nodes, values, H, degree=2, safeguard=True)
    np.testing.assert_allclose(quadratic(points[:1]), DEPTH, rtol=0, atol=1e-12)
    assert quadratic.reached.tolist() == [1] and quadratic.fallbacks == 1


@pytest.mark.parametrize("degree", [1, 2])
def test_never_leaves_the_neighbours_range(degree):
    rng = np.random.default_rng(4 + degree)
    nodes = rng.random((150, 2)) * 10.0 * DP
    values = rng.uniform(-1.0, 1.0, len(nodes))
    points = rng.uniform(-2.0, 12.0, (400, 2)) * DP
    dist = np.linalg.norm(points[:, None] - nodes[None], axis=-1)
    near = dist < REACH
    lo = np.where(near, values, np.inf).min(axis=1)
    hi = np.where(near, values, -np.inf).max(axis=1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        plain = MLS(nodes, values, H, degree=degree)(points)
        fit = MLS(nodes, values, H, degree=degree, safeguard=True)
        got = fit(points)
    assert np.sum((plain < lo) | (plain > hi)) > 10      # the plain fit does overshoot
    has = near.any(axis=1)
    np.testing.assert_array_equal(np.isnan(got), ~has)
    assert np.all((lo[has] <= got[has]) & (got[has] <= hi[has]))
    assert fit.fallbacks == np.sum((fit.reached >= 0) & (fit.reached < degree)) > 0


def test_sample_counts_fallbacks():
    nodes = wall_lattice()
    values = spiked(nodes, np.random.default_rng(1))
    kernel, volume = get_kernel("cubic"), np.full(len(nodes), DP ** 2)
    wall, inside = np.array([[0.0, 0.0]]), np.array([[5.0 * DP, 0.0]])
    counts = {}
    got = sample("mls", nodes, values, volume, kernel, H, wall, counts=counts)
    assert counts == {"mls_fallbacks": 1}
    lo, hi = neighbour_range(nodes, values, wall[0])
    assert lo <= got[0] <= hi
    sample("mls", nodes, values, volume, kernel, H, np.vstack([wall, inside]), counts=counts)
    assert counts == {"mls_fallbacks": 2}
    clean = sample("mls", nodes, DEPTH - nodes[:, 1], volume, kernel, H, inside, counts=counts)
    assert counts == {"mls_fallbacks": 2}
    np.testing.assert_allclose(clean, DEPTH, rtol=0, atol=1e-12)
    assert np.isfinite(sample("mls", nodes, values, volume, kernel, H, wall)).all()
