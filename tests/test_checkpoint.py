"""Checkpoint/restart, stop signals, the XDMF index, export and info, on one rank.

The reference is an uninterrupted run of a coarse dam break (a/10: every step is cheap, the
flow is violent); a restart from each of its checkpoints must reproduce it bit for bit: every
later snapshot, every gauge row.
"""
import os
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import h5py
import meshio
import numpy as np
import pytest

import parsph
from parsph.cli import EXIT_CASE_ERROR, EXIT_INTERRUPTED, EXIT_RUN_ERROR, main
from parsph.io.checkpoint import checkpoint_files, read_checkpoint
from parsph.io.snapshots import read_snapshot, snapshot_files
from parsph.io.xdmf import XDMF_NAME

from .conftest import ROOT

CASE = ROOT / "cases" / "dam_break_2d.yaml"
SETTINGS = ["particles.dp=0.005715", "time.end=0.06", "output.interval=0.005",
            "output.gauge_interval=0.001", "output.checkpoint_interval=0.02",
            "output.checkpoints_kept=3",
            "geometry[0].body=tank",
            "gauges=[{type: front, name: front}, {type: pressure, name: p_wall, "
            "position: [0.003, 0.01]}, {type: water_level, name: level, position: [0.03]}, "
            "{type: force, name: load, body: tank}]"]


def run(out, settings=SETTINGS, restart=None):
    sim = parsph.Simulation(parsph.load_case(CASE, settings), output=out, quiet=True)
    return sim, sim.run(restart=restart)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    out = tmp_path_factory.mktemp("uninterrupted")
    sim, summary = run(out)
    return out, sim, summary


def assert_same_run(a, b, first_snapshot=0):
    """Bit-identical snapshots from ``first_snapshot`` on, and identical gauge files."""
    snaps_a, snaps_b = snapshot_files(a), snapshot_files(b)
    assert [p.name for p in snaps_a] == [p.name for p in snaps_b]
    for pa, pb in zip(snaps_a[first_snapshot:], snaps_b[first_snapshot:]):
        da, aa = read_snapshot(pa)
        db, ab = read_snapshot(pb)
        assert aa["step"] == ab["step"] and aa["time"] == ab["time"], pa.name
        for name in da:
            np.testing.assert_array_equal(da[name], db[name], err_msg=f"{pa.name} {name}")
    for gauge in sorted((a / "gauges").glob("*.csv")):
        assert gauge.read_text() == (b / "gauges" / gauge.name).read_text(), gauge.name


def test_reference_writes_checkpoints(reference):
    out, sim, summary = reference
    files = checkpoint_files(out)
    assert [f.name for f in files] == ["ckpt_%09d.h5" % s for s in
                                      sorted(read_checkpoint(f, 0, 1)[1]["simulation"]["step"]
                                             for f in files)]
    times = [read_checkpoint(f, 0, 1)[1]["simulation"]["t"] for f in files]
    assert len(files) == summary["checkpoints"] == 2 and times[0] >= 0.02 and times[1] >= 0.04
    fields, state, exact = read_checkpoint(files[-1], 0, 1)
    assert exact and set(fields) == set(sim.ps.fields)      # integrator history included
    assert state["schedule"]["gauge_rows"] > 0 and not list(out.rglob("*.tmp"))


@pytest.mark.parametrize("newest", [1, 2])
def test_restart_is_bit_identical(tmp_path, reference, newest):
    """Continue from the first or the second checkpoint (newer ones deleted)."""
    out, _, summary = reference
    copy = tmp_path / "run"
    shutil.copytree(out, copy)
    for extra in checkpoint_files(copy)[newest:]:
        extra.unlink()
    start = read_checkpoint(checkpoint_files(copy)[-1], 0, 1)[1]["simulation"]["step"]
    _, again = run(copy, restart=copy)
    assert again["restarted_from"].endswith("ckpt_%09d.h5" % start)
    assert again["n_steps"] == summary["n_steps"] and again["steps_this_run"] < summary["n_steps"]
    assert_same_run(out, copy)


def test_xdmf_lists_every_snapshot(reference):
    out, _, _ = reference
    root = ET.parse(out / XDMF_NAME).getroot()
    grids = root.findall("./Domain/Grid/Grid")
    snaps = snapshot_files(out)
    assert len(grids) == len(snaps) > 10
    for grid, snap in zip(grids, snaps):
        data, attrs = read_snapshot(snap)
        assert float(grid.find("Time").get("Value")) == attrs["time"]
        n = len(data["id"])
        assert grid.find("Topology").get("NumberOfElements") == str(n)
        items = grid.findall(".//DataItem")
        assert len(items) == len(data)                      # geometry + every other dataset
        for item in items:
            file, dataset = item.text.split(":")
            assert file == snap.name
            with h5py.File(out / file, "r") as f:
                shape = " ".join(str(s) for s in f[dataset].shape)
            assert item.get("Dimensions") == shape


