"""Hydrostatic tank at rest for 20 sqrt(H/g): spurious speed and bed pressure, per boundary
layout and integrator (the figures behind tests/validation/test_hydrostatic.py).

    .venv/bin/python tools/hydrostatic_table.py [--dp 0.02] [--set KEY=VALUE ...]
"""
from __future__ import annotations

import argparse
import math
import pathlib
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
import parsph  # noqa: E402
from parsph.validation import still_water_metrics  # noqa: E402

H = 0.5


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dp", type=float, default=0.02)
    ap.add_argument("--set", action="append", default=[])
    args = ap.parse_args()
    end = 20 * math.sqrt(H / 9.81)
    print("layout     integrator            max|v|/sqrt(gH)  bed p error (max, mean)  loop s")
    for layout in ("lattice", "staggered"):
        for integrator in ("predictor_corrector", "verlet"):
            case = parsph.load_case(ROOT / "cases" / "hydrostatic_2d.yaml", [
                f"particles.dp={args.dp}", f"time.end={end}", f"time.integrator={integrator}",
                f"physics.boundary.layout={layout}", f"gauges[0].position=[0.5, {args.dp}]",
                "output.interval=100", *args.set])
            with tempfile.TemporaryDirectory() as out:
                sim = parsph.Simulation(case, output=out, quiet=True)
                s = sim.run()
                m = still_water_metrics(sim, pathlib.Path(out) / "gauges" / "bed_pressure.csv",
                                        args.dp, H)
            print(f"{layout:10s} {integrator:20s}  {m['speed_ratio']:14.4f}   "
                  f"{m['pressure_error']:+.4f}, {m['pressure_mean_error']:+.4f}      "
                  f"{s['loop_seconds']:6.1f}")


if __name__ == "__main__":
    main()
