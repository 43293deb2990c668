"""The run loop: neighbour sort, force evaluation, time step, integration, output, checks.

This is the only place that calls both the physics and `parsph.io`.  One `Simulation` drives one
case; ``Simulation(case).run()`` is the whole run, ``.step()`` advances one step from Python.
"""
from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np

from . import __version__, gauges as gauge_fns
from .integrators import INTEGRATORS
from .io.snapshots import snapshot_path, write_snapshot
from .io.tables import GaugeWriter, write_json
from .kernels import get_kernel
from .neighbours import build_grid, max_displacement
from .particles import BOUNDARY, FLUID
from .physics.eos import build_tait
from .physics.forces import build_force_pass
from .physics.reinit import build_reinit
from .physics.timestep import time_step
from .setup import build_particles


class RunError(RuntimeError):
    """The run went wrong (NaN, a particle out of the domain, dt collapse): a one-line diagnosis."""


class Simulation:
    """A case, its particles and compiled passes; ``run()`` steps to ``time.end``."""

    def __init__(self, case, output: str | Path | None = None, quiet: bool = False):
        self.case = case
        self.ps, self.const = build_particles(case)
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
        self.integrator.prepare(self.ps)
        self.gravity = np.asarray(c.gravity)
        self.output = Path(output or case.output.directory or Path("runs") / case.name)
        self.quiet = quiet
        self.t = 0.0
        self.step_no = 0
        self.dt = math.nan
        self.grid = None
        skin = case.neighbours.skin * c.support
        self.cell_size = c.support + skin
        self.half_skin = 0.5 * skin
        self.ps.add("x_sorted", self.ps.x.copy())
        self.sorts = 0
        self.last_snapshot_step = -1
        self.timers = {"neighbours": 0.0, "forces": 0.0, "integration": 0.0, "io": 0.0}
        self.min_dt = 1e-6 * c.h / c.c0     # dt below this is a collapse
        self.pass_count = dict.fromkeys(self.passes, 0)

    # --- one force evaluation ------------------------------------------------------------------
    def sort(self) -> None:
        """Re-sort the particles into cells at their current positions."""
        ps = self.ps
        order, self.grid = build_grid(ps.x, self.cell_size)
        ps.permute(order)
        ps.x_sorted[:] = ps.x
        self.sorts += 1

    def evaluate(self, ps, what: str = "all") -> None:
        t0 = time.perf_counter()
        if self.grid is None or max_displacement(ps.x, ps.x_sorted) > self.half_skin:
            self.sort()
        t1 = time.perf_counter()
        self.tait(ps.rho, ps.p, ps.cs)
        g = self.grid
        self.passes[what](ps.x, ps.v, ps.rho, ps.m, ps.p, ps.cs, ps.kind, g.origin, g.shape,
                        g.cell_start, self.gravity, ps.a, ps.drhodt, ps.phimax)
        t2 = time.perf_counter()
        self.timers["neighbours"] += t1 - t0
        self.timers["forces"] += t2 - t1
        self.pass_count[what] += 1

    def reinitialise_density(self) -> None:
        """Shepard or MLS density (eq. 76) over the current positions."""
        t0 = time.perf_counter()
        ps = self.ps
        self.sort()
        g = self.grid
        ps.rho[:] = self.reinit(ps.x, ps.rho, ps.m, ps.kind, g.origin, g.shape, g.cell_start,
                                   g.size, ps.n)
        self.timers["forces"] += time.perf_counter() - t0

    def compile(self) -> float:
        """Compile the numba passes on the real arrays (one evaluation); returns seconds."""
        t0 = time.perf_counter()
        for what in self.passes:
            self.evaluate(self.ps, what)
        if self.reinit is not None:
            rho = self.ps.rho.copy()
            self.reinitialise_density()
            self.ps.rho[:] = rho
        self.pass_count = dict.fromkeys(self.passes, 0)
        self.sorts = 0
        for k in self.timers:
            self.timers[k] = 0.0
        return time.perf_counter() - t0

    # --- stepping --------------------------------------------------------------------------------
    def step(self) -> None:
        c = self.const
        dt = self.case.time.dt or time_step(self.ps, c.h, self.case.time.cfl, c.dim, self.visc_alpha)
        dt = min(dt, self.case.time.end - self.t) if self.case.time.end > self.t else dt
        if not dt >= self.min_dt:
            raise RunError(f"time step collapsed: dt = {dt:.3g} s < {self.min_dt:.3g} s at step "
                           f"{self.step_no}, t = {self.t:.6g} s")
        t0 = time.perf_counter()
        self.integrator.step(self.ps, dt, self.evaluate)
        self.t += dt
        self.step_no += 1
        self.dt = dt
        every = self.case.physics.reinit.every
        if self.reinit is not None and self.step_no % every == 0:
            self.reinitialise_density()
        spent = time.perf_counter() - t0
        self.timers["integration"] += spent - 0.0
        self.check()

    def check(self) -> None:
        """Stop on NaN/inf or a fluid particle outside the domain, naming the particle."""
        ps, c = self.ps, self.const
        bad = ~np.isfinite(ps.rho) | ~np.all(np.isfinite(ps.x), axis=1)
        if bad.any():
            i = int(np.argmax(bad))
            raise RunError(f"non-finite state: particle id {ps.id[i]} at x = {ps.x[i].tolist()}, "
                           f"rho = {ps.rho[i]} at step {self.step_no}, t = {self.t:.6g} s")
        lo, hi = np.asarray(c.domain_min), np.asarray(c.domain_max)
        out = np.any((ps.x < lo) | (ps.x > hi), axis=1)
        if out.any():
            i = int(np.argmax(out))
            raise RunError(f"particle id {ps.id[i]} left the domain at x = {ps.x[i].tolist()} "
                           f"(domain {lo.tolist()} .. {hi.tolist()}) at step {self.step_no}, "
                           f"t = {self.t:.6g} s")

    # --- gauges and output -------------------------------------------------------------------------
    def gauge_values(self) -> dict:
        ps, c, out = self.ps, self.const, {}
        for g in self.case.gauges:
            if g["type"] == "front":
                out[g["name"]] = gauge_fns.front(ps, g["axis"])
            elif g["type"] == "water_level":
                out[g["name"]] = gauge_fns.water_level(ps, g["position"], self.kernel, c.h, c.dp,
                                                       c.domain_min[-1], c.domain_max[-1])
            else:
                out[g["name"]] = gauge_fns.pressure(ps, g["position"], self.kernel, c.h)
        return out

    def write_snapshot(self, path: Path) -> None:
        c = self.const
        write_snapshot(path, self.ps, {"time": self.t, "step": self.step_no, "dp": c.dp, "h": c.h,
                                       "dimension": c.dim, "case": self.case.text,
                                       "parsph_version": __version__})
        self.last_snapshot_step = self.step_no

    def run(self) -> dict:
        """Step to time.end, writing snapshots, gauges and summary.json; returns the summary."""
        case, ps = self.case, self.ps
        self.output.mkdir(parents=True, exist_ok=True)
        compile_s = self.compile()
        interval = case.output.interval or case.time.end / 20
        gauge_every = case.output.gauge_interval or case.time.end / 1000
        writer = GaugeWriter(self.output, [g["name"] for g in case.gauges])
        n_snap, next_snap, next_gauge = 0, 0.0, 0.0
        log_every, last_log = 5.0, time.perf_counter()
        loop_start = time.perf_counter()
        error = None
        try:
            while True:
                tio = time.perf_counter()
                done = self.t >= case.time.end * (1 - 1e-12) or \
                    bool(case.time.max_steps and self.step_no >= case.time.max_steps)
                snap_due = self.t >= next_snap - 1e-12 * interval
                if snap_due or done or (case.gauges and self.t >= next_gauge - 1e-12):
                    self.tait(ps.rho, ps.p, ps.cs)      # output pressure of the current density
                if snap_due or (done and self.last_snapshot_step != self.step_no):
                    self.write_snapshot(snapshot_path(self.output, n_snap))
                    n_snap += 1
                    next_snap = n_snap * interval
                if case.gauges and self.t >= next_gauge - 1e-12:
                    writer.write(self.t, self.gauge_values())
                    next_gauge = self.t + gauge_every
                self.timers["io"] += time.perf_counter() - tio
                if done:
                    break
                self.step()
                if not self.quiet and time.perf_counter() - last_log > log_every:
                    last_log = time.perf_counter()
                    self._log(loop_start)
        except RunError as exc:
            error = str(exc)
            tio = time.perf_counter()
            self.tait(ps.rho, ps.p, ps.cs)
            self.write_snapshot(self.output / "snap_failed.h5")
            self.timers["io"] += time.perf_counter() - tio
        finally:
            writer.close()
        loop_s = time.perf_counter() - loop_start
        summary = self._summary(loop_s, compile_s, n_snap, error)
        write_json(self.output / "summary.json", summary)
        if not self.quiet:
            self._print_summary(summary)
        if error:
            raise RunError(error)
        return summary

    def _log(self, loop_start):
        elapsed = time.perf_counter() - loop_start
        rate = self.step_no / elapsed if elapsed > 0 else 0.0
        end = self.case.time.end
        eta = (end - self.t) / (self.t / elapsed) if self.t > 0 else math.inf
        print(f"[parsph] t = {self.t:.4g}/{end:.4g} s  step {self.step_no}  dt = {self.dt:.3g} s  "
              f"{rate:.1f} steps/s  {rate * self.ps.n:.3g} particle-steps/s  ETA {eta:.0f} s",
              flush=True)

    def _summary(self, loop_s, compile_s, n_snap, error) -> dict:
        ps, c = self.ps, self.const
        steps = self.step_no
        forces = self.pass_count.get("all", 0) + self.pass_count.get("forces", 0)
        integration = self.timers["integration"] - self.timers["neighbours"] - self.timers["forces"]
        split = dict(self.timers, integration=max(integration, 0.0))
        return {"case": self.case.name, "n_fluid": ps.count(FLUID), "n_boundary": ps.count(BOUNDARY),
                "n_steps": steps, "end_time": self.t, "loop_seconds": loop_s,
                "compile_seconds": compile_s,
                "particle_steps_per_second": ps.n * steps / loop_s if loop_s > 0 else 0.0,
                "force_evaluations_per_step": forces / steps if steps else 0.0,
                "passes_per_step": {k: v / steps for k, v in self.pass_count.items()} if steps else {},
                "sorts_per_step": self.sorts / steps if steps else 0.0,
                "time_split_seconds": split, "snapshots": n_snap, "h": c.h, "c0": c.c0,
                "output": str(self.output), "error": error}

    @staticmethod
    def _print_summary(s):
        print(f"[parsph] {s['case']}: {s['n_fluid']} fluid + {s['n_boundary']} boundary particles, "
              f"{s['n_steps']} steps to t = {s['end_time']:.4g} s in {s['loop_seconds']:.1f} s "
              f"(+{s['compile_seconds']:.1f} s compile), {s['particle_steps_per_second']:.3g} "
              f"particle-steps/s", file=sys.stdout)
        print(f"[parsph] output: {s['output']}", file=sys.stdout)
