"""Moving least squares (reference sec. 2.5, eqs. 20-31) and Shepard (eq. 57) interpolation.

At each evaluation point x the coefficients a(x) minimise the weighted squared error of eq. 23,
E = sum_i W_i(x) (p^T(x_i) a - u_i)^2, so A a = B u (eqs. 24-29) with A = sum_i W_i p_i p_i^T.
The basis is centred on x and scaled by L = median(h): p_i = p((x_i - x) / L) with the monomials
of eqs. 21-22 ([1, x, y, x^2, xy, y^2] in 2D), so u_p(x) = a_0 = e_0^T A^-1 B u.  Centring spans
the same polynomials as eq. 20's p(x) (a translation does not change the space) and keeps A well
conditioned far from the origin; the scaling keeps its entries of the order of the weights.
Degree 0 (basis [1]) is the Shepard interpolant (eq. 58 derives eq. 57 this way).

Weight: W_i(x) = f(|x - x_i| / h_i) / h_i^d with f a parsph kernel's shape (default `cubic`,
eq. 32), zero beyond `support` * h_i (2h for eq. 32).  With one h any normalisation cancels
from A^-1 B; with a per-node h it is the normalised kernel W(x - x_i, h_i) of SPH (sigma_d still
cancels).

Undefined points (documented choice): a point outside every support, or whose moment matrix A is
singular (fewer well-placed nodes within reach than basis terms, e.g. 2 nodes for a 1D quadratic),
gets NaN, never a guess.  The factorisation is Cholesky; A counts as singular when a pivot falls
below `SINGULAR_TOL` times A's diagonal entry (only an A with condition number above
1/SINGULAR_TOL can fail this; an exactly singular A leaves round-off pivots of either sign).
`undefined` (mask) and `n_undefined` describe the last call, and a RuntimeWarning gives the count.
Duplicate nodes raise ValueError (two values at one place are ambiguous data).

Safeguard (opt-in, `safeguard=True`, for gauges): a point falls back from degree d to d-1, ...,
0 (Shepard, a convex combination) while its moment matrix is ill-conditioned or its value leaves
[min, max] of the values of the nodes within reach (per field; one degree per point, the highest
every field passes).  Ill-conditioned: a Cholesky pivot ratio s_j / A_jj (the squared sine of the
weighted angle between p_j and the earlier terms: free of scale and units) below CONDITION_TOL =
1e-2.  For a linear basis it is 1 / (1 + (offset / spread)^2): the point lies ~10 weighted standard
deviations off its nodes' centroid (or they are nearly collinear) and extrapolation amplifies their
noise ~10-fold.  On a lattice (h = 1.3 dp, cubic) the smallest ratio is >= 0.93 (linear) and 0.39
(quadratic) inside with jitter <= 0.3 dp; 0.23 / 8e-5 on the fluid's edge (a wall gauge keeps its
linear fit); 5e-5 (linear) 1.5 dp beyond the last layer.  Results are clipped to the range (values
beyond it by more than RANGE_TOL relative fall back), NaN only with no node in reach; `reached`
(degree per point, -1 where NaN) and `fallbacks` (points below `degree`) describe the last call.

The loop over evaluation points is numba: nodes are binned in the project's cell grid
(`parsph.neighbours.build_grid`), each point gathers the 3^d cells around it.
"""
from __future__ import annotations

import time
import warnings
from functools import cache
from math import comb

import numba as nb
import numpy as np

from ..kernels import get_kernel
from ..neighbours import build_grid, cell_of

# Reference slip: below eq. 32 the text defines q = (x - x_i)/h (signed; it must be |x - x_i|/h,
# or the q <= 1 branch would apply to every node on one side) and says W "goes to zero for
# q > 2h"; it means q > 2, i.e. |x - x_i| > 2h, as its next sentence ("within +-2h") confirms.
# Reference slip: it asks for a weight "positive everywhere"; compact weights are positive only
# inside their support (zero beyond it).
# Reference slip: eq. 24 drops the factor 2 of dE/da = 2 (A a - B u) (harmless: it equals 0).
SINGULAR_TOL = 1e-10
CONDITION_TOL = 1e-2      # safeguard: smallest accepted pivot ratio s_j / A_jj (module doc)
RANGE_TOL = 1e-12         # safeguard: round-off slack beyond the nodes' range, relative
_OK, _NO_NODE, _SINGULAR = 0, 1, 2


