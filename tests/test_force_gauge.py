"""Force gauges (`parsph.gauges`, type ``force``): the fluid's force and moment on a named body
of boundary particles, as the sum of m_b a_b over its particles (a_b: the pair sum of the pass,
the momentum the fluid loses to it).  In still water the load on a vertical end wall is the
hydrostatic thrust rho g H^2 / 2 per unit width and its moment about the wall's foot
rho g H^3 / 6."""
from types import SimpleNamespace

import numpy as np
import pytest

import parsph
from parsph.config import CaseError
from parsph.gauges import body_load, force_value, gauge_columns

H, RHO0, G = 0.5, 1000.0, 9.81

CASE = """
name: end_wall_load
dimension: 2
particles: {dp: 0.02, hdx: 1.3}
physics:
  eos: {gamma: 7.0, c0_coefficient: 10.0}
  viscosity: {type: artificial, alpha: 0.1}
  boundary: {layout: mdbc}
time: {end: 2.0, integrator: predictor_corrector}
output: {interval: 1.0, gauge_interval: 0.02}
geometry:
  - {type: tank, min: [0.0, 0.0], max: [1.0, 0.7]}
  - {type: wall, min: [0.9, 0.0], max: [0.96, 0.7], body: end_wall}
  - {type: fluid_box, min: [0.0, 0.0], max: [0.9, 0.5]}
gauges:
  - {type: force, name: wall_load, body: end_wall, centre: [0.9, 0.0]}
"""


def test_body_load_sums_forces_and_moments_in_2d_and_3d():
    rows = SimpleNamespace(gauge_body=np.array([0, 0, 1, -1]), m=np.array([2.0, 1.0, 5.0, 7.0]),
                           a=np.array([[1.0, 0.0], [0.0, 3.0], [9.0, 9.0], [9.0, 9.0]]),
                           x=np.array([[1.0, 1.0], [2.0, 0.0], [0.0, 0.0], [0.0, 0.0]]))
    total = body_load({"label": 0, "centre": np.array([0.0, 0.0])}, rows)
    fx, fz, moment = force_value(total, 2)
    assert (fx, fz) == (2.0, 3.0)
    assert moment == pytest.approx(1.0 * 0.0 - 1.0 * 2.0 + 2.0 * 3.0)   # sum of rx fz - rz fx
    rows3 = SimpleNamespace(gauge_body=np.array([0]), m=np.array([1.0]),
                            a=np.array([[0.0, 0.0, 2.0]]), x=np.array([[1.0, 0.0, 0.0]]))
    values = force_value(body_load({"label": 0, "centre": np.zeros(3)}, rows3), 3)
    assert values == pytest.approx((0.0, 0.0, 2.0, 0.0, -2.0, 0.0))    # r x F = (0, -2, 0)


def test_force_gauge_columns():
    assert gauge_columns([{"type": "force", "name": "F"}, {"type": "front", "name": "x"}], 2) == \
        {"F": ["fx", "fz", "moment"]}


def test_hydrostatic_thrust_on_an_end_wall(tmp_path):
    path = tmp_path / "case.yaml"
    path.write_text(CASE)
    sim = parsph.Simulation(parsph.load_case(path), output=tmp_path / "run", quiet=True)
    sim.run()
    lines = (tmp_path / "run" / "gauges" / "wall_load.csv").read_text().splitlines()
    assert lines[0] == "time,fx,fz,moment"
    t, fx, _, moment = np.loadtxt(lines[1:], delimiter=",").T
    late = t > 1.0
    assert fx[late].mean() == pytest.approx(RHO0 * G * H ** 2 / 2, rel=0.02)
    assert moment[late].mean() == pytest.approx(-RHO0 * G * H ** 3 / 6, rel=0.02)


@pytest.mark.parametrize("change, message", [
    ("gauges[0].body=pier", r"gauges\[0\].body = 'pier': no geometry item has this body"),
    ("physics.boundary.layout=monaghan_kos", r"massless wall particles"),
])
def test_force_gauge_errors(tmp_path, change, message):
    path = tmp_path / "case.yaml"
    path.write_text(CASE)
    with pytest.raises(CaseError, match=message):
        parsph.load_case(path, [change])
