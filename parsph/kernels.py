"""SPH smoothing kernels (Dalrymple 2007, "Particle methods and waves", section 3.1).

Every kernel is written W(r, h) = sigma_d / h**d * f(q), q = r / h, with a shape function
f(q) that is exactly 0 for q >= `support`, and dW/dr = sigma_d / h**(d+1) * f'(q).

name         equation  support  f(q)                                     sigma_1, sigma_2, sigma_3
cubic        eq. 32    2        1 - 3/2 q^2 + 3/4 q^3 (q<1), (2-q)^3/4   2/3, 10/(7 pi), 1/pi
gaussian     eq. 42    3        exp(-q^2), truncated at q = 3            see `_gaussian_sigma`
mps          eq. 43    2        1/s - 1, s = q/2; W(0) := 0              none, 1/(4 pi), 3/(16 pi)
quadratic    eq. 44    2        q^2/4 - q + 1 = (1 - q/2)^2              3/4, 3/(2 pi), 15/(16 pi)
quartic      eq. 45    2        1 - 6s^2 + 8s^3 - 3s^4 = (1-s)^3 (1+3s)  5/8, 5/(4 pi), 105/(128 pi)
quintic      eq. 46    2        1 - 10s^2 + 20s^3 - 15s^4 + 4s^5         3/4, 7/(4 pi), 21/(16 pi)
wendland_c2  DualSPH.  2        (1 - q/2)^4 (2q + 1)                     3/4, 7/(4 pi), 21/(16 pi)
(cubic 2D/3D sigmas are Monaghan's; eq. 32 itself gives only the 1D 2/(3h).)

Scaling of eqs. 43, 45, 46.  The reference writes these with support q < 1.  In parsph every
compact kernel reaches 2h, so the polynomial is evaluated at s = q/2 (the reference's "h" is
parsph's support radius R = 2h).  The reference leaves alpha open; the sigmas above are derived
exactly at import time (`_exact_sigma`, fractions.Fraction moment integrals of the reference's own
coefficients): with R = 2 (units of h) and P(s) the polynomial,
    sigma_1 = 1 / (2 R  int_0^1 P ds),  sigma_2 = 1 / (2 pi R^2 int_0^1 P s ds),
    sigma_3 = 1 / (4 pi R^3 int_0^1 P s^2 ds).
  quartic: int P = 2/5, int P s = 1/10, int P s^2 = 4/105  -> 5/8, 5/(4 pi), 105/(128 pi)
  quintic: int P = 1/3, int P s = 1/14, int P s^2 = 1/42   -> 3/4, 7/(4 pi), 21/(16 pi)
  mps:     int P diverges (log), int P s = 1/2, int P s^2 = 1/6 -> (none), 1/(4 pi), 3/(16 pi)

Findings.  Eq. 45's polynomial is (1-s)^3 (1+3s): Wendland's C2 function for d = 1, as the text
says (it is not the M5 quartic B-spline).  Eq. 46's polynomial is (1-s)^4 (1+4s): Wendland's C2
function for d <= 3 (not Morris' quintic B-spline); with s = q/2 it is exactly DualSPHysics'
Wendland C2 kernel, so `quintic` and `wendland_c2` are the same kernel in every dimension.  Their
sigmas are derived independently (eq. 46 coefficients vs. the factored DualSPHysics form) and
reproduce DualSPHysics' 7/(4 pi h^2) and 21/(16 pi h^3); DualSPHysics has no 1D, and the same
polynomial normalised on the line gives 3/4 (int_0^2 (1-q/2)^4 (2q+1) dq = 2/3).
The MPS weight (eq. 43) is singular at q = 0 and, since int (1/s - 1) ds diverges, cannot be
normalised in 1D (`sigma(1)` raises ValueError); MPS sums exclude i = j, so W(0) := 0, f'(0) := 0.

`shape` / `dshape` are numba functions (inline="always") meant to be captured by njit force
loops; `value` / `dwdr` are plain-numpy vectorised versions for setup, analysis and tests.
The module has no MPI and no I/O.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Callable

import numpy as np
from numba import njit

# ----------------------------------------------------------------------------------------------
# Exact normalisation: f(q) as pieces (a, b, {power: Fraction}) of Laurent polynomials in q.
# ----------------------------------------------------------------------------------------------
_SURFACE = {1: (Fraction(2), 0), 2: (Fraction(2), 1), 3: (Fraction(4), 1)}  # S_d = c * pi**p


def _pmul(a: dict, b: dict) -> dict:
    out: dict = {}
    for i, x in a.items():
        for j, y in b.items():
            out[i + j] = out.get(i + j, Fraction(0)) + x * y
    return {k: v for k, v in out.items() if v != 0}


def _ppow(a: dict, n: int) -> dict:
    out = {0: Fraction(1)}
    for _ in range(n):
        out = _pmul(out, a)
    return out


def _in_q(poly_s: dict, radius: int = 2) -> dict:
    """P(s) -> P(q / radius): coefficient of q**k is c_k / radius**k."""
    return {k: Fraction(c) / Fraction(radius) ** k for k, c in poly_s.items()}


def _exact_sigma(pieces, dim: int):
    """sigma_d = 1 / (S_d int f(q) q**(d-1) dq) as (c, p) meaning c / pi**p; None if divergent."""
    moment = Fraction(0)
    for a, b, poly in pieces:
        a, b = Fraction(a), Fraction(b)
        for k, c in poly.items():
            e = k + dim                     # int q**(k+d-1) dq = q**e / e
            if e <= 0:
                if a == 0:
                    return None             # int_0 q**(e-1) dq diverges at 0
                raise NotImplementedError("log/negative powers away from 0")
            moment += Fraction(c) * (b ** e - a ** e) / e
    c_s, p = _SURFACE[dim]
    return 1 / (c_s * moment), p


def _fmt(exact) -> str:
    if exact is None:
        return "none"
    c, p = exact
    if p == 0:
        return str(c)
    return f"{c.numerator}/({c.denominator} pi)" if c.denominator != 1 else f"{c.numerator}/pi"


# Shape functions exactly as the reference writes them (eq. 32, 44-46), or as DualSPHysics does.
_F = Fraction
_PIECES = {
    "cubic": [(0, 1, {0: _F(1), 2: _F(-3, 2), 3: _F(3, 4)}),                       # eq. 32
              (1, 2, _pmul({0: _F(1, 4)}, _ppow({0: _F(2), 1: _F(-1)}, 3)))],
    "quadratic": [(0, 2, {0: _F(1), 1: _F(-1), 2: _F(1, 4)})],                        # eq. 44
    "quartic": [(0, 2, _in_q({0: 1, 2: -6, 3: 8, 4: -3}))],                          # eq. 45
    "quintic": [(0, 2, _in_q({0: 1, 2: -10, 3: 20, 4: -15, 5: 4}))],                # eq. 46
    "mps": [(0, 2, _in_q({-1: 1, 0: -1}))],                                          # eq. 43
    "wendland_c2": [(0, 2, _pmul(_ppow({0: _F(1), 1: _F(-1, 2)}, 4), {0: _F(1), 1: _F(2)}))],
}
EXACT_SIGMA = {name: {d: _exact_sigma(p, d) for d in (1, 2, 3)} for name, p in _PIECES.items()}


def _gaussian_sigma(dim: int) -> float:
    """Gaussian (eq. 42) renormalised over the ball q < 3.

    The reference's (untruncated) alphas are 1/sqrt(pi), 1/pi, 1/pi**1.5.  Truncation at q = 3
    removes a tail; renormalising so that the truncated kernel integrates exactly to 1 gives
      1D: 1 / (sqrt(pi) erf 3)                       (+2.2e-5 relative to 1/sqrt(pi))
      2D: 1 / (pi (1 - e^-9))                        (+1.23e-4 relative to 1/pi)
      3D: 1 / (pi**1.5 erf 3 - 6 pi e^-9)            (+4.4e-4 relative to 1/pi**1.5)
    """
    e9, erf3 = math.exp(-9.0), math.erf(3.0)
    return {1: 1.0 / (math.sqrt(math.pi) * erf3),
            2: 1.0 / (math.pi * (1.0 - e9)),
            3: 1.0 / (math.pi ** 1.5 * erf3 - 6.0 * math.pi * e9)}[dim]


GAUSSIAN_UNTRUNCATED_SIGMA = {1: 1.0 / math.sqrt(math.pi), 2: 1.0 / math.pi, 3: math.pi ** -1.5}

# ----------------------------------------------------------------------------------------------
# numba shape functions f(q), f'(q) (q >= 0): exactly 0.0 for q >= support.  Compact kernels of
# the (1 - q/2)^n family use t = max(1 - q/2, 0), which is 0 for q >= 2; "0.0 - x" avoids -0.0.
# ----------------------------------------------------------------------------------------------
@njit(inline="always")
def _cubic_f(q):
    if q < 1.0:
        return 1.0 - q * q * (1.5 - 0.75 * q)
    t = max(2.0 - q, 0.0)
    return 0.25 * t * t * t


@njit(inline="always")
def _cubic_df(q):
    if q < 1.0:
        return q * (2.25 * q - 3.0)
    t = max(2.0 - q, 0.0)
    return 0.0 - 0.75 * t * t


@njit(inline="always")
def _gaussian_f(q):
    return math.exp(-q * q) if q < 3.0 else 0.0


@njit(inline="always")
def _gaussian_df(q):
    return 0.0 - 2.0 * q * math.exp(-q * q) if q < 3.0 else 0.0


@njit(inline="always")
def _mps_f(q):                      # W(0) := 0: the MPS weight is defined for i != j only
    return 2.0 / q - 1.0 if 0.0 < q < 2.0 else 0.0


@njit(inline="always")
def _mps_df(q):
    return -2.0 / (q * q) if 0.0 < q < 2.0 else 0.0


@njit(inline="always")
def _quadratic_f(q):                # (1 - q/2)^2
    t = max(1.0 - 0.5 * q, 0.0)
    return t * t


@njit(inline="always")
def _quadratic_df(q):
    return 0.0 - max(1.0 - 0.5 * q, 0.0)


@njit(inline="always")
def _quartic_f(q):                  # (1-s)^3 (1+3s), s = q/2
    t = max(1.0 - 0.5 * q, 0.0)
    return t * t * t * (1.0 + 1.5 * q)


@njit(inline="always")
def _quartic_df(q):
    t = max(1.0 - 0.5 * q, 0.0)
    return 0.0 - 3.0 * q * t * t


@njit(inline="always")
def _wc2_f(q):                      # (1-s)^4 (1+4s), s = q/2, == (1 - q/2)^4 (2q + 1)
    t = max(1.0 - 0.5 * q, 0.0)
    t2 = t * t
    return t2 * t2 * (2.0 * q + 1.0)


@njit(inline="always")
def _wc2_df(q):
    t = max(1.0 - 0.5 * q, 0.0)
    return 0.0 - 5.0 * q * t * t * t


# numpy twins: the same formulas on arrays q >= 0.
def _np_t(q, a=1.0, b=0.5):
    return np.maximum(a - b * q, 0.0)


def _np_mps(q, fn):
    inside = (q > 0.0) & (q < 2.0)
    return np.where(inside, fn(np.where(inside, q, 1.0)), 0.0)


_NUMPY = {
    "cubic": (lambda q: np.where(q < 1.0, 1.0 - q * q * (1.5 - 0.75 * q),
                                 0.25 * _np_t(q, 2, 1) ** 3),
              lambda q: np.where(q < 1.0, q * (2.25 * q - 3.0), 0.0 - 0.75 * _np_t(q, 2, 1) ** 2)),
    "gaussian": (lambda q: np.where(q < 3.0, np.exp(-q * q), 0.0),
                 lambda q: np.where(q < 3.0, 0.0 - 2.0 * q * np.exp(-q * q), 0.0)),
    "mps": (lambda q: _np_mps(q, lambda x: 2.0 / x - 1.0),
            lambda q: _np_mps(q, lambda x: -2.0 / (x * x))),
    "quadratic": (lambda q: _np_t(q) ** 2, lambda q: 0.0 - _np_t(q)),
    "quartic": (lambda q: _np_t(q) ** 3 * (1.0 + 1.5 * q),
                lambda q: 0.0 - 3.0 * q * _np_t(q) ** 2),
    "wendland_c2": (lambda q: _np_t(q) ** 4 * (2.0 * q + 1.0),
                    lambda q: 0.0 - 5.0 * q * _np_t(q) ** 3),
}


# ----------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Kernel:
    """W(r, h) = sigma(dim) / h**dim * shape(r/h); zero for r/h >= support."""
    name: str
    support: float
    equation: str
    shape: Callable = field(repr=False)
    dshape: Callable = field(repr=False)
    _np_shape: Callable = field(repr=False, compare=False)
    _np_dshape: Callable = field(repr=False, compare=False)
    _sigmas: tuple = field(repr=False)          # (sigma_1, sigma_2, sigma_3); None: impossible
    _no_sigma: str = field(default="", repr=False)

    def sigma(self, dim: int) -> float:
        """Normalisation sigma_d (int W dV = 1); ValueError for dim not in 1, 2, 3 or impossible."""
        if dim not in (1, 2, 3):
            raise ValueError(f"kernel '{self.name}': dimension must be 1, 2 or 3, got {dim!r}")
        s = self._sigmas[int(dim) - 1]
        if s is None:
            raise ValueError(f"kernel '{self.name}' cannot be normalised in {dim}D: "
                             f"{self._no_sigma}")
        return s

    def sigma_closed_form(self, dim: int) -> str:
        """The exact sigma_d as text, e.g. '10/(7 pi)' (gaussian: its formula)."""
        self.sigma(dim)
        if self.name == "gaussian":
            return {1: "1/(sqrt(pi) erf 3)", 2: "1/(pi (1 - e^-9))",
                    3: "1/(pi^1.5 erf 3 - 6 pi e^-9)"}[int(dim)]
        return _fmt(EXACT_SIGMA[self.name][int(dim)])

    def value(self, r, h, dim):
        """W(r, h) in `dim` dimensions (numpy, broadcasting over r and h; r >= 0)."""
        sig = self.sigma(dim)
        r = np.asarray(r, dtype=np.float64)
        h = np.asarray(h, dtype=np.float64)
        out = sig / h ** dim * self._np_shape(r / h)
        return float(out) if out.ndim == 0 else out

    def dwdr(self, r, h, dim):
        """dW/dr(r, h) in `dim` dimensions (numpy, broadcasting over r and h; r >= 0)."""
        sig = self.sigma(dim)
        r = np.asarray(r, dtype=np.float64)
        h = np.asarray(h, dtype=np.float64)
        out = sig / h ** (dim + 1) * self._np_dshape(r / h)
        return float(out) if out.ndim == 0 else out


def _sig(name):
    return tuple(None if e is None else float(e[0]) / math.pi ** e[1]
                 for e in (EXACT_SIGMA[name][d] for d in (1, 2, 3)))


_NUMBA = {"cubic": (_cubic_f, _cubic_df), "gaussian": (_gaussian_f, _gaussian_df),
          "mps": (_mps_f, _mps_df), "quadratic": (_quadratic_f, _quadratic_df),
          "quartic": (_quartic_f, _quartic_df), "wendland_c2": (_wc2_f, _wc2_df)}


def _make(name, support, equation, impl, sigmas, no_sigma=""):
    return Kernel(name, support, equation, *_NUMBA[impl], *_NUMPY[impl], sigmas, no_sigma)


KERNELS: dict[str, Kernel] = {
    "cubic": _make("cubic", 2.0, "eq. 32", "cubic", _sig("cubic")),
    # Gaussian, eq. 42.  The reference says it satisfies "Eqns. 34 and 35": a slip, those define
    # the delta function; it means the kernel conditions eqs. 37-38.  Truncated at q = 3 here.
    "gaussian": _make("gaussian", 3.0, "eq. 42", "gaussian",
                      tuple(_gaussian_sigma(d) for d in (1, 2, 3))),
    "mps": _make("mps", 2.0, "eq. 43", "mps", _sig("mps"),
                 "int_0 (1/s - 1) ds diverges (the MPS weight is singular at r = 0); "
                 "use it in 2D or 3D"),
    "quadratic": _make("quadratic", 2.0, "eq. 44", "quadratic", _sig("quadratic")),
    "quartic": _make("quartic", 2.0, "eq. 45", "quartic", _sig("quartic")),
    # eq. 46 at s = q/2 is (1 - q/2)^4 (2q + 1): the Wendland C2 implementation; its sigma is
    # derived from eq. 46's own coefficients (and agrees with wendland_c2's).
    "quintic": _make("quintic", 2.0, "eq. 46", "wendland_c2", _sig("quintic")),
    "wendland_c2": _make("wendland_c2", 2.0, "Wendland C2 (DualSPHysics)", "wendland_c2",
                         _sig("wendland_c2")),
}


# Smallest h/dp at which each kernel keeps water at rest still (spurious speed below 1% of
# sqrt(gH) for 100 sqrt(H/g), tests/stability): Wendland C2 (= eq. 46) needs 1.5, at 1.3 it
# reaches 1.05% after 3.4 s in a 10-row tank.  The quadratic (eq. 44) and MPS (eq. 43)
# kernels pass no h/dp tried (1.3-2.0): 1.04% and 1.6% within the first 0.5 s.
MIN_STILL_WATER_HDX = {"cubic": 1.3, "gaussian": 1.3, "quartic": 1.3, "quintic": 1.5,
                       "wendland_c2": 1.5, "quadratic": None, "mps": None}


def get_kernel(name: str) -> Kernel:
    """The kernel called `name`; ValueError listing the allowed names otherwise."""
    try:
        return KERNELS[name]
    except (KeyError, TypeError):
        raise ValueError(f"unknown kernel {name!r}; allowed: {', '.join(KERNELS)}") from None