@nb.njit(inline="always")
def _fill_basis(p, dx, dim, degree):
    """Monomials of eqs. 21-22 at dx: 1, then dx_a, then dx_a dx_b (a <= b)."""
    p[0] = 1.0
    k = 1
    if degree >= 1:
        for a in range(dim):
            p[k] = dx[a]
            k += 1
    if degree >= 2:
        for a in range(dim):
            for b in range(a, dim):
                p[k] = dx[a] * dx[b]
                k += 1


@nb.njit(inline="always")
def _cholesky(a, lower_diag, m, tol):
    """Factor A = L L^T; the number of leading pivots above tol * A_jj (m if all are).

    Reads A from the upper triangle of `a` (diagonal included) and writes L below it, stopping at
    the first small pivot.  L's leading k x k block factors A's leading block (a lower degree).
    """
    for j in range(m):
        s = a[j, j]
        for k in range(j):
            s -= a[j, k] * a[j, k]
        if not s > tol * a[j, j]:
            return j
        ljj = np.sqrt(s)
        lower_diag[j] = ljj
        for i in range(j + 1, m):
            t = a[j, i]
            for k in range(j):
                t -= a[i, k] * a[j, k]
            a[i, j] = t / ljj
    return m


@nb.njit(inline="always")
def _first_column_of_inverse(a, lower_diag, c, m):
    """c = A^-1 e_0 for A's leading m x m block, from the factor `_cholesky` left in `a`."""
    for i in range(m):                     # L y = e_0
        t = 1.0 if i == 0 else 0.0
        for k in range(i):
            t -= a[i, k] * c[k]
        c[i] = t / lower_diag[i]
    for i in range(m - 1, -1, -1):         # L^T c = y
        t = c[i]
        for k in range(i + 1, m):
            t -= a[k, i] * c[k]
        c[i] = t / lower_diag[i]


@cache
def _evaluator(shape_fn):
    """njit loop over evaluation points, specialised for one kernel shape (inlined).

    Keyed by the shape function, so kernels sharing one (quintic, wendland_c2) compile once.
    """

    @nb.njit(error_model="numpy")
    def evaluate(points, nodes, values, inv_h, w_scale, support, inv_length, degree, guard,
                 tol, origin, cshape, cell_start, cell_size, out, status, reached):
        """`degree` only, or with `guard` (the safeguard) each degree down to 0 in turn."""
        dim = nodes.shape[1]
        nfield = values.shape[1]
        lowest = 0 if guard else degree
        m = 1
        for k in range(degree):
            m = m * (dim + k + 1) // (k + 1)           # C(dim + degree, degree) basis terms
        amat = np.zeros((m, m))
        bmat = np.zeros((m, nfield))
        p = np.zeros(m)
        c = np.zeros(m)
        lower_diag = np.zeros(m)
        dx = np.zeros(dim)
        lo = np.zeros(nfield)
        hi = np.zeros(nfield)
        inv_size = 1.0 / cell_size
        for i in range(points.shape[0]):
            for r in range(m):
                for col in range(r, m):
                    amat[r, col] = 0.0
                for f in range(nfield):
                    bmat[r, f] = 0.0
            lo[:] = np.inf
            hi[:] = -np.inf
            c0, c1, c2 = cell_of(points, i, origin, inv_size, cshape)
            for oz in range(max(c2 - 1, 0), min(c2 + 2, cshape[2])):
                for oy in range(max(c1 - 1, 0), min(c1 + 2, cshape[1])):
                    for ox in range(max(c0 - 1, 0), min(c0 + 2, cshape[0])):
                        cell = ox + cshape[0] * (oy + cshape[1] * oz)
                        for j in range(cell_start[cell], cell_start[cell + 1]):
                            r2 = 0.0
                            for d in range(dim):
                                dx[d] = nodes[j, d] - points[i, d]
                                r2 += dx[d] * dx[d]
                            q = np.sqrt(r2) * inv_h[j]
                            if not q < support:    # also rejects NaN coordinates
                                continue
                            w = w_scale[j] * shape_fn(q)
                            for d in range(dim):
                                dx[d] *= inv_length
                            _fill_basis(p, dx, dim, degree)
                            for r in range(m):
                                wp = w * p[r]
                                for col in range(r, m):
                                    amat[r, col] += wp * p[col]
                                for f in range(nfield):
                                    bmat[r, f] += wp * values[j, f]
                            if guard:
                                for f in range(nfield):
                                    lo[f] = min(lo[f], values[j, f])
                                    hi[f] = max(hi[f], values[j, f])
            status[i] = _SINGULAR
            reached[i] = -1
            if not amat[0, 0] > 0.0:
                status[i] = _NO_NODE
            else:
                good = _cholesky(amat, lower_diag, m, tol)
                for k in range(degree, lowest - 1, -1):
                    mk = 1
                    for t in range(k):
                        mk = mk * (dim + t + 1) // (t + 1)
                    if mk > good:
                        continue
                    _first_column_of_inverse(amat, lower_diag, c, mk)
                    inside = True
                    for f in range(nfield):
                        s = 0.0
                        for r in range(mk):
                            s += c[r] * bmat[r, f]
                        out[i, f] = s
                        if guard:
                            slack = RANGE_TOL * max(abs(lo[f]), abs(hi[f]))
                            inside = inside and lo[f] - slack <= s <= hi[f] + slack
                    if inside or k == 0:           # Shepard: within range but for round-off
                        status[i] = _OK
                        reached[i] = k
                        break
            if status[i] != _OK:
                for f in range(nfield):
                    out[i, f] = np.nan
            elif guard:
                for f in range(nfield):            # clip round-off (NaN values stay NaN)
                    if out[i, f] < lo[f]:
                        out[i, f] = lo[f]
                    elif out[i, f] > hi[f]:
                        out[i, f] = hi[f]

    return evaluate


