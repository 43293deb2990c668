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


def assert_stays_at_rest(case, out, y_gauge, depth):
    """Run the case; spurious speed < 1% of sqrt(g H), bed pressure within 3% of
    rho0 g (H - y), and no fluid particle below the floor at the end or in any snapshot."""
    sim = parsph.Simulation(case, output=out, quiet=True)
    sim.run()
    m = still_water_metrics(sim, out / "gauges" / "bed_pressure.csv", y_gauge, depth)
    assert m["speed_ratio"] < 0.01, m
    assert m["pressure_error"] < 0.03, m
    assert m["lowest_fluid"] > 0.0, m
    snapshots = sorted(out.glob("snap_0*.h5"))
    assert len(snapshots) >= 2
    for path in snapshots:
        data, _ = read_snapshot(path)
        assert data["position"][data["kind"] == FLUID, -1].min() > 0.0, path.name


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
    assert_stays_at_rest(case, tmp_path, y_gauge, H)


@pytest.mark.parametrize("periods", [5, pytest.param(20, marks=pytest.mark.long)])
def test_water_stays_at_rest_3d(tmp_path, periods):
    """The same code path in 3D (cases/hydrostatic_3d.yaml, H = 0.2 m, 2000 fluid particles
    10 deep), for 5 sqrt(H/g) in the suite and the full 20 sqrt(H/g) with --long."""
    depth, dp = 0.2, 0.02
    end = periods * math.sqrt(depth / 9.81)
    case = parsph.load_case(ROOT / "cases" / "hydrostatic_3d.yaml",
                            [f"time.end={end}", f"output.interval={end}"])
    assert_stays_at_rest(case, tmp_path, dp, depth)
