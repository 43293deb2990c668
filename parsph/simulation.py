"""The run loop: rebuild (migration, halo, cell sort), force evaluation, time step, integration,
gauges, output, checks.

This is the only module that calls the physics, `parsph.parallel` and `parsph.io`.  One
`Simulation` drives one case on one rank; under ``mpirun`` every rank runs its own and they
meet in the collectives of `parsph.parallel`.  ``Simulation(case).run()`` is the whole run;
``.compile()`` then ``.step()`` advance it from Python.
"""
from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

from . import __version__
from .integrators import INTEGRATORS
from .io.snapshots import snapshot_path, write_snapshot
from .io.tables import GaugeWriter, write_json
from .kernels import get_kernel
from .neighbours import build_grid, max_displacement
from .parallel.comm import get_comm
from .parallel.decomp import BOUNDARY_COST, Slabs, imbalance, measured_costs
from .parallel.halo import HaloPlan, migrate
from .particles import BOUNDARY
from .physics.eos import build_tait
from .physics.forces import build_force_pass
from .physics.reinit import build_reinit
from .physics.timestep import time_step
from .run_report import RunReport
from .setup import build_particles

GHOST_FIELDS = ("x", "v", "rho")     # what changes between rebuilds and the passes read of j
BALANCE_STEPS = 50                   # least steps between two load-balance checks


class RunError(RuntimeError):
    """The run went wrong (NaN, a particle out of the domain, dt collapse): a one-line diagnosis."""


