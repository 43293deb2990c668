"""Effects across slabs: 2 ranks reproduce the serial dam break (see test_ranks_match_serial for
the tolerances), with the particles migrating.

- Density diffusion and laminar viscosity read only x, v, rho, m and kind of neighbour rows,
  which ghost rows carry (x, v, rho refreshed before every pass).
- SPS turbulence and the kernel-gradient correction need the fused pre-pass's outputs (the
  stress tau / rho^2 of eq. 125 and the matrix L) on the ghost rows, refreshed after the
  pre-pass (without that refresh the 2-rank run blows up within 10 steps, measured).  C_s = 1
  (the reference's 0.12 makes the stress ~70 times weaker), so that a subtler ghost error would
  show above round-off too.
- Monaghan & Kos's repulsive walls: the wall particles' normals travel with their ghost copies
  and with migration, so a fluid particle next to a slab edge feels the same walls.

The falling column crosses a horizontal slab edge (`parallel.axis=1`), balanced by particle
cost once and then left alone (`parallel.imbalance=1e9`), and particles migrate at every step
(`neighbours.skin=0`: a re-sort, so a migration, each step): 20 in the first 400 steps,
measured.  With the defaults no rebuild fell in those steps and only a rebalance, which depends
on measured times, moved particles, so one CI run saw none.
"""
import numpy as np
import pytest

from ..conftest import ROOT
from .conftest import mpirun, serial
from .test_ranks_match_serial import assert_same, final_state

pytestmark = pytest.mark.mpi

EFFECTS = {
    "diffusion and laminar viscosity": (400, ["physics.density_diffusion.type=fourtakas",
                                              "physics.laminar_viscosity.type=morris",
                                              "physics.laminar_viscosity.nu=1e-4"]),
    "pre-pass: SPS and kernel correction": (400, ["physics.sps.type=smagorinsky", "physics.sps.cs=1.0",
                                                  "physics.kernel_correction.type=bonet_lok"]),
    "Monaghan-Kos walls": (800, ["physics.boundary.layout=monaghan_kos"]),
}


@pytest.mark.parametrize("name", list(EFFECTS))
def test_two_ranks_reproduce_serial(tmp_path, name):
    steps, sets = EFFECTS[name]
    case = [ROOT / "cases" / "dam_break_2d.yaml", "-q"] + [a for s in [
        "particles.dp=0.0028575", f"time.max_steps={steps}", "output.interval=1",
        "neighbours.skin=0", "parallel.axis=1", "parallel.imbalance=1e9", *sets]
        for a in ("--set", s)]
    serial(["-m", "parsph", *case, "-o", tmp_path / "one"])
    mpirun(2, ["-m", "parsph", *case, "-o", tmp_path / "two"])
    one, a1, _ = final_state(tmp_path / "one")
    two, a2, summary = final_state(tmp_path / "two")
    assert summary["ranks"] == 2 and a1["step"] == a2["step"] == steps
    assert summary["migrated"] >= 1, "no particle changed rank: migration untested"
    assert_same(one, two, np.ptp(one["position"], axis=0).max())