def _duplicate_error(nodes: np.ndarray) -> ValueError | None:
    """ValueError naming the first pair of identical node positions, or None."""
    order = np.lexsort(nodes.T[::-1])
    ranked = nodes[order]
    same = np.flatnonzero(np.all(ranked[1:] == ranked[:-1], axis=1))
    if same.size == 0:
        return None
    i, j = sorted((int(order[same[0]]), int(order[same[0] + 1])))
    return ValueError(f"duplicate nodes: {same.size} node(s) repeat a position, e.g. rows {i} and "
                      f"{j} are both at {tuple(float(v) for v in nodes[i])}; merge or drop them")


class MLS:
    """Moving least-squares interpolant u_p(x) = p^T a(x) (eq. 20) of degree 0, 1 or 2.

    nodes (n,) or (n, d), d = 1..3; values (n,) or (n, k) (k fields at once); h scalar or (n,)
    (per node); `kernel` names the weight's shape (parsph.kernels).  Calling with points
    (..., d) returns (...) or (..., k) (in 1D also points (...), a trailing axis of length 1
    being the coordinate); see the module doc for NaN points.  `safeguard`: fall back to lower
    degrees where the fit is ill-conditioned or leaves the neighbours' range (module doc).
    """

    def __init__(self, nodes, values, h, degree: int = 1, kernel: str = "cubic",
                 safeguard: bool = False):
        nodes = np.asarray(nodes, dtype=np.float64)
        nodes = nodes[:, None] if nodes.ndim == 1 else nodes
        if nodes.ndim != 2 or not 1 <= nodes.shape[1] <= 3 or len(nodes) == 0:
            raise ValueError(f"nodes must be (n,) or (n, d) with d in 1..3 and n > 0, "
                             f"got shape {nodes.shape}")
        if not np.all(np.isfinite(nodes)):
            raise ValueError("nodes contain NaN or infinity")
        duplicate = _duplicate_error(nodes)
        if duplicate is not None:
            raise duplicate
        values = np.asarray(values, dtype=np.float64)
        if values.shape[:1] != nodes.shape[:1] or values.ndim > 2:
            raise ValueError(f"values must be ({len(nodes)},) or ({len(nodes)}, k), "
                             f"got shape {values.shape}")
        h = np.broadcast_to(np.asarray(h, dtype=np.float64), (len(nodes),))
        if not np.all(np.isfinite(h) & (h > 0.0)):
            raise ValueError("h must be positive and finite (a scalar or one per node)")
        if degree not in (0, 1, 2):
            raise ValueError(f"degree must be 0 (Shepard), 1 or 2, got {degree!r}")
        self.kernel = get_kernel(kernel)
        self.degree = int(degree)
        self.safeguard = bool(safeguard)
        self.dim = nodes.shape[1]
        self.n_basis = comb(self.dim + self.degree, self.degree)
        self._field_shape = values.shape[1:]
        self._evaluate = _evaluator(self.kernel.shape)
        self.undefined = np.zeros(0, dtype=bool)
        self.n_undefined = 0
        self.reached = np.zeros(0, dtype=np.int8)
        self.fallbacks = 0
        # Cells at least one support wide (each point's nodes lie in its 3^d block), and no more
        # than ~4 n cells, so sparse or stretched node sets do not allocate a huge grid.
        reach = self.kernel.support * float(h.max())
        extent = np.ptp(nodes, axis=0)
        extent = extent[extent > 0]
        crowded = (np.prod(extent) / (4.0 * len(nodes))) ** (1.0 / max(extent.size, 1))
        order, self._grid = build_grid(nodes, max(reach, crowded))
        self._nodes = np.ascontiguousarray(nodes[order])
        self._values = np.ascontiguousarray(values.reshape(len(nodes), -1)[order])
        self._inv_h = np.ascontiguousarray(1.0 / h[order])
        self._w_scale = self._inv_h ** self.dim
        self._inv_length = 1.0 / float(np.median(h))

    def __call__(self, points) -> np.ndarray:
        points = np.asarray(points, dtype=np.float64)
        if self.dim == 1 and not (points.ndim >= 2 and points.shape[-1] == 1):
            batch = points.shape
            flat = points.reshape(-1, 1)
        elif points.shape[-1:] == (self.dim,):
            batch = points.shape[:-1]
            flat = points.reshape(-1, self.dim)
        else:
            raise ValueError(f"points must have shape (..., {self.dim}), got {points.shape}")
        flat = np.ascontiguousarray(flat)
        out = np.empty((len(flat), self._values.shape[1]))
        status = np.empty(len(flat), dtype=np.int8)
        reached = np.empty(len(flat), dtype=np.int8)
        g = self._grid
        self._evaluate(flat, self._nodes, self._values, self._inv_h, self._w_scale,
                       self.kernel.support, self._inv_length, self.degree, self.safeguard,
                       CONDITION_TOL if self.safeguard else SINGULAR_TOL,
                       g.origin, g.shape, g.cell_start[0], g.size, out, status, reached)
        self.undefined = (status != _OK).reshape(batch)
        self.n_undefined = int(self.undefined.sum())
        self.reached = reached.reshape(batch)
        self.fallbacks = int(np.sum((reached >= 0) & (reached < self.degree)))
        if self.n_undefined:
            warnings.warn(
                f"MLS: {self.n_undefined} of {len(flat)} points are NaN: "
                f"{int(np.sum(status == _NO_NODE))} outside every support, "
                f"{int(np.sum(status == _SINGULAR))} with a singular moment matrix (fewer "
                f"well-placed nodes in reach than the {self.n_basis} basis terms)",
                RuntimeWarning, stacklevel=2)
        return out.reshape(batch + self._field_shape)


