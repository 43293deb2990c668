"""Run outputs from Python: HDF5 snapshots, gauge CSVs, summary.json, and a run that goes wrong."""
import json
import math

import numpy as np
import pytest
import yaml

import parsph
from parsph.io.snapshots import FIELDS, read_snapshot, snapshot_path
from parsph.io.tables import read_gauge
from parsph.particles import BOUNDARY, FLUID

DP, H_WATER, G, RHO0 = 0.02, 0.2, 9.81, 1000.0
STEPS = 5
P_AT = (0.2, 0.05)          # pressure gauge: mid-tank, 2.5 dp above the bed (full kernel support)

CASE = {
    "name": "tiny_still_water",
    "dimension": 2,
    "particles": {"dp": DP},
    "time": {"end": 1.0, "max_steps": STEPS},
    "output": {"interval": 1e-9, "gauge_interval": 1e-9},   # snapshot and gauges every step
    "geometry": [{"type": "tank", "min": [0.0, 0.0], "max": [0.4, 0.3]},
                 {"type": "fluid_box", "min": [0.0, 0.0], "max": [0.4, H_WATER]}],
    "gauges": [{"type": "pressure", "name": "p_bed", "position": list(P_AT)},
               {"type": "pressure", "name": "p_bed_mls", "position": list(P_AT), "method": "mls"},
               {"type": "pressure", "name": "p_bed_rbf", "position": list(P_AT), "method": "rbf"},
               {"type": "water_level", "name": "level", "position": [0.2]},
               {"type": "front", "name": "front"}],
}


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("still_water")
    sim = parsph.Simulation(parsph.load_case(CASE), output=out, quiet=True)
    summary = sim.run()
    return sim, summary, out


def test_summary(run):
    sim, summary, out = run
    on_disk = json.loads((out / "summary.json").read_text())
    assert on_disk == json.loads(json.dumps(summary))
    assert summary["n_steps"] == STEPS == sim.step_no
    assert summary["n_fluid"] == 20 * 10 and summary["n_boundary"] == sim.ps.count(BOUNDARY) > 0
    assert summary["snapshots"] == STEPS + 1
    assert summary["error"] is None
    assert summary["end_time"] == pytest.approx(sim.t)


def test_snapshot_files_and_no_tmp(run):
    sim, summary, out = run
    snaps = sorted(out.glob("snap_*.h5"))
    assert [p.name for p in snaps] == [snapshot_path(out, i).name for i in range(STEPS + 1)]
    assert not list(out.rglob("*.tmp"))
    assert not (out / "snap_failed.h5").exists()


def test_snapshot_layout(run):
    sim, summary, out = run
    n, dim = sim.ps.n, 2
    for i in range(STEPS + 1):
        data, attrs = read_snapshot(snapshot_path(out, i))
        assert set(data) == set(FIELDS) == {"position", "velocity", "density", "pressure", "mass",
                                            "id", "kind"}
        assert data["position"].shape == data["velocity"].shape == (n, dim)
        for name in ("density", "pressure", "mass", "id", "kind"):
            assert data[name].shape == (n,), name
        assert data["kind"].dtype == np.int8 and np.issubdtype(data["id"].dtype, np.integer)
        np.testing.assert_array_equal(data["id"], np.arange(n))      # rows sorted by id
        assert set(np.unique(data["kind"])) == {FLUID, BOUNDARY}
        assert {"time", "step", "dp", "h", "dimension", "case", "parsph_version"} <= set(attrs)
        assert attrs["step"] == i
        assert attrs["dp"] == DP and attrs["h"] == pytest.approx(1.3 * DP) and attrs["dimension"] == 2
        assert attrs["parsph_version"] == parsph.__version__
        # the case text reloads to the same case
        again = parsph.load_case(yaml.safe_load(attrs["case"]))
        assert again.to_dict() == sim.case.to_dict()
    times = [read_snapshot(snapshot_path(out, i))[1]["time"] for i in range(STEPS + 1)]
    assert times[0] == 0.0 and np.all(np.diff(times) > 0)


def test_final_snapshot_equals_memory(run):
    sim, summary, out = run
    data, attrs = read_snapshot(snapshot_path(out, STEPS))
    assert attrs["step"] == sim.step_no and attrs["time"] == sim.t
    for out_name, field in FIELDS.items():
        if field != "p":
            np.testing.assert_array_equal(data[out_name], sim.ps.sorted_by_id(field), err_msg=out_name)
    # pressure is written for the density at the snapshot time: Tait, eq. 85, B = c0^2 rho0/7
    b = sim.const.c0**2 * RHO0 / 7.0
    np.testing.assert_allclose(data["pressure"], b * ((sim.ps.sorted_by_id("rho") / RHO0)**7 - 1),
                               rtol=1e-12, atol=1e-9 * b)
    assert np.all(np.isfinite(data["position"])) and np.all(np.isfinite(data["density"]))
    # boundary particles stay put, and the water barely moves in 5 steps
    first, _ = read_snapshot(snapshot_path(out, 0))
    bnd = first["kind"] == BOUNDARY
    np.testing.assert_array_equal(first["position"][bnd], data["position"][bnd])
    assert np.abs(data["position"] - first["position"]).max() < 0.1 * DP
    np.testing.assert_allclose(first["mass"], RHO0 * DP**2)


