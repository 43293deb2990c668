"""First-order corrected SPH interpolation at a point: the value and the gradient of a field
where the kernel support is cut by a wall or a free surface (Liu & Liu 2006; English et al.
2021, the interpolation of the modified dynamic boundary condition, `parsph.physics.mdbc`).

The Taylor expansion f_j = f(s) + (x_j - s) . grad f(s), weighted by V_j W_j and by
V_j grad W_j and summed over the neighbours j of the point s (the SPH sum of eq. 40 and its
gradient, eq. 48, with dv = m/rho), gives a (d + 1) x (d + 1) system

    [ sum V W        sum V (x_j - s)^T W      ] [ f(s)      ]   [ sum V f W      ]
    [ sum V grad W   sum V grad W (x_j - s)^T ] [ grad f(s) ] = [ sum V f grad W ],

grad W = grad_s W(s - x_j).  It reproduces linear fields exactly whatever the shape of the
neighbourhood, where Shepard's sum (eq. 57) only reproduces constants.  Positions are scaled
by h, so the matrix is the identity for a full support and its determinant (dimensionless)
measures how much of the support holds particles: below `DET_MIN` the system is too close to
singular and the Shepard value (sum V f W / sum V W) is used with a zero gradient.
"""
from __future__ import annotations

import numba as nb
import numpy as np

# Smallest determinant of the scaled moment matrix for which the corrected value is used.  On a
# square lattice (cubic kernel h = 1.3 dp; Wendland C2 h = 1.5 dp alike) a full support gives
# 0.96-1.0, a point dp/2 in front of a flat wall (the ghost of its first boundary row) 0.20,
# a point on the wall 0.033, one in a corner of two walls 0.001: the sums are taken dp/2 or
# more inside the fluid (`parsph.physics.mdbc`, wall gauges), never on a wall itself.
DET_MIN = 0.01


@nb.njit(inline="always")
def solve_small(a, rhs, size):
    """Solve a x = rhs in place (rhs becomes x) by Gaussian elimination with partial pivoting
    for a small dense matrix; returns det(a), 0.0 (and rhs undefined) when a pivot vanishes
    against the largest entry (1e-12), i.e. a numerically singular a."""
    scale = 0.0
    for r in range(size):
        for c in range(size):
            scale = max(scale, abs(a[r, c]))
    det = 1.0
    for col in range(size):
        piv = col
        for r in range(col + 1, size):
            if abs(a[r, col]) > abs(a[piv, col]):
                piv = r
        if abs(a[piv, col]) <= 1e-12 * scale:
            return 0.0
        if piv != col:
            det = -det
            for c in range(size):
                a[col, c], a[piv, c] = a[piv, c], a[col, c]
            rhs[col], rhs[piv] = rhs[piv], rhs[col]
        det *= a[col, col]
        for r in range(col + 1, size):
            f = a[r, col] / a[col, col]
            for c in range(col, size):
                a[r, c] -= f * a[col, c]
            rhs[r] -= f * rhs[col]
    for r in range(size - 1, -1, -1):
        s = rhs[r]
        for c in range(r + 1, size):
            s -= a[r, c] * rhs[c]
        rhs[r] = s / a[r, r]
    return det


@nb.njit(inline="always")
def add_neighbour(a, rhs, basis, rel, dim, vol, w, fij_h, value):
    """Add neighbour j to the system of the point s: ``rel`` = (x_j - s)/h, ``w`` = W_j,
    ``fij_h`` = h^2 (dW/dr)/r, so that h grad_s W = -fij_h rel; ``value`` = V_j f_j."""
    basis[0] = w
    for d in range(dim):
        basis[d + 1] = -fij_h * rel[d]
    for r in range(dim + 1):
        for d in range(dim):
            a[r, d + 1] += vol * basis[r] * rel[d]
        a[r, 0] += vol * basis[r]
        rhs[r] += value * basis[r]


@nb.njit(inline="always")
def finish(a, rhs, dim, inv_h, det_min, gradient):
    """The value at the point and its gradient (written into ``gradient``) from the summed
    system; (value, True) when corrected, (Shepard value, False) when the determinant is below
    ``det_min``, (NaN, False) with no neighbour at all."""
    for d in range(dim):
        gradient[d] = 0.0
    if a[0, 0] <= 0.0:
        return np.nan, False
    shepard = rhs[0] / a[0, 0]
    if solve_small(a, rhs, dim + 1) < det_min:
        return shepard, False
    for d in range(dim):
        gradient[d] = rhs[d + 1] * inv_h
    return rhs[0], True


def corrected_at(point, x, values, volume, kernel, h: float) -> tuple[float, np.ndarray, bool]:
    """(f(point), grad f(point), corrected?) from particles at ``x`` with ``values`` and
    volumes m/rho (numpy; the particles beyond the support are ignored)."""
    point = np.asarray(point, float)
    dim = len(point)
    rel = (np.asarray(x, float) - point) / h
    q = np.sqrt(np.einsum("ij,ij->i", rel, rel))
    near = q < kernel.support
    w = kernel.value(q[near] * h, h, dim)
    with np.errstate(invalid="ignore", divide="ignore"):
        fij_h = np.where(q[near] > 0, kernel.dwdr(q[near] * h, h, dim) * h / q[near], 0.0)
    gradient = np.zeros(dim)
    value, ok = _solve_at(rel[near], np.asarray(volume, float)[near], w, fij_h,
                          np.asarray(values, float)[near], 1.0 / h, gradient)
    return value, gradient, ok


@nb.njit(cache=True)
def _solve_at(rel, vol, w, fij_h, values, inv_h, gradient):
    dim = rel.shape[1]
    a = np.zeros((dim + 1, dim + 1))
    rhs = np.zeros(dim + 1)
    basis = np.zeros(dim + 1)
    for j in range(len(vol)):
        add_neighbour(a, rhs, basis, rel[j], dim, vol[j], w[j], fij_h[j], vol[j] * values[j])
    return finish(a, rhs, dim, inv_h, DET_MIN, gradient)
