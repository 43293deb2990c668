"""Time integrators (reference sec. 3.5).

``evaluate(ps, what)`` computes ``a`` and ``drhodt`` ("all", one fused pass), ``drhodt`` only
("density") or ``a`` only ("forces") at the particles' current state; each integrator lists the
passes it uses in ``passes``.  ``evaluate`` may re-order
the rows of ``ps`` (cell sort), so the integrators keep their history as fields of ``ps`` and
never hold row indices across it.  Only fluid particles move; boundary particles keep their
position and velocity while their density evolves (the reference's first kind of boundary,
sec. 3.8), floored at rho0 so that a wall never sucks fluid in (as DualSPHysics does).
The updates are numba loops over rows, so a step costs no temporary arrays.
"""
from __future__ import annotations

import numba as nb

from .particles import FLUID


@nb.njit(cache=True)
def _advance(base, rate, dt, kind, moving_only):
    """base += dt * rate, row by row (only fluid rows when ``moving_only``)."""
    for i in range(base.shape[0]):
        if moving_only and kind[i] != FLUID:
            continue
        for d in range(base.shape[1]):
            base[i, d] += dt * rate[i, d]


@nb.njit(cache=True)
def _advance_density(rho, drhodt, dt, kind, rho0):
    for i in range(rho.shape[0]):
        rho[i] += dt * drhodt[i]
        if kind[i] != FLUID and rho[i] < rho0:
            rho[i] = rho0


@nb.njit(cache=True)
def _correct(x, v, rho, x_n, v_n, rho_n, a, drhodt, dt, kind, rho0):
    """Corrector of the predictor-corrector: from the saved level n with the midpoint rates."""
    for i in range(x.shape[0]):
        rho[i] = rho_n[i] + dt * drhodt[i]
        if kind[i] != FLUID:
            rho[i] = max(rho[i], rho0)
            continue
        for d in range(x.shape[1]):
            v_new = v_n[i, d] + dt * a[i, d]
            x[i, d] = x_n[i, d] + 0.5 * dt * (v_n[i, d] + v_new)
            v[i, d] = v_new


class Verlet:
    """Velocity Verlet in its half-step form, eqs. 100-102 (kick, drift, kick).

    v_{n+1/2} = v_n + a_n dt/2 (eq. 100);  x_{n+1} = x_n + v_{n+1/2} dt (eq. 101);
    v_{n+1} = v_{n+1/2} + a_{n+1} dt/2 (eq. 102).
    The density is a position-like variable advanced with its midpoint rate:
    rho_{n+1} = rho_n + dt D(x_{n+1/2}, v_{n+1/2}), so the pressure of a_{n+1} belongs to the
    same time as x_{n+1}.  That takes two passes per step (continuity at the half drift, then
    momentum at x_{n+1}).  With one fused pass the pressure lags the positions by half a step,
    which was measured to be unstable at the free surface of the hydrostatic tank.
    Second order for forces that do not depend on velocity: a_{n+1} is evaluated with
    v_{n+1/2}, so the artificial viscosity term makes it first order in its (small) share.
    """
    name = "verlet"
    passes = ("density", "forces")

    def __init__(self, rho0: float):
        self.rho0 = rho0

    def prepare(self, ps):
        ps.add("rho_n", ps.rho.copy())

    def step(self, ps, dt: float, evaluate) -> None:
        _advance(ps.v, ps.a, 0.5 * dt, ps.kind, True)
        _advance(ps.x, ps.v, 0.5 * dt, ps.kind, True)
        ps.rho_n[:] = ps.rho           # rho_{n+1/2} from the last rate: eqs. 75/73 carry rho_i
        _advance_density(ps.rho, ps.drhodt, 0.5 * dt, ps.kind, self.rho0)
        evaluate(ps, "density")
        ps.rho[:] = ps.rho_n
        _advance_density(ps.rho, ps.drhodt, dt, ps.kind, self.rho0)
        _advance(ps.x, ps.v, 0.5 * dt, ps.kind, True)
        evaluate(ps, "forces")
        _advance(ps.v, ps.a, 0.5 * dt, ps.kind, True)


class PredictorCorrector:
    """Monaghan's modified-Euler predictor-corrector, eqs. 90-91 and the correction after them.

    Predict to the midpoint with the last derivative f (as Monaghan does in practice, the
    previous step's midpoint value stands in for f_n, saving one evaluation), evaluate
    f_{n+1/2} there, then correct: v_{n+1} = v_n + dt f_{n+1/2}, x_{n+1} = x_n + dt
    (v_n + v_{n+1})/2, rho likewise.  Second order overall.
    """
    name = "predictor_corrector"
    passes = ("all",)

    def __init__(self, rho0: float):
        self.rho0 = rho0

    def prepare(self, ps):
        for name in ("x", "v", "rho"):
            ps.add(name + "_n", ps.fields[name].copy())

    def step(self, ps, dt: float, evaluate) -> None:
        ps.x_n[:] = ps.x
        ps.v_n[:] = ps.v
        ps.rho_n[:] = ps.rho
        _advance(ps.x, ps.v, 0.5 * dt, ps.kind, True)
        _advance(ps.v, ps.a, 0.5 * dt, ps.kind, True)
        _advance_density(ps.rho, ps.drhodt, 0.5 * dt, ps.kind, self.rho0)
        evaluate(ps, "all")
        _correct(ps.x, ps.v, ps.rho, ps.x_n, ps.v_n, ps.rho_n, ps.a, ps.drhodt, dt, ps.kind,
                 self.rho0)


INTEGRATORS = {"verlet": Verlet, "predictor_corrector": PredictorCorrector}
