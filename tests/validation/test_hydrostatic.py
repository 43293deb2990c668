"""Water at rest in a tank (validation ladder, step 1): p = rho0 g (H - y), nothing moves.

After 20 sqrt(H/g) at rest, with each boundary layout and each integrator: max |v| below 1% of
sqrt(g H), bed pressure within 3% of rho0 g H (interpolated one spacing above the bed and
compared with rho0 g (H - y) there), and no fluid particle below the floor.
"""
import math

import numpy as np
import pytest

import parsph
from parsph.io.snapshots import read_snapshot
from parsph.io.tables import read_gauge
from parsph.particles import FLUID

from ..conftest import ROOT

H, G, RHO0 = 0.5, 9.81, 1000.0


@pytest.mark.parametrize("integrator", ["predictor_corrector", "verlet"])
@pytest.mark.parametrize("layout", ["lattice", "staggered"])
def test_water_stays_at_rest(tmp_path, layout, integrator):
    dp = 0.02
    y_gauge = dp
    end = 20 * math.sqrt(H / G)
    case = parsph.load_case(ROOT / "cases" / "hydrostatic_2d.yaml", [
        f"particles.dp={dp}", f"time.end={end}", f"time.integrator={integrator}",
        f"physics.boundary.layout={layout}", f"output.interval={end / 4}",
        f"gauges[0].position=[0.5, {y_gauge}]"])
    sim = parsph.Simulation(case, output=tmp_path, quiet=True)
    sim.run()
    fluid = sim.ps.kind == FLUID
    speed = np.linalg.norm(sim.ps.v[fluid], axis=1)
    assert speed.max() < 0.01 * math.sqrt(G * H), f"max |v| = {speed.max():.3g} m/s"
    assert sim.ps.x[fluid, 1].min() > 0.0
    t, p = read_gauge(tmp_path / "gauges" / "bed_pressure.csv")
    expected = RHO0 * G * (H - y_gauge)
    late = np.asarray(p)[np.asarray(t) > 0.5 * end]
    assert np.all(np.abs(late / expected - 1) < 0.03), f"bed pressure {late.min():.0f}..{late.max():.0f} vs {expected:.0f} Pa"
    # every snapshot: no fluid particle below the floor
    for k in range(5):
        data, _ = read_snapshot(tmp_path / f"snap_{k:05d}.h5")
        assert data["position"][data["kind"] == FLUID, 1].min() > 0.0
