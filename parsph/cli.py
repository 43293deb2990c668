"""Command line: ``parsph CASE.yaml [--output DIR] [--set KEY=VALUE ...]`` and ``parsph check``.

Bad input (a case error) prints one line ``parsph: error: ...`` and exits with code 2; a run that
goes wrong prints its diagnosis and exits with code 3, keeping every snapshot already written.
"""
from __future__ import annotations

import argparse
import sys
import traceback

from .config import CaseError, load_case

COMMANDS = ("run", "check")


def _parser(command: str) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=f"parsph {command}" if command != "run" else "parsph",
                                description="Run an SPH case." if command == "run"
                                else "Validate a case and print what would run.")
    p.add_argument("case", help="case file (YAML)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a case key by its dotted path, e.g. --set time.end=0.1")
    if command == "run":
        p.add_argument("--output", "-o", help="run folder (default: runs/NAME)")
        p.add_argument("--quiet", "-q", action="store_true", help="no progress lines")
    return p


def check(case) -> None:
    from .setup import estimate
    e = estimate(case)
    phys = case.physics
    print(f"case {case.name}: dimension {case.dimension}, kernel {phys.kernel}, "
          f"momentum {phys.momentum}, continuity {phys.continuity}, integrator {case.time.integrator}")
    print(f"  particles: {e['n_fluid']} fluid, {e['n_boundary']} boundary "
          f"({phys.boundary.layout} layout), dp = {case.particles.dp:g} m")
    print(f"  h = {e['h']:.6g} m (support {e['support']:.6g} m), c0 = {e['c0']:.6g} m/s, "
          f"B = {e['B']:.6g} Pa, depth = {e['depth']:.6g} m")
    print(f"  dt estimate {e['dt_estimate']:.3g} s -> about {e['steps_estimate']} steps to "
          f"t = {case.time.end:g} s")
    print(f"  domain {list(e['domain_min'])} .. {list(e['domain_max'])}")
    print(f"  memory estimate {e['memory_estimate_bytes'] / 2**20:.1f} MiB")


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    command = argv.pop(0) if argv and argv[0] in COMMANDS else "run"
    args = _parser(command).parse_args(argv)
    try:
        case = load_case(args.case, args.set)
        if command == "check":
            check(case)
            return 0
        from .simulation import RunError, Simulation
        sim = Simulation(case, output=args.output, quiet=args.quiet)
        try:
            sim.run()
        except RunError as exc:
            if sim.comm.rank == 0:
                print(f"parsph: run stopped: {exc}", file=sys.stderr)
            return 3
        except Exception:                 # a bug on one rank: do not leave the others waiting
            if sim.comm.size > 1:
                traceback.print_exc()
                sim.comm.abort(1)
            raise
    except CaseError as exc:
        print(f"parsph: error: {exc}", file=sys.stderr)
        return 2
    return 0
