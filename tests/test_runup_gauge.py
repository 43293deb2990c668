"""Runup gauges (`parsph.gauges`, type ``runup``): the highest elevation the water reaches on a
slope, from the fluid particles within a band above the bed (a splash higher up does not
count).  In still water it is the shoreline, the still-water level, within dp."""
import numpy as np
import pytest

import parsph
from parsph.config import CaseError
from parsph.gauges import evaluate, merge, nearby, on_slopes
from parsph.kernels import get_kernel

DP = 0.02
SLOPE = {"type": "slope", "start": [0.4, 0.0], "end": [1.0, 0.3]}        # 1:2
CASE = f"""
name: still_beach
dimension: 2
particles: {{dp: {DP}, hdx: 1.3}}
physics:
  eos: {{gamma: 7.0, c0_coefficient: 10.0}}
  viscosity: {{type: artificial, alpha: 0.1}}
time: {{end: 0.3}}
output: {{interval: 0.3, gauge_interval: 0.01}}
geometry:
  - {{type: tank, min: [0.0, 0.0], max: [1.0, 0.5]}}
  - {{type: slope, start: [0.4, 0.0], end: [1.0, 0.3]}}
  - {{type: fluid_box, min: [0.0, 0.0], max: [1.0, 0.15]}}
gauges:
  - {{type: runup, name: runup, slope: 1}}
"""


class Rows:
    def __init__(self, x):
        self.x = np.asarray(x, float)
        n = len(self.x)
        self.kind, self.id = np.zeros(n, np.int8), np.arange(n)
        self.m, self.rho = np.ones(n), np.ones(n)


def test_the_highest_particle_on_the_bed_not_a_splash():
    gauge = on_slopes([{"type": "runup", "name": "r", "slope": 0}], [SLOPE], DP)[0]
    along = np.array([0.2, 0.3, 0.4])                 # on the bed 1:2: z = (x - 0.4) / 2
    on_bed = np.column_stack([0.4 + along, along / 2 + 0.01])        # 0.45 dp above (vertical)
    splash = [[0.95, 0.5]]                                            # far above the bed
    beyond = [[1.2, 0.45]]                                            # past the slope's end
    rows = Rows(np.concatenate([on_bed, splash, beyond]))
    near = merge([nearby(gauge, rows, np.zeros(len(rows.x)), 0.05)])
    value = evaluate(gauge, near, get_kernel("cubic"), 1.3 * DP, 2, 0.0, 1.0, DP)
    assert value == pytest.approx(0.21)
    dry = merge([nearby(gauge, Rows(splash), np.zeros(1), 0.05)])
    assert np.isnan(evaluate(gauge, dry, get_kernel("cubic"), 1.3 * DP, 2, 0.0, 1.0, DP))


def test_still_water_runs_up_to_its_level(tmp_path):
    path = tmp_path / "case.yaml"
    path.write_text(CASE)
    parsph.Simulation(parsph.load_case(path), output=tmp_path / "run", quiet=True).run()
    t, z = np.loadtxt(tmp_path / "run" / "gauges" / "runup.csv", delimiter=",", skiprows=1).T
    assert np.all(np.abs(z - 0.15) < DP), (z.min(), z.max())


def test_runup_gauge_needs_a_slope(tmp_path):
    path = tmp_path / "case.yaml"
    path.write_text(CASE)
    with pytest.raises(CaseError, match=r"gauges\[0\].slope = 0: geometry\[0\] is not a slope"):
        parsph.load_case(path, ["gauges[0].slope=0"])
