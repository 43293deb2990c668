"""Pressure on walls (issue: wall pressure you can trust): gauges on a wall read the pressure the
fluid exerts there, with every boundary layout; mDBC makes that pressure the fluid's.

Still water (tools/wall_pressure.py, the 1 m x 0.5 m tank at dp = 0.02, 5 sqrt(H/g)): the wall
gauges up the side wall and along the bed within 2% of rho0 g H of rho0 g (H - y).  Buchner's
dam break (tools/dam_break_pressure.py, H/30 to T = 4.5): the far-wall gauges read the same
whether given on the wall or half a dp inside it; mDBC's first impact at 0.2H (p reaching
0.3 rho g H) within 5% of Buchner's T = 2.59 (2.68 measured; 2.64 at H/60); during the run-up
(T = 3-4.5) mDBC's gauge at
0.2H is within 20% of Buchner's measured mean (-14.5% measured; -7.6% at H/60), and fluid
gauges 1 and 3 dp off the wall agree with it within 35% at this size (25% and 32% measured; 5%
and 14% at H/60), where DBC's wall pressure is less than half the measurement and its fluid
gauges almost triple from 1 dp to 3 dp off the wall (the user's report).
"""
import sys

import pytest

from ..conftest import ROOT

sys.path.insert(0, str(ROOT / "tools"))
import dam_break_pressure  # noqa: E402
import wall_pressure  # noqa: E402

MONAGHAN_KOS_LIFTS = pytest.mark.xfail(strict=True, reason=(
    "Monaghan-Kos walls do not keep the tank at rest (README, Validation): the water lifts off "
    "and sloshes, the wall pressure is 15-40% off"))


@pytest.mark.parametrize("layout", ["lattice", "staggered", "mdbc",
                                    pytest.param("monaghan_kos", marks=MONAGHAN_KOS_LIFTS)])
def test_wall_gauges_read_the_hydrostatic_pressure(tmp_path, layout):
    result = wall_pressure.run(layout, 0.02, 5.0, tmp_path)
    assert wall_pressure.profile_error(result["means"]) < 0.02, \
        wall_pressure.profile_errors(result["means"])


@pytest.fixture(scope="module")
def dam_breaks(tmp_path_factory):
    out = tmp_path_factory.mktemp("dam_break_wall")
    for layout in ("lattice", "mdbc"):
        dam_break_pressure.run(layout, 30, out, end_t=4.5)
    return {layout: dam_break_pressure.figures(out / layout) for layout in ("lattice", "mdbc")}


@pytest.mark.parametrize("layout", ["lattice", "mdbc"])
def test_a_wall_gauge_does_not_depend_on_a_sub_dp_offset(dam_breaks, layout):
    for height, row in dam_breaks[layout].items():
        assert row["on_in_gap"] < 0.05, (height, row)


def test_mdbc_wall_pressure_matches_buchner_and_the_fluid_near_the_wall(dam_breaks):
    t, p = dam_break_pressure.buchner()
    measured = dam_break_pressure.window_mean(t, p)
    mdbc = dam_breaks["mdbc"]["0_2H"]
    assert mdbc["impact"] == pytest.approx(dam_break_pressure.impact_time(t, p), rel=0.05)
    assert mdbc["mean_on"] == pytest.approx(measured, rel=0.2)
    for offset in ("1", "3"):
        assert mdbc[f"mean_fluid{offset}dp"] == pytest.approx(mdbc["mean_on"], rel=0.35)


def test_dbc_wall_pressure_depends_on_the_distance_from_the_wall(dam_breaks):
    t, p = dam_break_pressure.buchner()
    dbc = dam_breaks["lattice"]["0_2H"]
    assert dbc["mean_on"] < 0.5 * dam_break_pressure.window_mean(t, p)
    assert dbc["mean_fluid3dp"] > 2.0 * dbc["mean_fluid1dp"]
