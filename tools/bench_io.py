"""Cost of output: the default dam break on 2 ranks, snapshots every 1/100 of its duration
(with the default checkpoints, end/10) against no output (snapshots at t = 0 and the end only,
no checkpoints).

    .venv/bin/python tools/bench_io.py [--repeats 2] [--ranks 2]

Runs the two settings alternately, ``--repeats`` times each, and prints the best loop time of
each, the overhead (output / none - 1), the time the run loop spent writing, and the
overhead that timer gives (less noisy than the difference of two loop times).
"""
from __future__ import annotations

import argparse

from launch import run_case

END = 0.3238246          # cases/dam_break_2d.yaml: T = 6


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--ranks", type=int, default=2)
    args = ap.parse_args()
    settings = {"none": [f"output.interval={END}", f"output.checkpoint_interval={END}"],
                "every 1/100": [f"output.interval={END / 100}"]}
    best = {}
    for _ in range(args.repeats):
        for name, sets in settings.items():
            s = run_case(args.ranks, sets)
            if name not in best or s["loop_seconds"] < best[name]["loop_seconds"]:
                best[name] = s
    base = best["none"]["loop_seconds"]
    print(f"dam break, {best['none']['n_fluid'] + best['none']['n_boundary']} particles, "
          f"{best['none']['n_steps']} steps, {args.ranks} ranks, best of {args.repeats}")
    base_io = best["none"]["time_split_seconds"]["io"]
    print("output        snapshots  checkpoints  loop s   io s   overhead (loop)  overhead (io timer)")
    for name, s in best.items():
        io = s["time_split_seconds"]["io"]
        print(f"{name:12s}  {s['snapshots']:9d}  {s['checkpoints']:11d}  {s['loop_seconds']:6.2f}  "
              f"{io:5.2f}  {100 * (s['loop_seconds'] / base - 1):+14.1f}%  "
              f"{100 * (io - base_io) / base:+18.1f}%")


if __name__ == "__main__":
    main()
