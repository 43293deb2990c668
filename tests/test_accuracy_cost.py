"""tools/accuracy_cost.py: the Pareto front, the case's error measure, and a two-run sweep."""
import csv
import subprocess
import sys

import numpy as np
import pytest

import parsph
from parsph.validation import case_error

from .conftest import ROOT

sys.path.insert(0, str(ROOT / "tools"))
import accuracy_cost  # noqa: E402


def test_pareto_keeps_only_unbeaten_runs():
    rows = [{"error": 0.1, "wall_s": 10.0}, {"error": 0.2, "wall_s": 5.0},
            {"error": 0.3, "wall_s": 6.0},          # beaten by the second on both
            {"error": 0.1, "wall_s": 12.0},         # beaten by the first (equal error, slower)
            {"error": 0.05, "wall_s": 50.0}]
    assert accuracy_cost.pareto(rows) == [rows[0], rows[1], rows[4]]


def test_front_arrival_error_against_hand_computation(tmp_path):
    """A front moving at exactly the data's T(Z) has error 0; shifted by dT = 0.1, error 0.1."""
    case = parsph.load_case(ROOT / "cases" / "dam_break_2d.yaml")
    a = case.reference.length
    data = accuracy_cost_data(case)
    scale = np.sqrt(2 * 9.81 / a)
    for shift in (0.0, 0.1):
        t = (np.linspace(0.0, 6.0, 6001)) / scale
        z = np.interp(t * scale - shift, data[:, 0], data[:, 1], left=1.0)
        (tmp_path / "gauges").mkdir(exist_ok=True)
        (tmp_path / "gauges" / "front.csv").write_text(
            "time,front\n" + "".join(f"{ti:.12g},{zi * a:.12g}\n" for ti, zi in zip(t, z)))
        error, _ = case_error(case, tmp_path)
        assert error == pytest.approx(shift, abs=0.02)


def accuracy_cost_data(case):
    """Both data sets merged and sorted by T, the front's Z(T) for a synthetic run."""
    from parsph.validation import read_columns, reference_files
    cols = [read_columns(p) for p in reference_files(case)]
    pts = np.concatenate([np.column_stack([c["T"], c["Z"]]) for c in cols])
    pts = pts[np.argsort(pts[:, 0])]
    return np.column_stack([pts[:, 0], np.maximum.accumulate(pts[:, 1])])


def test_sweep_of_two_runs_writes_table_and_plot(tmp_path):
    out = subprocess.run([sys.executable, str(ROOT / "tools" / "accuracy_cost.py"),
                          str(ROOT / "cases" / "hydrostatic_2d.yaml"), "--vary",
                          "time.integrator=predictor_corrector,verlet", "--set", "particles.dp=0.05",
                          "--set", "time.end=0.2", "--out", str(tmp_path)],
                         capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert out.returncode == 0, out.stderr[-2000:]
    rows = list(csv.DictReader(open(tmp_path / "accuracy_cost.csv")))
    assert [r["time.integrator"] for r in rows] == ["predictor_corrector", "verlet"]
    assert all(0 < float(r["error"]) < 0.2 and float(r["wall_s"]) > 0 for r in rows)
    assert "Pareto front" in out.stdout and (tmp_path / "accuracy_cost.png").stat().st_size > 1000