class Shepard(MLS):
    """Shepard interpolant u(x) = sum_j W_j u_j / sum_j W_j (eq. 57): MLS of degree 0 (eq. 58)."""

    def __init__(self, nodes, values, h, kernel: str = "cubic"):
        super().__init__(nodes, values, h, degree=0, kernel=kernel)


def benchmark(n_nodes: int = 100_000, n_points: int = 400_000, degree: int = 2,
              h_over_dp: float = 1.3, kernel: str = "cubic", seed: int = 0) -> dict:
    """Time 2D MLS on uniformly scattered nodes in the unit square (h = h_over_dp * dp).

    Compilation is excluded (a small warm-up call first); returns the evaluations per second,
    the set-up time and the mean number of nodes within reach of a point.
    """
    rng = np.random.default_rng(seed)
    nodes = rng.random((n_nodes, 2))
    values = np.sin(3.0 * nodes[:, 0]) * np.cos(2.0 * nodes[:, 1])
    h = h_over_dp / np.sqrt(n_nodes)
    points = rng.random((n_points, 2))
    start = time.perf_counter()
    interp = MLS(nodes, values, h, degree=degree, kernel=kernel)
    setup_s = time.perf_counter() - start
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        interp(points[:10])
        start = time.perf_counter()
        interp(points)
        eval_s = time.perf_counter() - start
    reach = get_kernel(kernel).support * h
    return {"evaluations_per_s": n_points / eval_s, "eval_s": eval_s, "setup_s": setup_s,
            "mean_neighbours": float(n_nodes * np.pi * reach ** 2),
            "n_undefined": interp.n_undefined, "n_nodes": n_nodes, "n_points": n_points,
            "degree": degree, "kernel": kernel}


if __name__ == "__main__":
    print(benchmark())
