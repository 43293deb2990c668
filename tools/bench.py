"""Benchmark: the default dam-break geometry at a chosen dp for a fixed number of steps.

Prints particle-steps/s per force evaluation (all particles) and the split of the step.
    .venv/bin/python tools/bench.py [--dp-divisor 160] [--steps 300] [--set KEY=VALUE ...]
"""
from __future__ import annotations

import argparse
import pathlib
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import parsph  # noqa: E402

A = 0.05715  # column width of the default case (m)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dp-divisor", type=float, default=160.0, help="dp = a / this (160: ~6e4 particles)")
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--set", action="append", default=[])
    args = ap.parse_args()
    sets = [f"particles.dp={A / args.dp_divisor}", f"time.max_steps={args.steps}",
            "time.end=10", "output.interval=100", *args.set]
    case = parsph.load_case(pathlib.Path(__file__).parents[1] / "cases" / "dam_break_2d.yaml", sets)
    with tempfile.TemporaryDirectory() as out:
        s = parsph.Simulation(case, output=out, quiet=True).run()
    n = s["n_fluid"] + s["n_boundary"]
    per_eval = s["particle_steps_per_second"] * s["force_evaluations_per_step"]
    print(f"particles {n} ({s['n_fluid']} fluid), steps {s['n_steps']}, "
          f"kernel {case.physics.kernel}, h/dp {case.particles.hdx}")
    print(f"loop {s['loop_seconds']:.2f} s, compile {s['compile_seconds']:.2f} s")
    print(f"particle-steps/s per force evaluation: {per_eval:.3g}")
    total = sum(s["time_split_seconds"].values())
    for k, v in s["time_split_seconds"].items():
        print(f"  {k:12s} {v:7.3f} s  {100 * v / total:5.1f} %")


if __name__ == "__main__":
    main()
