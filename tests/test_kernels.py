"""Tests of parsph.kernels against Dalrymple (2007) section 3.1, eqs. 32, 37, 42-46, 53-55."""
from __future__ import annotations

import math
from fractions import Fraction as F

import numpy as np
import pytest
from numba import njit
from scipy.integrate import quad

from parsph import kernels as K
from parsph.kernels import KERNELS, get_kernel

NAMES = list(KERNELS)
CASES = [(n, d) for n in NAMES for d in (1, 2, 3)]
SURFACE = {1: 2.0, 2: 2.0 * math.pi, 3: 4.0 * math.pi}


def _skip_mps_1d(name, dim):
    if name == "mps" and dim == 1:
        with pytest.raises(ValueError, match="cannot be normalised in 1D"):
            KERNELS["mps"].sigma(1)
        pytest.skip("mps cannot be normalised in 1D (sigma(1) raises, checked)")


def _radial_moment(k, h, dim, power):
    """S_d int_0^{support h} W(r) r^(d-1+power) dr by adaptive quadrature."""
    pts = [h] if k.name == "cubic" else None          # the cubic's knot at q = 1
    val, _ = quad(lambda r: k.value(r, h, dim) * r ** (dim - 1 + power), 0.0, k.support * h,
                  points=pts, epsabs=0.0, epsrel=1e-13, limit=400)
    return SURFACE[dim] * val


# --- API -------------------------------------------------------------------------------------
def test_names_and_errors():
    assert NAMES == ["cubic", "gaussian", "mps", "quadratic", "quartic", "quintic", "wendland_c2"]
    assert get_kernel("cubic") is KERNELS["cubic"]
    with pytest.raises(ValueError, match="unknown kernel 'x'; allowed: cubic, gaussian, mps, "
                                         "quadratic, quartic, quintic, wendland_c2"):
        get_kernel("x")
    for k in KERNELS.values():
        for bad in (0, 4):
            with pytest.raises(ValueError):
                k.sigma(bad)
    with pytest.raises(ValueError):
        KERNELS["mps"].value(0.5, 1.0, 1)
    assert isinstance(KERNELS["cubic"].value(0.3, 1.0, 2), float)
    assert KERNELS["cubic"].value(np.zeros((2, 3)), 1.0, 2).shape == (2, 3)


# --- exact sigma table (hand derivation; the module derives them with Fractions) --------------
EXPECTED = {  # name: (sigma_1, sigma_2 * pi, sigma_3 * pi)
    "cubic": (F(2, 3), F(10, 7), F(1)),
    "mps": (None, F(1, 4), F(3, 16)),
    "quadratic": (F(3, 4), F(3, 2), F(15, 16)),
    "quartic": (F(5, 8), F(5, 4), F(105, 128)),
    "quintic": (F(3, 4), F(7, 4), F(21, 16)),
    "wendland_c2": (F(3, 4), F(7, 4), F(21, 16)),
}


@pytest.mark.parametrize("name", list(EXPECTED))
def test_sigma_closed_forms(name):
    for dim, exp in zip((1, 2, 3), EXPECTED[name]):
        exact = K.EXACT_SIGMA[name][dim]
        if exp is None:
            assert exact is None
            continue
        assert exact == (exp, 0 if dim == 1 else 1)
        assert KERNELS[name].sigma(dim) == pytest.approx(float(exp) / math.pi ** exact[1],
                                                         rel=1e-15)


