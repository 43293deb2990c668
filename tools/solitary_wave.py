"""The solitary wave of cases/solitary_flume_2d.yaml (Goring's piston) against theory.

    python tools/solitary_wave.py [--dp 0.01] [--set KEY=VALUE ...] [--run RUN_DIR] [--png F]

Runs the case (into ``--run`` if given; a finished run there is read, not rerun) and prints, at each water-level gauge, the crest
height against H, the speed from the crest's travel time between consecutive gauges against
c = sqrt(g (d + H)), and the RMS gap of eta(t) to H sech^2(kappa c (t - t_crest)) over the
wave's passage (|t - t_crest| < 2 / (kappa c)) as a share of H.
"""
from __future__ import annotations

import argparse
import math
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import parsph  # noqa: E402
from parsph.motion.solitary import celerity, kappa  # noqa: E402
from parsph.setup import fluid_depth, gravity_vector  # noqa: E402
from parsph.validation import read_columns  # noqa: E402

CASE = ROOT / "cases" / "solitary_flume_2d.yaml"


def measure(case, run_dir: Path) -> list[dict]:
    """Per gauge: x, crest height and time, profile RMS gap; and the speed to the next gauge."""
    motion = case.motions[0]
    depth, height = fluid_depth(case), motion["height"]
    g = float(np.linalg.norm(gravity_vector(case)))
    k, c = kappa(height, depth), celerity(height, depth, g)
    rows = []
    for gauge in case.gauges:
        cols = read_columns(run_dir / "gauges" / f"{gauge['name']}.csv")
        t, eta = cols["time"], cols[gauge["name"]] - depth
        crest = int(np.nanargmax(eta))
        near = np.abs(t - t[crest]) < 2.0 / (k * c)
        shape = height / np.cosh(k * c * (t[near] - t[crest])) ** 2
        rows.append({"name": gauge["name"], "x": gauge["position"][0], "height": float(eta[crest]),
                     "time": float(t[crest]),
                     "profile_rms": float(np.sqrt(np.mean((eta[near] - shape) ** 2)) / height)})
    for first, second in zip(rows, rows[1:]):
        second["speed"] = (second["x"] - first["x"]) / (second["time"] - first["time"])
    return rows, height, c


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dp", type=float, default=None)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--run", default=None, help="run folder (kept; read if finished)")
    args = ap.parse_args(argv)
    sets = ([f"particles.dp={args.dp}"] if args.dp else []) + args.set
    case = parsph.load_case(CASE, sets)
    with tempfile.TemporaryDirectory() as tmp:
        run_dir = Path(args.run or tmp)
        if not (run_dir / "summary.json").exists():
            summary = parsph.Simulation(case, output=run_dir, quiet=True).run()
            print(f"# dp = {case.particles.dp} m, {summary['n_fluid']} fluid particles, "
                  f"{summary['n_steps']} steps, {summary['loop_seconds']:.0f} s")
        rows, height, c = measure(case, run_dir)
    print(f"# H = {height} m, c = sqrt(g (d + H)) = {c:.4f} m/s")
    print("gauge   x (m)   crest H (m)  H/H_th - 1   speed c/c_th - 1   profile rms / H")
    for r in rows:
        speed = f"{r['speed'] / c - 1:+16.4f}" if "speed" in r else " " * 16
        print(f"{r['name']:6s} {r['x']:6.3f}   {r['height']:10.5f}  {r['height'] / height - 1:+10.4f}"
              f"   {speed}   {r['profile_rms']:14.4f}")
    if not math.isfinite(rows[0]["height"]):
        sys.exit("no crest found")


if __name__ == "__main__":
    main()
