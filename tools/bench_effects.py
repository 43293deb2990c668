"""What an effect costs: step time with each switchable effect on, off (zero strength, still
compiled) and compiled out, as ratios to compiled out, from one run.

    .venv/bin/python tools/bench_effects.py [--dp-divisor 160] [--steps 200] [--repeats 3]
                                            [--effects xsph artificial_pressure ...]
                                            [--case cases/wave_flume_2d.yaml --dp 0.01]

The table comes from the effects themselves: every `parsph.physics.effects.Effect` with
``switches`` (the case overrides for on, off and out; off left out where an effect has no zero
strength) gets a row for each; the others stay at the dam break's defaults (artificial viscosity
on, the rest out).  All variants are set up first, then stepped in turn, one block of `BLOCK`
steps each, ``steps / BLOCK`` rounds per repeat; a variant's time is its best block, so that a
slow spell of a shared machine lands on no variant.  With ``--case`` another case is measured
(at its own dp, or ``--dp``); a case with moving bodies gets a row "moving bodies": its
motions as given ("on") against none ("out", `motions=[]`: the bodies stand still).  The rows
"mdbc walls" and "mdbc no-slip" put the modified dynamic boundary (`parsph.physics.mdbc`, its
default and its no-slip velocities) against the lattice layout's dynamic walls ("out": DBC).
"""
from __future__ import annotations

import argparse
import pathlib
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import parsph  # noqa: E402
from parsph.physics.effects import EFFECTS  # noqa: E402

A = 0.05715
SWITCHES = ("on", "off", "out")
BLOCK = 10


DAM_BREAK = pathlib.Path(__file__).parents[1] / "cases" / "dam_break_2d.yaml"
MOVING = {"on": [], "out": ["motions=[]", "reference.measure=none"]}   # pseudo-effect "moving bodies"
DBC = ["physics.boundary.layout=lattice"]
WALLS = [("mdbc walls", {"on": ["physics.boundary.layout=mdbc"], "out": DBC}),
         ("mdbc no-slip", {"on": ["physics.boundary.layout=mdbc", "physics.boundary.slip=no_slip"],
                           "out": DBC})]


def dam_break(sets, out, path=DAM_BREAK):
    """A compiled case (the dam break by default) with fixed dt and the overrides ``sets``."""
    case = parsph.load_case(path, sets + ["time.end=10", "time.dt=2e-6",
                                          "physics.reinit.method=none"])
    sim = parsph.Simulation(case, output=out, quiet=True)
    sim.compile()
    return sim


def block_time(sim):
    """Seconds per step over one block of `BLOCK` steps."""
    t0 = time.perf_counter()
    for _ in range(BLOCK):
        sim.step()
    return (time.perf_counter() - t0) / BLOCK


def main():
    switchable = [effect for effect in EFFECTS if effect.switches]
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dp-divisor", type=float, default=160.0)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=3,
                    help="repeats of the steps, interleaved; the best block is kept")
    ap.add_argument("--effects", nargs="*", choices=[e.name for e in switchable],
                    help="the effects to measure (default: every one with switches)")
    ap.add_argument("--case", type=pathlib.Path, default=DAM_BREAK, help="case measured")
    ap.add_argument("--dp", type=float, help="its dp (default: the dam break's A/dp-divisor, "
                                             "another case's own)")
    args = ap.parse_args()
    chosen = [e for e in switchable if not args.effects or e.name in args.effects]
    rows = [(e.name, e.switches) for e in chosen]
    if parsph.load_case(args.case).motions:
        rows.append(("moving bodies", MOVING))
    rows += WALLS
    dp = args.dp or (A / args.dp_divisor if args.case == DAM_BREAK else None)
    base = [f"particles.dp={dp}"] if dp else []
    with tempfile.TemporaryDirectory() as out:
        sims = {(name, s): dam_break(base + switches[s], out, args.case) for name, switches in rows
                for s in SWITCHES if s in switches}
        best = dict.fromkeys(sims, float("inf"))
        for _ in range(args.repeats * max(args.steps // BLOCK, 1)):
            for key, sim in sims.items():
                best[key] = min(best[key], block_time(sim))
    n = next(iter(sims.values())).ps.n_local
    print(f"{n} particles, fixed dt, {args.steps} steps x {args.repeats} repeats per variant in "
          f"blocks of {BLOCK}, interleaved, best block")
    print(f"  {'effect':22s} {'switch':6s} {'ms/step':>8s}   ratio to compiled out")
    for name, switches in rows:
        ref = best[name, "out"]
        for switch in (s for s in SWITCHES if s in switches):
            t = best[name, switch]
            print(f"  {name:22s} {switch:6s} {1e3 * t:8.2f}   {t / ref:5.3f}")


if __name__ == "__main__":
    main()
