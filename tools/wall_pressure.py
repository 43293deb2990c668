"""Wall pressure in still water, per boundary kind (issue: wall pressure you can trust).

The hydrostatic tank of cases/hydrostatic_2d.yaml (H = 0.5 m) with pressure gauges on the side
wall (x = 0) and on the bed (y = 0), and rows of gauges at 0 to 4 dp from the side wall (at
mid-depth) and from the bed (mid-tank); each gauge's mean over the second half of the run
against rho0 g (H - y):

    python tools/wall_pressure.py [--dp 0.02] [--periods 20] [--layouts lattice mdbc ...]
                                  [--set physics.kernel=wendland_c2 --set particles.hdx=1.5]

Prints per layout the largest error of the wall profile (side wall and bed, as a fraction of
rho0 g H) and the mean p / (rho0 g (H - y)) at each distance from the side wall and the bed.
A gauge at distance 0 lies on the wall (`parsph.gauges.on_walls`); the others are fluid gauges
(Shepard).
"""
from __future__ import annotations

import argparse
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import parsph  # noqa: E402
from parsph.validation import read_columns  # noqa: E402

H, G, RHO0 = 0.5, 9.81, 1000.0
LAYOUTS = ("lattice", "staggered", "monaghan_kos", "mdbc")
HEIGHTS = np.round(np.arange(0.05, 0.95, 0.1) * H, 6)        # wall profile heights (m)
DISTANCES = (0.0, 0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0)         # from the side wall (dp)


def gauges(dp: float) -> list[dict]:
    """Wall gauges up the side wall and along the bed; rows out from the side wall at H/2 and
    up from the bed at mid-tank."""
    side = [{"type": "pressure", "name": f"side_{k}", "position": [0.0, float(y)]}
            for k, y in enumerate(HEIGHTS)]
    bed = [{"type": "pressure", "name": f"bed_{k}", "position": [float(x), 0.0]}
           for k, x in enumerate((0.1, 0.3, 0.5, 0.7, 0.9))]
    row = [{"type": "pressure", "name": f"out_{k}", "position": [s * dp, 0.5 * H]}
           for k, s in enumerate(DISTANCES)]
    up = [{"type": "pressure", "name": f"up_{k}", "position": [0.5, s * dp]}
          for k, s in enumerate(DISTANCES)]
    return side + bed + row + up


def run(layout: str, dp: float, periods: float, out: Path, overrides=()) -> dict:
    """One still-water run; {gauge name: mean p over the second half} and the run's figures."""
    text = yaml.safe_load((ROOT / "cases" / "hydrostatic_2d.yaml").read_text())
    text["gauges"] = gauges(dp)
    text.pop("reference", None)
    path = out / f"hydrostatic_{layout}.yaml"
    path.write_text(yaml.safe_dump(text))
    end = periods * math.sqrt(H / G)
    case = parsph.load_case(path, [f"particles.dp={dp}", f"time.end={end}",
                                   f"output.interval={end}", f"physics.boundary.layout={layout}",
                                   f"output.gauge_interval={end / 100}", *overrides])
    sim = parsph.Simulation(case, output=out / layout, quiet=True)
    start = time.perf_counter()
    summary = sim.run()
    means = {}
    for gauge in case.gauges:
        cols = read_columns(out / layout / "gauges" / f"{gauge['name']}.csv")
        late = cols["time"] >= 0.5 * end
        means[gauge["name"]] = float(np.mean(cols[gauge["name"]][late]))
    return {"means": means, "seconds": time.perf_counter() - start, "summary": summary}


def profile_errors(means: dict) -> dict:
    """(p - rho0 g (H - y)) / (rho0 g H) of each side-wall and bed gauge."""
    errors = {f"side_{k}": means[f"side_{k}"] - RHO0 * G * (H - y) for k, y in enumerate(HEIGHTS)}
    errors.update({f"bed_{k}": means[f"bed_{k}"] - RHO0 * G * H for k in range(5)})
    return {name: e / (RHO0 * G * H) for name, e in errors.items()}


def profile_error(means: dict) -> float:
    """Largest |p - rho0 g (H - y)| / (rho0 g H) of the side-wall and bed gauges."""
    return max(abs(e) for e in profile_errors(means).values())


def distance_ratios(means: dict, dp: float) -> tuple[list[float], list[float]]:
    """p / (rho0 g (H - y)) at each of `DISTANCES` from the side wall (at mid-depth) and from
    the bed (mid-tank)."""
    side = [means[f"out_{k}"] / (RHO0 * G * 0.5 * H) for k in range(len(DISTANCES))]
    bed = [means[f"up_{k}"] / (RHO0 * G * (H - s * dp)) for k, s in enumerate(DISTANCES)]
    return side, bed


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dp", type=float, default=0.02)
    ap.add_argument("--periods", type=float, default=20.0, help="run length in sqrt(H/g)")
    ap.add_argument("--layouts", nargs="+", default=list(LAYOUTS), choices=LAYOUTS)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a case override for every run (e.g. physics.kernel=wendland_c2)")
    args = ap.parse_args(argv)
    print(f"# hydrostatic tank H = {H} m, dp = {args.dp} m, {args.periods:g} sqrt(H/g); "
          f"means over the second half; {' '.join(args.set) or 'the case as it is'}")
    head = "  ".join(f"{s:>5g}" for s in DISTANCES)
    print(f"layout        wall error   from   p/(rho g (H - y)) at d/dp = {head}   loop s")
    with tempfile.TemporaryDirectory() as tmp:
        for layout in args.layouts:
            r = run(layout, args.dp, args.periods, Path(tmp), args.set)
            for k, (where, ratios) in enumerate(zip(("side", "bed"),
                                                    distance_ratios(r["means"], args.dp))):
                cells = "  ".join(f"{v:5.3f}" for v in ratios)
                first = f"{layout:13s} {profile_error(r['means']):10.4f}" if k == 0 else " " * 24
                loop = f"{r['summary']['loop_seconds']:6.1f}" if k == 0 else ""
                print(f"{first}   {where:4s}   {' ' * 28}{cells}   {loop}", flush=True)


if __name__ == "__main__":
    main()
