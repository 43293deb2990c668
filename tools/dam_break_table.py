"""Dam-break surge front against Martin & Moyce (1952), n^2 = 2: prints the comparison table.

    .venv/bin/python tools/dam_break_table.py [--divisor 40] [--set KEY=VALUE ...]

Runs cases/dam_break_2d.yaml at dp = a/divisor to T = 3.8 and prints, at Z = 1.5 ... 3.5, the
simulated T, the experimental range (three digitised data sets) and that range widened by 10%.
"""
from __future__ import annotations

import argparse
import glob
import pathlib
import sys
import tempfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
import parsph  # noqa: E402
from parsph.io.tables import read_gauge  # noqa: E402
from parsph.validation import experimental_band, front_arrival_times, read_columns  # noqa: E402

A = 0.05715
Z_LEVELS = [1.5, 2.0, 2.5, 3.0, 3.5]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--divisor", type=float, default=40.0, help="dp = a / divisor")
    ap.add_argument("--data", default=str(ROOT.parent / "shared" / "data"))
    ap.add_argument("--set", action="append", default=[])
    args = ap.parse_args()
    end = 3.8 / np.sqrt(2 * 9.81 / A)
    case = parsph.load_case(ROOT / "cases" / "dam_break_2d.yaml",
                            [f"particles.dp={A / args.divisor}", f"time.end={end}", *args.set])
    with tempfile.TemporaryDirectory() as out:
        s = parsph.Simulation(case, output=out, quiet=True).run()
        t, x = read_gauge(pathlib.Path(out) / "gauges" / "front.csv")
    data = [read_columns(p) for p in sorted(glob.glob(f"{args.data}/mm1952_front_n2_2_*.csv"))]
    arrival = front_arrival_times(t, x, A, Z_LEVELS)
    exp = experimental_band(data, Z_LEVELS, widen=0.0)
    band = experimental_band(data, Z_LEVELS, widen=0.1)
    print(f"dp = a/{args.divisor:g}: {s['n_fluid']} fluid particles, {s['n_steps']} steps, "
          f"{s['loop_seconds']:.1f} s")
    print("   Z   T_sim   T_exp range      +-10% band      inside")
    for z, T, (elo, ehi), (lo, hi) in zip(Z_LEVELS, arrival, exp, band):
        print(f" {z:4.1f}  {T:6.3f}  {elo:6.3f}-{ehi:6.3f}   {lo:6.3f}-{hi:6.3f}   "
              f"{'yes' if lo <= T <= hi else 'NO'}")


if __name__ == "__main__":
    main()