class Simulation:
    """A case, its particles and compiled passes; ``run()`` steps to ``time.end``."""

    def __init__(self, case, output: str | Path | None = None, quiet: bool = False, comm=None):
        self.case = case
        self.comm = comm or get_comm()
        ps, self.const = build_particles(case)
        c, phys = self.const, case.physics
        self.kernel = get_kernel(phys.kernel)
        visc = phys.viscosity
        self.visc_alpha = visc.alpha if visc.type == "artificial" else None
        self.integrator = INTEGRATORS[case.time.integrator](c.rho0)
        visc_args = (visc.alpha, visc.beta, visc.eta) if visc.type == "artificial" else None
        split = {"all": (phys.momentum, phys.continuity), "density": (None, phys.continuity),
                 "forces": (phys.momentum, None)}
        self.passes = {what: build_force_pass(c.dim, phys.kernel, c.h, *split[what], visc_args)
                       for what in self.integrator.passes}
        self.reinit = build_reinit(c.dim, phys.kernel, c.h, phys.reinit.method) \
            if phys.reinit.method != "none" else None
        self.tait = build_tait(c.rho0, c.b, c.gamma)
        self.integrator.prepare(ps)
        ps.add("x_sorted", ps.x.copy())
        skin = case.neighbours.skin * c.support
        self.cell_size = c.support + skin
        self.half_skin = 0.5 * skin
        self.anchor = np.zeros(3)
        self.anchor[:c.dim] = c.domain_min
        self.slabs = self._initial_slabs(ps)
        ps.keep(self.slabs.owner(ps.x) == self.comm.rank)
        self.ps = ps
        self.halo = None
        self.grid = None
        self.output = Path(output or case.output.directory or Path("runs") / case.name)
        self.report = RunReport(self, quiet or self.comm.rank != 0)
        self.t = 0.0
        self.step_no = 0
        self.dt = math.nan
        self.min_dt = 1e-6 * c.h / c.c0     # dt below this is a collapse
        self.last_snapshot_step = -1
        self.balanced_at, self.forces_at_balance = 0, 0.0

    # --- decomposition -------------------------------------------------------------------------
    def _initial_slabs(self, ps) -> Slabs:
        c, par = self.const, self.case.parallel
        extent = np.asarray(c.domain_max) - np.asarray(c.domain_min)
        axis = par.axis if par.axis is not None else int(np.argmax(extent))
        if self.comm.size == 1:
            return Slabs(axis, [-np.inf, np.inf])
        if not par.balance:
            return Slabs.uniform(axis, c.domain_min[axis], c.domain_max[axis], self.comm.size)
        return Slabs.balanced(axis, ps.x[:, axis], self._costs(ps), self.comm.size)

    @staticmethod
    def _costs(ps) -> np.ndarray:
        return np.where(ps.kind == BOUNDARY, BOUNDARY_COST, 1.0)

    def _rebalance(self) -> bool:
        """New slab edges when the ranks' measured pass times differ by more than the threshold.

        Checked at rebuilds at least `BALANCE_STEPS` steps apart, so each time is well measured.
        """
        par, ps = self.case.parallel, self.ps
        if self.comm.size == 1 or not par.balance or \
                self.step_no - self.balanced_at < BALANCE_STEPS:
            return False
        seconds = self.report.timers["forces"] - self.forces_at_balance
        times = self.comm.allgather(seconds)
        self.balanced_at, self.forces_at_balance = self.step_no, self.report.timers["forces"]
        if imbalance(times) <= par.imbalance:
            return False
        axis = self.slabs.axis
        model = self._costs(ps)
        costs = measured_costs(model, seconds, float(model.sum()))
        coords = np.concatenate(self.comm.allgather(ps.x[:, axis]))
        self.slabs = Slabs.balanced(axis, coords, np.concatenate(self.comm.allgather(costs)),
                                    self.comm.size)
        return True

    def rebuild(self) -> None:
        """Between steps: migrate, rebalance, rebuild the halo, sort both blocks by cell."""
        t0 = time.perf_counter()
        ps = self.ps
        ps.drop_ghosts()
        moved = migrate(ps, self.slabs, self.comm)
        if self._rebalance():
            moved += migrate(ps, self.slabs, self.comm)
            self.report.count("rebalances")
        t1 = time.perf_counter()
        self.halo = HaloPlan(ps, self.slabs, self.comm, self.cell_size)
        t2 = time.perf_counter()
        order, self.grid = build_grid(ps.x, self.cell_size, ps.n_local, self.anchor)
        ps.permute(order)
        self.halo.reorder(order, ps.n_local)
        ps.x_sorted[:] = ps.x
        self.report.count("rebuilds")
        self.report.count("migrated", moved)
        self.report.add_time("migration", t1 - t0)
        self.report.add_time("halo", t2 - t1)
        self.report.add_time("neighbours", time.perf_counter() - t2)

    def needs_rebuild(self, dt: float) -> bool:
        """True when a particle may move more than half the skin since the last sort by the end
        of the coming step (|v| dt + |a| dt^2 bounds both integrators' drift)."""
        if self.grid is None:
            return True
        own = self.ps.owned()
        moved = max_displacement(own.x, own.x_sorted) if own.n else 0.0
        if own.n:
            moved += dt * float(np.sqrt(np.max(np.einsum("ij,ij->i", own.v, own.v)))) + \
                dt * dt * float(np.sqrt(np.max(np.einsum("ij,ij->i", own.a, own.a))))
        return self.comm.allreduce(moved, op="max") > self.half_skin

    # --- one force evaluation ------------------------------------------------------------------
    def evaluate(self, _owned=None, what: str = "all") -> None:
        """Ghosts refreshed, EOS on all rows, then one pass; ``_owned`` is the integrator's view."""
        t0 = time.perf_counter()
        ps = self.ps
        self.halo.update(ps, GHOST_FIELDS)
        t1 = time.perf_counter()
        self.tait(ps.rho, ps.p, ps.cs)
        g = self.grid
        self.passes[what](ps.x, ps.v, ps.rho, ps.m, ps.p, ps.cs, ps.kind, g.origin, g.shape,
                          g.cell_start, np.asarray(self.const.gravity), ps.a, ps.drhodt, ps.phimax)
        self.report.add_time("halo", t1 - t0)
        self.report.add_time("forces", time.perf_counter() - t1)
        self.report.count(what)

    def reinitialise_density(self) -> None:
        """Shepard or MLS density (eq. 76) over owned and ghost particles, for owned ones."""
        t0 = time.perf_counter()
        ps, g = self.ps, self.grid
        self.halo.update(ps, ("x", "rho"))
        ps.rho[:] = self.reinit(ps.x, ps.rho, ps.m, ps.kind, g.origin, g.shape, g.cell_start,
                                g.size)
        self.report.add_time("forces", time.perf_counter() - t0)

    def compile(self) -> float:
        """Set up the halo and compile the numba passes on the real arrays; returns seconds."""
        t0 = time.perf_counter()
        self.rebuild()
        for what in self.passes:
            self.evaluate(None, what)
        if self.reinit is not None:
            rho = self.ps.rho.copy()
            self.reinitialise_density()
            self.ps.rho[:] = rho
        self.report.reset()
        return time.perf_counter() - t0

    # --- stepping --------------------------------------------------------------------------------
    def step(self) -> None:
        tcase = self.case.time
        dt = tcase.dt or self.comm.allreduce(self._local_dt(), op="min")
        dt = min(dt, tcase.end - self.t) if tcase.end > self.t else dt
        if not dt >= self.min_dt:
            raise RunError(f"time step collapsed: dt = {dt:.3g} s < {self.min_dt:.3g} s at step "
                           f"{self.step_no}, t = {self.t:.6g} s")
        if self.needs_rebuild(dt):
            self.rebuild()
        t0 = time.perf_counter()
        self.integrator.step(self.ps.owned(), dt, self.evaluate)
        self.t += dt
        self.step_no += 1
        self.dt = dt
        if self.reinit is not None and self.step_no % self.case.physics.reinit.every == 0:
            self.reinitialise_density()
        self.report.add_time("integration", time.perf_counter() - t0)
        self.check()

    def _local_dt(self) -> float:
        """This rank's CFL step (its views of the rows die here, before any re-ordering)."""
        own, c = self.ps.owned(), self.const
        return time_step(own, c.h, self.case.time.cfl, c.dim, self.visc_alpha) if own.n else math.inf

    def check(self) -> None:
        """Stop on NaN/inf or a particle outside the domain, naming the particle (all ranks)."""
        own, c = self.ps.owned(), self.const
        problem = ""
        bad = ~np.isfinite(own.rho) | ~np.all(np.isfinite(own.x), axis=1)
        lo, hi = np.asarray(c.domain_min), np.asarray(c.domain_max)
        out = np.any((own.x < lo) | (own.x > hi), axis=1)
        if bad.any():
            i = int(np.argmax(bad))
            problem = (f"non-finite state: particle id {own.id[i]} at x = {own.x[i].tolist()}, "
                       f"rho = {own.rho[i]} at step {self.step_no}, t = {self.t:.6g} s")
        elif out.any():
            i = int(np.argmax(out))
            problem = (f"particle id {own.id[i]} left the domain at x = {own.x[i].tolist()} "
                       f"(domain {lo.tolist()} .. {hi.tolist()}) at step {self.step_no}, "
                       f"t = {self.t:.6g} s")
        problems = [p for p in self.comm.allgather(problem) if p]
        if problems:
            raise RunError(problems[0])

    # --- gauges and output -------------------------------------------------------------------------
    def gauge_values(self) -> dict:
        """Every gauge, from sums (or maxima) over each rank's owned particles."""
        from . import gauges as g
        own, c, out = self.ps.owned(), self.const, {}
        self.tait(own.rho, own.p, own.cs)          # pressure of the current density
        for gauge in self.case.gauges:
            name = gauge["name"]
            if gauge["type"] == "front":
                out[name] = self.comm.allreduce(g.front(own, gauge["axis"]), op="max")
            elif gauge["type"] == "water_level":
                heights = g.level_heights(c.domain_min[-1], c.domain_max[-1], c.dp)
                pts = g.level_points(gauge["position"], heights, c.dim)
                frac = self.comm.allreduce(g.volume_fraction(pts, own, self.kernel, c.h))
                out[name] = g.level_from_fraction(heights, frac)
            else:
                sums = np.concatenate(g.shepard_sums(np.asarray(gauge["position"], float)[None],
                                                     own, "p", self.kernel, c.h))
                num, den = self.comm.allreduce(sums)
                out[name] = float(num / den) if den > 0 else float("nan")
        return out

    def gathered_fields(self) -> dict | None:
        """Owned rows of every rank, concatenated on rank 0 (None elsewhere)."""
        own = self.ps.owned()
        parts = self.comm.gather({k: own.fields[k] for k in ("x", "v", "rho", "p", "m", "id", "kind")})
        if self.comm.rank != 0:
            return None
        return {k: np.concatenate([part[k] for part in parts]) for k in parts[0]}

    def write_snapshot(self, path: Path) -> None:
        own = self.ps.owned()
        self.tait(own.rho, own.p, own.cs)          # output pressure of the current density
        fields = self.gathered_fields()
        c = self.const
        if fields is not None:
            write_snapshot(path, fields, {"time": self.t, "step": self.step_no, "dp": c.dp,
                                          "h": c.h, "dimension": c.dim, "case": self.case.text,
                                          "parsph_version": __version__, "ranks": self.comm.size})
        self.last_snapshot_step = self.step_no

    def run(self) -> dict:
        """Step to time.end, writing snapshots, gauges and summary.json; returns the summary."""
        case = self.case
        root = self.comm.rank == 0
        if root:
            self.output.mkdir(parents=True, exist_ok=True)
        compile_s = self.compile()
        interval = case.output.interval or case.time.end / 20
        gauge_every = case.output.gauge_interval or case.time.end / 1000
        writer = GaugeWriter(self.output, [g["name"] for g in case.gauges]) if root else None
        n_snap, next_snap, next_gauge = 0, 0.0, 0.0
        loop_start = time.perf_counter()
        error = None
        try:
            while True:
                tio = time.perf_counter()
                done = self.t >= case.time.end * (1 - 1e-12) or \
                    bool(case.time.max_steps and self.step_no >= case.time.max_steps)
                if self.t >= next_snap - 1e-12 * interval or \
                        (done and self.last_snapshot_step != self.step_no):
                    self.write_snapshot(snapshot_path(self.output, n_snap))
                    n_snap += 1
                    next_snap = n_snap * interval
                if case.gauges and self.t >= next_gauge - 1e-12:
                    values = self.gauge_values()
                    if root:
                        writer.write(self.t, values)
                    next_gauge = self.t + gauge_every
                self.report.add_time("io", time.perf_counter() - tio)
                if done:
                    break
                self.step()
                self.report.progress(loop_start)
        except RunError as exc:
            error = str(exc)
            self.write_snapshot(self.output / "snap_failed.h5")
        finally:
            if writer:
                writer.close()
        summary = self.report.summary(time.perf_counter() - loop_start, compile_s, n_snap, error)
        if root:
            write_json(self.output / "summary.json", summary)
        self.report.print_summary(summary)
        if error:
            raise RunError(error)
        return summary
