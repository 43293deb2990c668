"""The fused SPH pair loop: continuity, momentum and artificial viscosity in one pass.

Each enabled effect is a small ``inline="always"`` numba function of one pair; `build_force_pass`
captures the chosen ones (and the kernel, the dimension and the case constants) in a closure and
compiles one loop for exactly that set, so a disabled effect is not in the machine code at all
(no branch, no ``+ 0``).  Passes are memoised on their full key.

The loop visits every pair once (half stencil over the cell grid: the own cell with j > i, and
half of the neighbouring cells) and applies the pair to both particles.  Rows after the active
block (ghost copies, `parsph.neighbours`) act on active rows; pairs of two passive rows are
skipped and nothing computed for a passive row is kept.  This relies on the symmetry of
eqs. 75, 79, 83, 84 and 115 (reference sec. 3.5.1: "the force on a given particle due to ...
another, is equal and opposite").  Notation: ``dx = x_i - x_j`` (eq. 121), ``r = |dx|``,
``fij = (dW/dr)/r`` so that ``grad_i W_ij = fij * dx``.  Boundary-boundary pairs are skipped:
boundary particles do not move and their velocity difference is zero.
"""
from __future__ import annotations

import math
from functools import lru_cache

import numba as nb
import numpy as np

from ..kernels import get_kernel
from ..particles import BOUNDARY


# --- momentum: the scalar P_ij with  dv_i/dt = -sum_j m_j P_ij grad_i W_ij  --------------------
# (The reference labels the left sides of eqs. 83 and 84 with j where i is meant.)

@nb.njit(inline="always")
def momentum_eq79(p_i, p_j, rho_i, rho_j):
    """Eq. 79: P_ij = (p_i + p_j) / (rho_i rho_j)."""
    return (p_i + p_j) / (rho_i * rho_j)


@nb.njit(inline="always")
def momentum_eq83(p_i, p_j, rho_i, rho_j):
    """Eq. 83: P_ij = 2 sqrt(p_i p_j) / (rho_i rho_j).

    Eq. 83 is derived for p >= 0.  For p_i, p_j of one sign the root keeps that sign, for mixed
    signs the pair term is zero; this keeps P_ij symmetric and continuous where p_i p_j > 0.
    (Eq. 80 in the reference has a slip: its right side should read -(2/rho) sqrt(p) grad sqrt(p).)
    """
    sign = 0.5 * (math.copysign(1.0, p_i) + math.copysign(1.0, p_j))
    return 2.0 * sign * math.sqrt(abs(p_i * p_j)) / (rho_i * rho_j)


@nb.njit(inline="always")
def momentum_eq84(p_i, p_j, rho_i, rho_j):
    """Eq. 84: P_ij = p_i/rho_i^2 + p_j/rho_j^2."""
    return p_i / (rho_i * rho_i) + p_j / (rho_j * rho_j)


MOMENTUM = {"eq79": momentum_eq79, "eq83": momentum_eq83, "eq84": momentum_eq84}


# --- continuity: (drho_i/dt, drho_j/dt) contributions of one pair ------------------------------

@nb.njit(inline="always")
def continuity_eq75(vdx_ij, vidx, vjdx, fij, rho_i, rho_j, m_i, m_j):
    """Eq. 75: drho_i/dt = rho_i sum_j (m_j/rho_j) (u_i - u_j) . grad_i W_ij (and i <-> j)."""
    s = vdx_ij * fij
    return rho_i * m_j / rho_j * s, rho_j * m_i / rho_i * s


@nb.njit(inline="always")
def continuity_eq73(vdx_ij, vidx, vjdx, fij, rho_i, rho_j, m_i, m_j):
    """Eq. 73: drho_i/dt = -rho_i sum_j (m_j/rho_j) u_j . grad_i W_ij.

    Eq. 72 is the same sum: its grad W_ij is taken with respect to x_j (the integration variable
    of eq. 71), i.e. grad_j W_ij = -grad_i W_ij.  Unlike eq. 75 it is not Galilean invariant.
    """
    return -rho_i * m_j / rho_j * vjdx * fij, rho_j * m_i / rho_i * vidx * fij