def test_gauge_files(run):
    sim, summary, out = run
    for name in ("p_bed", "p_bed_mls", "p_bed_rbf", "level", "front"):
        path = out / "gauges" / f"{name}.csv"
        assert path.read_text().splitlines()[0] == f"time,{name}"
        t, v = read_gauge(path)
        assert len(t) == STEPS + 1 and t[0] == 0.0 and np.all(np.diff(t) > 0)
        assert np.all(np.isfinite(v)), name


def test_water_level_of_still_water(run):
    sim, summary, out = run
    _, level = read_gauge(out / "gauges" / "level.csv")
    assert np.all(np.abs(np.asarray(level) - H_WATER) <= DP)


@pytest.mark.parametrize("name", ["p_bed", "p_bed_mls", "p_bed_rbf"])
def test_pressure_of_still_water_at_step_0(run, name):
    """Every interpolation method gives the hydrostatic pressure rho0 g (H - y) within 5%."""
    sim, summary, out = run
    _, p = read_gauge(out / "gauges" / f"{name}.csv")
    expected = RHO0 * G * (H_WATER - P_AT[1])
    assert p[0] == pytest.approx(expected, rel=0.05)
    assert p[-1] == pytest.approx(expected, rel=0.05)


def test_gauge_methods_differ(run):
    """The three methods are really used: their values differ (by interpolation error only)."""
    sim, summary, out = run
    values = [read_gauge(out / "gauges" / f"{name}.csv")[1][0]
              for name in ("p_bed", "p_bed_mls", "p_bed_rbf")]
    assert len({round(v, 6) for v in values}) == 3, values


def test_run_that_blows_up_raises_and_keeps_snapshots(tmp_path, run):
    sim, _, _ = run
    stable = sim.case.time.cfl * sim.const.h / sim.const.c0
    dt = 50 * stable
    case = parsph.load_case(CASE, [f"time.dt={dt}", "time.max_steps=200", f"output.interval={dt}"])
    out = tmp_path / "blow_up"
    bad = parsph.Simulation(case, output=out, quiet=True)
    with pytest.raises(parsph.RunError) as info:
        bad.run()
    message = str(info.value)
    assert "\n" not in message and f"at step {bad.step_no}" in message
    assert 1 <= bad.step_no < 200
    summary = json.loads((out / "summary.json").read_text())
    assert summary["error"] == message and summary["n_steps"] == bad.step_no
    snaps = sorted(out.glob("snap_0*.h5"))
    assert len(snaps) >= 1
    for i, path in enumerate(snaps):
        data, attrs = read_snapshot(path)
        assert attrs["step"] == i < bad.step_no
        assert attrs["time"] == pytest.approx(i * dt)
        assert np.all(np.isfinite(data["position"]))
    failed, attrs = read_snapshot(out / "snap_failed.h5")
    assert attrs["step"] == bad.step_no
    np.testing.assert_array_equal(failed["position"], bad.ps.sorted_by_id("x"))
    t, _ = read_gauge(out / "gauges" / "p_bed.csv")        # gauge files are closed and readable
    assert len(t) == bad.step_no and math.isclose(t[0], 0.0)
    assert not list(out.rglob("*.tmp"))


def test_progress_plain_lines_off_a_terminal(tmp_path, capsys, monkeypatch):
    """Off a terminal (CI, batch): plain lines with simulated time, steps/s, particle-steps/s."""
    import re

    from parsph import run_report
    monkeypatch.setattr(run_report, "LOG_EVERY", 0.0)
    parsph.Simulation(parsph.load_case(CASE, ["time.max_steps=3"]), output=tmp_path).run()
    out = capsys.readouterr().out
    assert re.search(r"\[parsph\] t = \S+/1 s  step \d+  dt = \S+ s  [\d.]+ steps/s  \S+ "
                     r"particle-steps/s  ETA \d+ s", out), out


def test_progress_bar_on_a_terminal(tmp_path, capsys, monkeypatch):
    import sys
    monkeypatch.setattr(sys.stderr, "isatty", lambda: True)
    parsph.Simulation(parsph.load_case(CASE, ["time.max_steps=3"]), output=tmp_path).run()
    err = capsys.readouterr().err
    assert "[parsph]" in err and "t = " in err and "/1 s" in err and "%|" in err, err
