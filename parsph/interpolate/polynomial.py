"""Polynomial collocation and least-squares fits (reference section 2.1-2.2, eqs. 2-9).

A fit is y_p(x) = sum_k a_k x^e_k over the monomials x^e = x1^e1 x2^e2 x3^e3 of total degree
<= `degree` (in 1D the powers 1, x, ..., x^degree of eq. 2; in 2D the basis of eq. 22).
The monomial matrix P (eq. 2, 26) is kept in raw coordinates so the coefficients are the
reference's a_i; its 2-norm condition number is reported because it grows quickly with the
degree (the caveat after Example 1).

Also home of the point-array conventions shared by the other interpolation modules:
nodes are (n,) for 1D or (n, d) with d = 1, 2, 3; evaluation points are (..., d), or any
shape of scalars in 1D, and results have the evaluation array's leading shape.
"""
from __future__ import annotations

from itertools import combinations_with_replacement

import numpy as np


def as_nodes(nodes, values=None, distinct: bool = True) -> tuple[np.ndarray, np.ndarray | None]:
    """Nodes as an (n, d) float array (d = 1, 2, 3) and values as (n,), checked for shape (and duplicates)."""
    nodes = np.asarray(nodes, dtype=float)
    if nodes.ndim == 1:
        nodes = nodes[:, None]
    if nodes.ndim != 2 or not 1 <= nodes.shape[1] <= 3:
        raise ValueError(f"nodes must have shape (n,) or (n, d) with d in 1..3, got {nodes.shape}")
    if not np.all(np.isfinite(nodes)):
        raise ValueError("nodes contain NaN or infinite coordinates")
    unique, counts = np.unique(nodes, axis=0, return_counts=True)
    if distinct and len(unique) < len(nodes):
        repeated = unique[np.argmax(counts > 1)]
        raise ValueError(f"duplicate nodes: {len(nodes) - len(unique)} repeated, e.g. {repeated.tolist()}")
    if values is None:
        return nodes, None
    values = np.asarray(values, dtype=float)
    if values.shape != (len(nodes),):
        raise ValueError(f"values must have shape ({len(nodes)},) to match the nodes, got {values.shape}")
    return nodes, values


def as_points(points, dim: int) -> tuple[np.ndarray, tuple[int, ...]]:
    """Evaluation points as an (m, dim) array plus the leading shape to give the result."""
    points = np.asarray(points, dtype=float)
    if dim == 1 and not (points.ndim >= 2 and points.shape[-1] == 1):
        return points.reshape(-1, 1), points.shape
    if points.ndim == 0 or points.shape[-1] != dim:
        raise ValueError(f"points must have shape (..., {dim}) for {dim}D nodes, got {points.shape}")
    return points.reshape(-1, dim), points.shape[:-1]


def monomial_exponents(dim: int, degree: int) -> np.ndarray:
    """Exponents (m, dim) of all monomials of total degree <= degree, by degree: 1, x, y, x^2, xy, y^2, ..."""
    if degree < 0:
        raise ValueError(f"polynomial degree must be >= 0, got {degree}")
    rows = []
    for total in range(degree + 1):
        for axes in combinations_with_replacement(range(dim), total):
            rows.append(np.bincount(np.array(axes, dtype=int), minlength=dim))
    return np.array(rows, dtype=int).reshape(-1, dim)


def monomial_matrix(points: np.ndarray, exponents: np.ndarray) -> np.ndarray:
    """P[i, k] = x_i^e_k, the matrix of eq. 2 (square) or eq. 26 (tall)."""
    return np.prod(points[:, None, :] ** exponents[None, :, :], axis=2)


class PolynomialFit:
    """Least-squares polynomial of total degree `degree` through scattered data (eqs. 5-6).

    a = P^+ y (eq. 6, the pseudoinverse form), computed by an SVD least-squares solve rather
    than the normal equations P^T P a = P^T y, whose condition number is the square of P's.
    With as many monomials as points the system is square and this is collocation (eq. 4).

    Attributes: coefficients (a_k), exponents (the monomial of each a_k), condition
    (2-norm condition number of P), residual (sum of squared errors at the nodes, eq. 5).
    """

    def __init__(self, points, values, degree: int):
        self.nodes, self.values = as_nodes(points, values, distinct=False)  # repeated samples are fine here
        self.degree = int(degree)
        self.exponents = monomial_exponents(self.nodes.shape[1], self.degree)
        n, m = len(self.nodes), len(self.exponents)
        if n < m:
            raise ValueError(
                f"too few points for degree {self.degree} in {self.nodes.shape[1]}D: "
                f"{m} coefficients need at least {m} points, got {n}"
            )
        # Reference slip: section 2.2 calls P "N x m" for a polynomial of order m; in 1D it has
        # m + 1 columns (a_0 ... a_m). And eq. 6's P^T y^T should read P^T y (y is a column).
        matrix = monomial_matrix(self.nodes, self.exponents)
        self.coefficients, _, rank, singular_values = np.linalg.lstsq(matrix, self.values, rcond=None)
        self.condition = singular_values[0] / singular_values[-1] if singular_values[-1] > 0 else np.inf
        if rank < m:
            raise ValueError(
                f"singular polynomial system: monomial matrix has rank {rank} < {m} "
                f"(condition number {self.condition:.3g}); the points do not determine a degree-{self.degree} fit"
            )
        self.residual = float(np.sum((matrix @ self.coefficients - self.values) ** 2))

    @classmethod
    def collocation(cls, points, values) -> PolynomialFit:
        """The polynomial through every point (eqs. 2-4): degree n-1 in 1D; in 2D/3D n must be a full monomial count."""
        nodes, values = as_nodes(points, values)
        n, dim = nodes.shape
        degree = 0
        while len(monomial_exponents(dim, degree)) < n:
            degree += 1
        if len(monomial_exponents(dim, degree)) != n:
            raise ValueError(
                f"collocation in {dim}D needs a full monomial count of points (e.g. 1, 3, 6, 10 in 2D), got {n}"
            )
        return cls(nodes, values, degree)

    def __call__(self, points) -> np.ndarray:
        """y_p at the points (eq. 7 generalised): the fitted polynomial's value."""
        flat, shape = as_points(points, self.nodes.shape[1])
        return (monomial_matrix(flat, self.exponents) @ self.coefficients).reshape(shape)


def best_straight_line(x, y) -> tuple[float, float]:
    """Slope m and intercept b of the least-squares line y = m x + b, closed form of eqs. 8-9."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if x.ndim != 1 or x.shape != y.shape:
        raise ValueError(f"x and y must be 1D arrays of the same length, got shapes {x.shape} and {y.shape}")
    n = len(x)
    if n < 2:
        raise ValueError(f"a straight line needs at least 2 points, got {n}")
    denominator = n * np.sum(x * x) - np.sum(x) ** 2
    if denominator <= 1e-14 * n * np.sum(x * x):
        raise ValueError(f"all x are equal (x = {x[0]:g}): the slope of eq. 8 is undefined")
    slope = (n * np.sum(x * y) - np.sum(x) * np.sum(y)) / denominator
    return float(slope), float((np.sum(y) - slope * np.sum(x)) / n)