CONTINUITY = {"eq75": continuity_eq75, "eq73": continuity_eq73}


# --- artificial viscosity, eqs. 115-121 --------------------------------------------------------

def make_artificial_viscosity(alpha: float, beta: float, h: float, eta2: float):
    """Monaghan's Pi_ij (eq. 115) with phi_ij (eq. 116) and the means of eqs. 117-119.

    Branch-free: min(u_ij . x_ij, 0) makes Pi_ij vanish for separating pairs.  Returns
    (Pi_ij, |phi_ij|); |phi_ij| feeds the viscous time-step condition.
    """
    @nb.njit(inline="always")
    def artificial(vdx_ij, r2, cs_i, cs_j, rho_i, rho_j):
        phi = h * min(vdx_ij, 0.0) / (r2 + eta2)
        c_mean = 0.5 * (cs_i + cs_j)
        rho_mean = 0.5 * (rho_i + rho_j)
        return (-alpha * c_mean * phi + beta * phi * phi) / rho_mean, -phi
    return artificial


@lru_cache(maxsize=None)
def build_force_pass(dim: int, kernel_name: str, h: float, momentum: str, continuity: str,
                     viscosity: tuple | None):
    """Compile the pair loop for one set of effects.

    ``viscosity`` is None (compiled out) or ``(alpha, beta, eta)`` with phi^2 = (eta h)^2.
    ``momentum`` None compiles a continuity-only pass, ``continuity`` None a momentum-only pass
    (the two halves of a split step); each pass overwrites only the outputs it computes.
    The returned function is ``force_pass(x, v, rho, m, p, cs, kind, origin, shape, cell_start,
    gravity, a, drhodt, phimax)``; it overwrites ``a`` (gravity included, eq. 77), ``drhodt``
    and ``phimax``.
    """
    kernel = get_kernel(kernel_name)
    dshape = kernel.dshape
    support2 = (kernel.support * h) ** 2
    grad_scale = kernel.sigma(dim) / h ** (dim + 2)   # fij = grad_scale * f'(q) / q
    inv_h = 1.0 / h
    tiny = 1e-24 * h * h
    with_momentum = momentum is not None
    with_continuity = continuity is not None
    pressure_term = MOMENTUM[momentum or "eq84"]
    density_term = CONTINUITY[continuity or "eq75"]
    use_visc = viscosity is not None and with_momentum
    visc = make_artificial_viscosity(viscosity[0], viscosity[1], h, (viscosity[2] * h) ** 2) \
        if use_visc else None
    three = dim == 3
    # Half stencil: own cell (j > i) plus the neighbour cells "after" it.
    offsets = [(dx, dy, dz) for dz in (-1, 0, 1) for dy in (-1, 0, 1) for dx in (-1, 0, 1)
               if (dz, dy, dx) > (0, 0, 0) and (three or dz == 0) and (dim > 1 or dy == dz == 0)]
    stencil = np.array(offsets, dtype=np.int64).reshape(-1, 3)

    @nb.njit(inline="always")
    def pair(i, j, x, v, rho, m, p, cs, a, drhodt, phimax):
        """Apply the pair to j in place; return i's share (a0, a1, a2, drho_i, |phi|)."""
        dx0 = x[i, 0] - x[j, 0]
        dx1 = x[i, 1] - x[j, 1] if dim > 1 else 0.0
        dx2 = x[i, 2] - x[j, 2] if three else 0.0
        r2 = dx0 * dx0 + dx1 * dx1 + dx2 * dx2
        if r2 >= support2 or r2 < tiny:
            return 0.0, 0.0, 0.0, 0.0, 0.0
        q = math.sqrt(r2) * inv_h
        fij = grad_scale * dshape(q) / q
        vi0 = v[i, 0]
        vi1 = v[i, 1] if dim > 1 else 0.0
        vi2 = v[i, 2] if three else 0.0
        vidx = vi0 * dx0 + vi1 * dx1 + vi2 * dx2
        vjdx = v[j, 0] * dx0 + (v[j, 1] * dx1 if dim > 1 else 0.0) + (v[j, 2] * dx2 if three else 0.0)
        vdx = vidx - vjdx
        rho_i = rho[i]
        rho_j = rho[j]
        drho_i = 0.0
        if with_continuity:
            drho_i, drho_j = density_term(vdx, vidx, vjdx, fij, rho_i, rho_j, m[i], m[j])
            drhodt[j] += drho_j
        if not with_momentum:
            return 0.0, 0.0, 0.0, drho_i, 0.0
        big_p = pressure_term(p[i], p[j], rho_i, rho_j)
        phi_abs = 0.0
        if use_visc:
            pi_ij, phi_abs = visc(vdx, r2, cs[i], cs[j], rho_i, rho_j)
            big_p += pi_ij
            phimax[j] = max(phimax[j], phi_abs)
        s_i = m[j] * big_p * fij
        s_j = m[i] * big_p * fij
        a[j, 0] += s_j * dx0
        if dim > 1:
            a[j, 1] += s_j * dx1
        if three:
            a[j, 2] += s_j * dx2
        return -s_i * dx0, -s_i * dx1, -s_i * dx2, drho_i, phi_abs

    n_ranges = 2 + 2 * stencil.shape[0]     # own cell (active, passive), then 2 per neighbour

    @nb.njit(error_model="numpy")
    def force_pass(x, v, rho, m, p, cs, kind, origin, shape, cell_start, gravity, a, drhodt,
                   phimax):
        n_active = cell_start[0, -1]
        if with_momentum:
            a[:] = 0.0
            phimax[:] = 0.0
        if with_continuity:
            drhodt[:] = 0.0
        nx, ny, nz = shape[0], shape[1], shape[2]
        for cz in range(nz):
            for cy in range(ny):
                for cx in range(nx):
                    c = cx + nx * (cy + ny * cz)
                    for block in range(2):      # active rows, then passive (ghost) rows
                        for i in range(cell_start[block, c], cell_start[block, c + 1]):
                            bi = kind[i] == BOUNDARY
                            a0 = a1 = a2 = drho = phi = 0.0
                            # j ranges: own cell active rows after i and all passive rows (for an
                            # active i only), then both blocks of the half-stencil cells (only
                            # the active block for a passive i: ghost-ghost pairs are skipped)
                            for k in range(0 if block == 0 else 2, n_ranges):
                                if k == 0:
                                    j0, j1 = i + 1, cell_start[0, c + 1]
                                elif k == 1:
                                    j0, j1 = cell_start[1, c], cell_start[1, c + 1]
                                else:
                                    s, jb = (k - 2) // 2, (k - 2) % 2
                                    if block == 1 and jb == 1:
                                        continue
                                    ox = cx + stencil[s, 0]
                                    oy = cy + stencil[s, 1]
                                    oz = cz + stencil[s, 2]
                                    if ox < 0 or ox >= nx or oy < 0 or oy >= ny or oz < 0 or oz >= nz:
                                        continue
                                    o = ox + nx * (oy + ny * oz)
                                    j0, j1 = cell_start[jb, o], cell_start[jb, o + 1]
                                for j in range(j0, j1):
                                    if bi and kind[j] == BOUNDARY:
                                        continue
                                    t0, t1, t2, t3, t4 = pair(i, j, x, v, rho, m, p, cs, a,
                                                              drhodt, phimax)
                                    a0 += t0
                                    a1 += t1
                                    a2 += t2
                                    drho += t3
                                    phi = max(phi, t4)
                            if block == 1:
                                continue
                            if with_momentum:
                                a[i, 0] += a0
                                if dim > 1:
                                    a[i, 1] += a1
                                if three:
                                    a[i, 2] += a2
                                phimax[i] = max(phimax[i], phi)
                            if with_continuity:
                                drhodt[i] += drho
        for i in range(n_active if with_momentum else 0):   # gravity on fluid; walls stay
            for d in range(dim):
                a[i, d] = a[i, d] + gravity[d] if kind[i] != BOUNDARY else 0.0

    return force_pass