def test_eq45_eq46_factorisations():
    """eq. 45 = (1-s)^3 (1+3s) (Wendland 1D C2); eq. 46 = (1-s)^4 (1+4s) (Wendland C2)."""
    one_m_s = {0: F(1), 1: F(-1)}
    assert K._pmul(K._ppow(one_m_s, 3), {0: F(1), 1: F(3)}) == {0: 1, 2: -6, 3: 8, 4: -3}
    assert K._pmul(K._ppow(one_m_s, 4), {0: F(1), 1: F(4)}) == {0: 1, 2: -10, 3: 20, 4: -15, 5: 4}
    s = np.linspace(0.0, 1.0, 101)   # and the module's factored shapes at s = q/2:
    np.testing.assert_allclose(K._NUMPY["quartic"][0](2 * s), 1 - 6 * s**2 + 8 * s**3 - 3 * s**4,
                               rtol=0, atol=1e-14)
    np.testing.assert_allclose(K._NUMPY["wendland_c2"][0](2 * s),
                               1 - 10 * s**2 + 20 * s**3 - 15 * s**4 + 4 * s**5, rtol=0, atol=1e-14)


# --- 1. normalisation by quadrature (eq. 37) ---------------------------------------------------
@pytest.mark.parametrize("name,dim", CASES)
@pytest.mark.parametrize("h", [1.0, 0.37])
def test_normalisation_quadrature(name, dim, h):
    _skip_mps_1d(name, dim)
    assert _radial_moment(KERNELS[name], h, dim, 0) == pytest.approx(1.0, rel=1e-8)


# --- 2. gradient = finite difference of value -------------------------------------------------
@pytest.mark.parametrize("name,dim", CASES)
def test_gradient_finite_difference(name, dim):
    _skip_mps_1d(name, dim)
    k, h = KERNELS[name], 0.8
    lo = 0.1 if name == "mps" else 0.02          # mps is singular at 0
    hi = 2.95 if name == "gaussian" else k.support - 0.02   # gaussian: jump e^-9 at q = 3
    r = np.linspace(lo, hi, 157) * h
    eps = 1e-5 * h
    fd = (k.value(r + eps, h, dim) - k.value(r - eps, h, dim)) / (2 * eps)
    g = k.dwdr(r, h, dim)
    np.testing.assert_allclose(g, fd, rtol=1e-6, atol=1e-8 * np.abs(g).max())


# --- 3. compact support -----------------------------------------------------------------------
@pytest.mark.parametrize("name,dim", CASES)
def test_compact_support(name, dim):
    _skip_mps_1d(name, dim)
    k, h = KERNELS[name], 1.3
    q = np.array([k.support, np.nextafter(k.support, 10.0), k.support + 0.5, 10.0, 1e6])
    assert np.all(k.value(q * h, h, dim) == 0.0)
    assert np.all(k.dwdr(q * h, h, dim) == 0.0)
    assert not np.any(np.signbit(k.dwdr(q * h, h, dim)))      # +0.0, not -0.0
    assert np.all(k.value(0.999 * k.support * h, h, dim) > 0.0)
    for x in q:
        assert k.shape(x) == 0.0 and k.dshape(x) == 0.0
        assert math.copysign(1.0, k.dshape(x)) == 1.0


# --- 4. hand-derivable values -----------------------------------------------------------------
def test_reference_values():
    h = 0.6
    assert KERNELS["cubic"].value(0.0, 1.0, 2) == pytest.approx(10 / (7 * math.pi), rel=1e-15)
    assert KERNELS["cubic"].value(0.0, h, 1) == pytest.approx(2 / (3 * h), rel=1e-15)  # eq. 32
    assert KERNELS["cubic"].value(h, h, 1) == pytest.approx(2 / (3 * h) / 4, rel=1e-15)
    assert KERNELS["quadratic"].value(0.0, h, 1) == pytest.approx(3 / (4 * h), rel=1e-15)
    assert KERNELS["quadratic"].value(0.0, h, 3) == pytest.approx(15 / (16 * math.pi * h**3))
    wc2 = KERNELS["wendland_c2"]
    assert wc2.value(0.0, h, 2) == pytest.approx(7 / (4 * math.pi * h**2), rel=1e-15)
    assert wc2.value(0.0, h, 3) == pytest.approx(21 / (16 * math.pi * h**3), rel=1e-15)
    # DualSPHysics' gradient factor: dW/dr = -5 alpha q (1 - q/2)^3 / h
    q = 0.7
    assert wc2.dwdr(q * h, h, 3) == pytest.approx(-5 * 21 / (16 * math.pi * h**4) * q
                                                  * (1 - q / 2) ** 3, rel=1e-14)
    r = np.linspace(0.0, 2.5, 401) * h   # eq. 46 at s = q/2 is Wendland C2, in every dim
    for dim in (1, 2, 3):
        np.testing.assert_allclose(KERNELS["quintic"].value(r, h, dim), wc2.value(r, h, dim),
                                   rtol=1e-15, atol=0)
    g = KERNELS["gaussian"]
    assert abs(g.value(0.0, h, 2) * math.pi * h**2 - 1) < 2e-4
    assert KERNELS["mps"].value(0.0, h, 2) == 0.0 and KERNELS["mps"].dwdr(0.0, h, 2) == 0.0
    assert KERNELS["mps"].value(h, h, 2) == pytest.approx(1 / (4 * math.pi * h**2))  # s = 1/2