def test_export_vtu_and_info(reference, tmp_path, capsys):
    out, _, _ = reference
    assert main(["export", str(out), "--output", str(tmp_path)]) == 0
    snaps = snapshot_files(out)
    data, _ = read_snapshot(snaps[3])
    mesh = meshio.read(tmp_path / (snaps[3].stem + ".vtu"))
    np.testing.assert_array_equal(mesh.points[:, :2], data["position"])
    np.testing.assert_array_equal(mesh.point_data["density"], data["density"])
    np.testing.assert_array_equal(mesh.point_data["velocity"][:, :2], data["velocity"])
    pvd = ET.parse(tmp_path / "snapshots.pvd").getroot().findall(".//DataSet")
    assert [d.get("file") for d in pvd] == [s.stem + ".vtu" for s in snaps]
    capsys.readouterr()
    assert main(["info", str(snaps[3])]) == 0
    text = capsys.readouterr().out
    assert f"/particles/position: ({len(data['id'])}, 2) float64" in text and "fluid" in text
    assert main(["info", str(out)]) == 0
    assert f"{len(snaps)} snapshots, 2 checkpoints" in capsys.readouterr().out
    assert main(["info", str(tmp_path / "missing.h5")]) == EXIT_CASE_ERROR
    assert "does not exist" in capsys.readouterr().err


def test_restart_needs_a_checkpoint(tmp_path, capsys):
    code = main([str(CASE), "--restart", str(tmp_path), "-q"] +
                sum((["--set", s] for s in SETTINGS), []))
    assert code == EXIT_CASE_ERROR
    err = capsys.readouterr().err.strip()
    assert err.startswith("parsph: error: --restart") and "no checkpoint" in err and "\n" not in err


@pytest.mark.parametrize("settings, says", [
    (["checks.density_band=[0.9995, 1.01]"], "density out of band: particle id"),
    (["checks.dt_floor=1"], "time step collapsed: dt ="),
])
def test_blow_up_diagnosis_keeps_snapshots(tmp_path, capsys, settings, says):
    """A density band that holds the water at rest (bed 1.0025 rho0) but not the flow, or a dt
    floor at the CFL step of c0 itself, must be crossed: exit 3, one line naming the
    particle (or the largest acceleration), step and time; snapshot 0 and the failure state."""
    over = SETTINGS + settings
    code = main([str(CASE), "-o", str(tmp_path), "-q"] + sum((["--set", s] for s in over), []))
    assert code == EXIT_RUN_ERROR
    err = capsys.readouterr().err.strip()
    assert err.startswith("parsph: run stopped: " + says) and "\n" not in err
    assert "step" in err and "t = " in err and "x = " in err
    first, attrs = read_snapshot(snapshot_files(tmp_path)[0])
    assert attrs["step"] == 0 and np.all(np.isfinite(first["position"]))
    failed, fattrs = read_snapshot(tmp_path / "snap_failed.h5")
    assert len(failed["id"]) == len(first["id"]) and f"step {fattrs['step']}" in err


def test_sigterm_writes_checkpoint_and_restart_continues(tmp_path, reference):
    """SIGTERM mid-run: the step finishes, a checkpoint is written, exit code 4 with a message;
    the restart then reproduces the uninterrupted run exactly."""
    out, _, _ = reference
    args = [sys.executable, "-m", "parsph", str(CASE), "-o", str(tmp_path), "-q"] + \
        sum((["--set", s] for s in SETTINGS), [])
    proc = subprocess.Popen(args, cwd=ROOT, stderr=subprocess.PIPE, text=True,
                            env=dict(os.environ, NUMBA_NUM_THREADS="1"))
    deadline = time.time() + 120
    while len(snapshot_files(tmp_path)) < 3 and time.time() < deadline and proc.poll() is None:
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == EXIT_INTERRUPTED, err
    assert "stopped by SIGTERM at step" in err and f"--restart {tmp_path}" in err
    stopped_at = read_checkpoint(checkpoint_files(tmp_path)[-1], 0, 1)[1]["simulation"]["step"]
    assert f"at step {stopped_at}," in err
    assert main([str(CASE), "--restart", str(tmp_path), "-q"] +
                sum((["--set", s] for s in SETTINGS), [])) == 0
    assert_same_run(out, tmp_path)
