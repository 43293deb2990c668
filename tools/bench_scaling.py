"""Strong scaling on this machine: the dam-break geometry on 1 and 2 ranks.

    .venv/bin/python tools/bench_scaling.py [--dp-divisor 320] [--steps 150] [--ranks 1 2]

Prints particle-steps/s, parallel efficiency T1 / (n Tn), and the share of the stepping loop
spent in halo exchange (ghost refresh and rebuild), migration and load balancing (the slowest
rank's timers; waiting for a slower rank inside a collective counts as communication).
"""
from __future__ import annotations

import argparse

from launch import run_case as run

A = 0.05715


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dp-divisor", type=float, default=320.0, help="dp = a / this (320: 2.2e5 particles)")
    ap.add_argument("--steps", type=int, default=150)
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--set", action="append", default=[])
    args = ap.parse_args()
    sets = [f"particles.dp={A / args.dp_divisor}", f"time.max_steps={args.steps}", "time.end=10",
            "output.interval=100", *args.set]
    results = {n: run(n, sets) for n in args.ranks}
    t1 = results[args.ranks[0]]["loop_seconds"] * args.ranks[0]
    n = results[args.ranks[0]]["n_fluid"] + results[args.ranks[0]]["n_boundary"]
    print(f"{n} particles, {args.steps} steps, dam break at dp = a/{args.dp_divisor:g}")
    print("ranks  loop s   particle-steps/s  efficiency  halo %  migration+balance %  rebuilds  "
          "particles per rank, ghosts per rank")
    for ranks, s in results.items():
        split = s["time_split_seconds"]
        loop = s["loop_seconds"]
        print(f"{ranks:5d}  {loop:6.2f}  {s['particle_steps_per_second']:16.3g}  "
              f"{t1 / (ranks * loop):10.3f}  {100 * split['halo'] / loop:6.2f}  "
              f"{100 * split['migration'] / loop:19.2f}  {s['rebuilds']:8d}  "
              f"{s['particles_per_rank']} {s['ghosts_per_rank']}")


if __name__ == "__main__":
    main()