# --- 6. gaussian renormalisation --------------------------------------------------------------
@pytest.mark.parametrize("dim", [1, 2, 3])
def test_gaussian_renormalisation(dim):
    s, s0 = KERNELS["gaussian"].sigma(dim), K.GAUSSIAN_UNTRUNCATED_SIGMA[dim]
    assert 0.0 < s / s0 - 1.0 < 1e-3


# --- njit shape/dshape agree with the numpy value/dwdr ----------------------------------------
def _loop(fn):
    @njit
    def ev(q):
        out = np.empty_like(q)
        for i in range(q.size):
            out[i] = fn(q[i])
        return out
    return ev


@pytest.mark.parametrize("name", NAMES)
def test_njit_matches_numpy(name):
    k, h = KERNELS[name], 0.9
    dim = 2
    q = np.concatenate([[0.0], np.linspace(1e-3, k.support + 0.3, 300), [k.support]])
    w, g = k.value(q * h, h, dim), k.dwdr(q * h, h, dim)   # (q h)/h != q in the last bit
    np.testing.assert_allclose(k.sigma(dim) / h**dim * _loop(k.shape)(q), w,
                               rtol=1e-13, atol=1e-15 * np.abs(w).max())
    np.testing.assert_allclose(k.sigma(dim) / h**(dim + 1) * _loop(k.dshape)(q), g,
                               rtol=1e-13, atol=1e-15 * np.abs(g).max())


# --- 5. lattice consistency sums (eqs. 53-55), dp = h/1.3 -------------------------------------
# eq. 53 tolerance on |sum W dV - 1| per (kernel, dim), max over the two points; measured values
# (lattice point / off-lattice point (0.37, 0.21, 0.13) dp):
#   cubic     1D 3.5e-3  2D 6.2e-5  3D 2.7e-3      gaussian 1D 4.5e-5 2D 2.9e-5 3D 1.0e-4
#   quadratic 1D 7.5e-2  2D 5.0e-2  3D 2.3e-2      quartic  1D 2.5e-3 2D 3.0e-5 3D 2.0e-3
#   quintic = wendland_c2: 1D 1.03e-2 2D 1.05e-2 3D 9.5e-3
#   mps off-lattice 2D 1.42e-1 3D 1.4e-2; at a lattice point (self term excluded) the raw sum is
#   0.577 (2D) / 0.838 (3D); adding the self cell's exact mass gives 0.962 / 0.979.
TOL53 = {
    "cubic": (1e-2, 2e-4, 5e-3), "gaussian": (1e-4, 1e-4, 2e-4), "quadratic": (0.15, 0.1, 0.05),
    "quartic": (5e-3, 1e-4, 5e-3), "quintic": (2e-2, 2e-2, 2e-2),
    "wendland_c2": (2e-2, 2e-2, 2e-2), "mps": (None, 0.2, 0.03),
}
TOL53_MPS_SELF_CELL = {2: 0.06, 3: 0.04}
OFF = np.array([0.37, 0.21, 0.13])


