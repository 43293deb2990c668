"""Water at rest in a tank (validation ladder, step 1): p = rho0 g (H - y), nothing moves.

After 20 sqrt(H/g) at rest, with each boundary layout and each integrator: max |v| below 1% of
sqrt(g H), bed pressure within 3% of rho0 g H (interpolated one spacing above the bed and
compared with rho0 g (H - y) there), and no fluid particle below the floor.
"""
import math

import pytest

import parsph
from parsph.io.snapshots import read_snapshot
from parsph.particles import FLUID
from parsph.validation import still_water_metrics

from ..conftest import ROOT

H = 0.5


@pytest.mark.parametrize("integrator", ["predictor_corrector", "verlet"])
@pytest.mark.parametrize("layout", ["lattice", "staggered"])
def test_water_stays_at_rest(tmp_path, layout, integrator):
    dp = 0.02
    y_gauge = dp
    end = 20 * math.sqrt(H / 9.81)
    case = parsph.load_case(ROOT / "cases" / "hydrostatic_2d.yaml", [
        f"particles.dp={dp}", f"time.end={end}", f"time.integrator={integrator}",
        f"physics.boundary.layout={layout}", f"output.interval={end / 4}",
        f"gauges[0].position=[0.5, {y_gauge}]"])
    sim = parsph.Simulation(case, output=tmp_path, quiet=True)
    sim.run()
    m = still_water_metrics(sim, tmp_path / "gauges" / "bed_pressure.csv", y_gauge, H)
    assert m["speed_ratio"] < 0.01, m
    assert m["pressure_error"] < 0.03, m
    assert m["lowest_fluid"] > 0.0, m
    for k in range(5):          # every snapshot: no fluid particle below the floor
        data, _ = read_snapshot(tmp_path / f"snap_{k:05d}.h5")
        assert data["position"][data["kind"] == FLUID, 1].min() > 0.0


@pytest.mark.parametrize("periods", [5, pytest.param(20, marks=pytest.mark.long)])
def test_water_stays_at_rest_3d(tmp_path, periods):
    """The same code path in 3D (cases/hydrostatic_3d.yaml, H = 0.2 m, 2000 fluid particles
    10 deep), for 5 sqrt(H/g) in the suite and the full 20 sqrt(H/g) with --long."""
    depth, dp = 0.2, 0.02
    end = periods * math.sqrt(depth / 9.81)
    case = parsph.load_case(ROOT / "cases" / "hydrostatic_3d.yaml",
                            [f"time.end={end}", f"output.interval={end}"])
    sim = parsph.Simulation(case, output=tmp_path, quiet=True)
    sim.run()
    m = still_water_metrics(sim, tmp_path / "gauges" / "bed_pressure.csv", dp, depth)
    assert m["speed_ratio"] < 0.01, m
    assert m["pressure_error"] < 0.03, m
    assert m["lowest_fluid"] > 0.0, m
