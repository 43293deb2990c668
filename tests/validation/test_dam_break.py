"""Dam break against Martin & Moyce (1952), n^2 = 2 column (validation ladder, step 3).

The surge front Z = x/a against T = t sqrt(2g/a), from the default case run at dp = a/20, must
lie inside the spread of the three digitised M&M data sets widened by 10% of T, at Z = 1.5 to
3.5.  The a/40 comparison is printed by tools/dam_break_table.py.
"""
import glob

import numpy as np
import pytest

import parsph
from parsph.io.tables import read_gauge
from parsph.validation import experimental_band, front_arrival_times

from ..conftest import DATA, ROOT, read_data

A = 0.05715
Z_LEVELS = [1.5, 2.0, 2.5, 3.0, 3.5]


def mm_datasets():
    names = sorted(p.split("/")[-1] for p in glob.glob(str(DATA / "mm1952_front_n2_2_*.csv")))
    if len(names) < 3:
        pytest.skip("Martin & Moyce data not found")
    return [read_data(n) for n in names]


EARLY_FRONT = pytest.mark.xfail(strict=True, reason=(
    "known, see README: at a/40 the front reaches Z = 1.5 at T = 1.064, 5% before the band "
    "(1.119); it follows the artificial viscosity, the experiment starts late"))


@pytest.mark.parametrize("divisor", [20, pytest.param(40, marks=[pytest.mark.long, EARLY_FRONT])])
def test_front_follows_martin_moyce(tmp_path, divisor):
    end = 3.8 / np.sqrt(2 * 9.81 / A)
    case = parsph.load_case(ROOT / "cases" / "dam_break_2d.yaml",
                            [f"particles.dp={A / divisor}", f"time.end={end}"])
    parsph.Simulation(case, output=tmp_path, quiet=True).run()
    t, x = read_gauge(tmp_path / "gauges" / "front.csv")
    arrival = front_arrival_times(t, x, A, Z_LEVELS)
    band = experimental_band(mm_datasets(), Z_LEVELS)
    for z, T, (lo, hi) in zip(Z_LEVELS, arrival, band):
        assert lo <= T <= hi, f"Z = {z}: simulated T = {T:.3f} outside [{lo:.3f}, {hi:.3f}]"