def _mps_self_cell_mass(h, dp, dim):
    """Exact int of the mps W over the particle's own cell [-dp/2, dp/2]^d (the excluded i = j)."""
    b = dp / 2
    if dim == 2:   # int_square dA / r = 8 b ln(1 + sqrt 2)
        inv_r = 8 * b * math.log(1 + math.sqrt(2))
    else:          # int_cube dV / r = b^2 (24 ln((1 + sqrt 3)/sqrt 2) - 2 pi)
        inv_r = b * b * (24 * math.log((1 + math.sqrt(3)) / math.sqrt(2)) - 2 * math.pi)
    return KERNELS["mps"].sigma(dim) / h**dim * (2 * h * inv_r - dp**dim)


def _lattice_sums(k, h, dim, s):
    dp = h / 1.3
    n = int(math.ceil(k.support * 1.3)) + 2
    ax = np.arange(-n, n + 1) * dp
    x = np.stack([g.ravel() for g in np.meshgrid(*([ax] * dim), indexing="ij")], axis=1)
    d = x - s
    wdv = k.value(np.linalg.norm(d, axis=1), h, dim) * dp**dim
    return wdv.sum(), (wdv[:, None] * d).sum(axis=0), (wdv * d[:, 0] ** 2).sum()


@pytest.mark.parametrize("name,dim", CASES)
@pytest.mark.parametrize("where", ["lattice", "off"])
def test_lattice_consistency(name, dim, where):
    """Eqs. 53-55 on a regular lattice, dp = h/1.3.

    eq. 53: sum W dV = 1 within TOL53 (every tolerance is < 1/3, so a sigma off by 2 or pi fails;
            checked explicitly).  MPS at a lattice point: the self term is excluded (W(0) := 0),
            so the self cell's exact mass is added before comparing.
    eq. 54: sum W (x - s) dV = 0: exact to round-off at a lattice point (symmetry), small off it.
    eq. 55: the reference's "= 0" (also in eq. 52) is a slip: for a positive kernel
            int W (x - s)^2 dx > 0.  We check the sum is positive and matches the quadrature
            value int W r_x^2 dV = (1/d) int W r^2 dV within 5 %.
    """
    _skip_mps_1d(name, dim)
    k, h = KERNELS[name], 0.7
    s = np.zeros(dim) if where == "lattice" else OFF[:dim] * h / 1.3
    m0, m1, m2 = _lattice_sums(k, h, dim, s)
    tol = TOL53[name][dim - 1]
    if name == "mps" and where == "lattice":
        m0 += _mps_self_cell_mass(h, h / 1.3, dim)
        tol = TOL53_MPS_SELF_CELL[dim]
    assert tol < 1 / 3
    assert abs(m0 - 1) < tol
    for wrong in (2.0, 0.5, math.pi, 1 / math.pi):
        assert abs(wrong * m0 - 1) > tol
    if where == "lattice":
        assert np.abs(m1).max() < 1e-13 * h
    else:
        assert np.abs(m1).max() < (3e-2 if name == "mps" else 5e-3) * h
    exact2 = _radial_moment(k, h, dim, 2) / dim
    assert m2 > 0 and exact2 > 0
    assert m2 == pytest.approx(exact2, rel=5e-2)


def test_closure_capture_in_njit_loop():
    """The force loop's pattern: capture k.shape / k.dshape in an njit closure."""
    k = get_kernel("wendland_c2")
    f, df, sig, h = k.shape, k.dshape, k.sigma(3), 0.5

    @njit
    def loop(r):
        acc = 0.0
        for i in range(r.size):
            q = r[i] / h
            acc += f(q) + h * df(q)
        return acc * sig / h**3

    r = np.linspace(0.0, 1.2, 50)
    assert loop(r) == pytest.approx(np.sum(k.value(r, h, 3) + h * h * k.dwdr(r, h, 3)), rel=1e-13)
