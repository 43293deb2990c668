"""What a switched-off effect costs: step time with artificial viscosity on, off (alpha = 0),
and compiled out (viscosity: none), as ratios from one run.

    .venv/bin/python tools/bench_effects.py [--dp-divisor 160] [--steps 200] [--repeats 3]
"""
from __future__ import annotations

import argparse
import pathlib
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import parsph  # noqa: E402

A = 0.05715
VARIANTS = {"on (alpha = 0.1)": ["physics.viscosity.alpha=0.1"],
            "off (alpha = 0)": ["physics.viscosity.alpha=0.0"],
            "compiled out": ["physics.viscosity.type=none"]}


def step_time(sets, steps):
    case = parsph.load_case(pathlib.Path(__file__).parents[1] / "cases" / "dam_break_2d.yaml",
                            sets + [f"time.max_steps={steps}", "time.end=10", "output.interval=100",
                                    "time.dt=2e-6", "physics.reinit.method=none"])
    with tempfile.TemporaryDirectory() as out:
        s = parsph.Simulation(case, output=out, quiet=True).run()
    return s["loop_seconds"] / s["n_steps"], s["n_fluid"] + s["n_boundary"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dp-divisor", type=float, default=160.0)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=3, help="interleaved repeats; best is kept")
    args = ap.parse_args()
    base = [f"particles.dp={A / args.dp_divisor}"]
    best = dict.fromkeys(VARIANTS, float("inf"))
    for _ in range(args.repeats):
        for name, sets in VARIANTS.items():
            t, n = step_time(base + sets, args.steps)
            best[name] = min(best[name], t)
    ref = best["compiled out"]
    print(f"{n} particles, fixed dt, {args.steps} steps, best of {args.repeats} (interleaved)")
    for name, t in best.items():
        print(f"  viscosity {name:18s} {1e3 * t:7.2f} ms/step   ratio to compiled out {t / ref:5.3f}")


if __name__ == "__main__":
    main()
