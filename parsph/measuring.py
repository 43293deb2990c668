"""What a run measures while it runs: the case's gauges (on rank 0, from the particles every
rank sends it) and the level in front of actively absorbing pistons: the part of
`parsph.simulation.Simulation` that calls `parsph.gauges`.
"""
from __future__ import annotations

import numpy as np

from . import gauges


class Measuring:
    """Mixed into `Simulation`: reads ``ps``, ``comm``, ``const``, ``kernel``, ``gauges``,
    ``paddle_gauges``, ``report`` and ``t`` of it."""

    def _absorb(self) -> None:
        """Actively absorbing pistons: their correction from the elevation now in front of them."""
        for gauge in self.paddle_gauges:
            level = self._level_at(gauge.position(self.t))
            gauge.absorber.update(self.t, level, gauge.offset)

    def _level_at(self, position) -> float:
        """The water level at a horizontal position (every rank evaluates the same rows)."""
        gauge = {"type": "water_level", "position": position}
        own = self.ps.owned()
        no_pressure = np.zeros(own.n)           # a water-level gauge reads none
        near = gauges.nearby(gauge, own, no_pressure, self.const.support)
        return self._evaluate_gauge(gauge, gauges.merge(self.comm.allgather(near)))

    def _evaluate_gauge(self, gauge: dict, rows: dict) -> float:
        """One gauge from the merged rows that can reach it, with the run's kernel and h."""
        c = self.const
        counts = {}
        value = gauges.evaluate(gauge, rows, self.kernel, c.h, c.dim, c.domain_min[-1],
                                c.domain_max[-1], c.dp, counts)
        self.report.count("mls_fallbacks", counts.get("mls_fallbacks", 0))
        return value

    def gauge_values(self) -> dict | None:
        """Every gauge, evaluated on rank 0 from the particles the ranks send it (None elsewhere)."""
        own, c = self.ps.owned(), self.const
        p = self.owned_pressure()
        nearby = [gauges.body_load(g, own) if g["type"] == "force" else
                  gauges.nearby(g, own, p, c.support) for g in self.gauges]
        parts = self.comm.gather(nearby)
        if self.comm.rank != 0:
            return None
        return {g["name"]: gauges.force_value(sum(part[k] for part in parts), c.dim)
                if g["type"] == "force" else
                self._evaluate_gauge(g, gauges.merge([part[k] for part in parts]))
                for k, g in enumerate(self.gauges)}
