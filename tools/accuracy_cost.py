"""What accuracy costs in time: run a case over the product of settings, measure each run's
error against the case's reference data and its wall time, print the table and the Pareto front.

    .venv/bin/python tools/accuracy_cost.py CASE.yaml --vary KEY=V1,V2,... [--vary ...]
        [--set KEY=VALUE ...] [--ranks N] [--out DIR] [--marker-key KEY]

Each ``--vary`` key takes the listed values (scalars, as ``--set`` reads them); every
combination of the lists runs once (serially, or on ``--ranks N``), in DIR/runs/NNN; a run
already done there with the same settings is reused (so an interrupted sweep resumes).  The
error is the case's ``reference`` measure (`parsph.validation.case_error`: e.g. the dam break's
RMS of T(Z) against Martin & Moyce).  Printed and written to DIR/accuracy_cost.csv: error, wall
s (the whole process: start-up and the ~3 s compile included), loop s, particle-steps/s,
steps, particles (a run that stops with a diagnosis is listed apart, error inf in the
CSV); then the Pareto front (no other run is both more accurate and faster), and,
for runs that differ only in ``particles.dp``, the observed order of convergence: the slope of
log(error) against log(dp), and the self-convergence order log(|d1| / |d2|) / log(dp ratio)
from the differences of successive simulated values.  DIR/accuracy_cost.png plots error
against wall time (log-log), one marker per value of ``--marker-key`` (default: the first
varied key other than dp), one colour per value of the next.
"""
from __future__ import annotations

import argparse
import csv
import itertools
import json
import math
import sys
from pathlib import Path

import numpy as np

from launch import ROOT, run_case

sys.path.insert(0, str(ROOT))
import parsph  # noqa: E402
from parsph.validation import case_error  # noqa: E402

DP = "particles.dp"


def parse_vary(items: list[str]) -> dict[str, list[str]]:
    vary = {}
    for item in items:
        key, _, values = item.partition("=")
        if not values:
            raise SystemExit(f"accuracy_cost: --vary {item}: expected KEY=V1,V2,...")
        vary[key.strip()] = [v.strip() for v in values.split(",")]
    return vary


def cached(folder: Path, sets: list[str], ranks: int) -> dict | None:
    """The summary of an earlier run of these settings in ``folder`` (a sweep can be resumed)."""
    record = folder / "accuracy_cost_run.json"
    if not record.exists() or not (folder / "summary.json").exists():
        return None
    done = json.loads(record.read_text())
    if done["sets"] != sets or done["ranks"] != ranks:
        return None
    return dict(json.loads((folder / "summary.json").read_text()), wall_seconds=done["wall_seconds"])


def pareto(rows: list[dict]) -> list[dict]:
    """Rows that no other row beats on both error and wall time."""
    return [r for r in rows if not any(o["error"] <= r["error"] and o["wall_s"] <= r["wall_s"] and
                                       (o["error"] < r["error"] or o["wall_s"] < r["wall_s"])
                                       for o in rows)]


def convergence(rows: list[dict], vary: dict, values: dict) -> list[str]:
    """Observed orders in dp for each group of runs that differ only in dp."""
    if DP not in vary or len(vary[DP]) < 2:
        return []
    others = [k for k in vary if k != DP]
    lines = []
    for key, group in itertools.groupby(sorted(rows, key=lambda r: [r[k] for k in others]),
                                        key=lambda r: [r[k] for k in others]):
        group = sorted(group, key=lambda r: -float(r[DP]))
        dp = np.array([float(r[DP]) for r in group])
        err = np.array([r["error"] for r in group])
        slope = np.polyfit(np.log(dp), np.log(err), 1)[0] if np.all(err > 0) else math.nan
        self_orders = []
        for a, b, c in zip(group, group[1:], group[2:]):
            va, vb, vc = (values[r["run"]] for r in (a, b, c))
            both = np.isfinite(va) & np.isfinite(vb) & np.isfinite(vc)     # reached by all three
            d1, d2 = np.linalg.norm((vb - va)[both]), np.linalg.norm((vc - vb)[both])
            ratio = float(a[DP]) / float(b[DP])
            self_orders.append(math.log(d1 / d2) / math.log(ratio) if d1 > 0 and d2 > 0 else math.nan)
        label = ", ".join(f"{k}={v}" for k, v in zip(others, key)) or "all"
        lines.append(f"  {label}: error ~ dp^{slope:.2f}; self-convergence order "
                     + (", ".join(f"{o:.2f}" for o in self_orders) or "n/a (needs 3 dp)"))
    return lines


def plot(rows: list[dict], vary: dict, marker_key: str | None, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    keys = [k for k in vary if k != DP]
    marker_key = marker_key or (keys[0] if keys else None)
    colour_key = next((k for k in keys if k != marker_key), None)
    markers, colours = "osD^v<>p*hX", plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig, ax = plt.subplots(figsize=(7, 5))
    for r in rows:
        m = vary[marker_key].index(r[marker_key]) if marker_key else 0
        c = vary[colour_key].index(r[colour_key]) if colour_key else 0
        ax.loglog(r["wall_s"], r["error"], markers[m % len(markers)], color=colours[c % len(colours)],
                  mfc="none" if r not in pareto(rows) else colours[c % len(colours)])
    for k, v in enumerate(vary.get(marker_key, [])):
        ax.plot([], [], markers[k % len(markers)], color="gray", label=f"{marker_key}={v}")
    for k, v in enumerate(vary.get(colour_key, [])):
        ax.plot([], [], "s", color=colours[k % len(colours)], label=f"{colour_key}={v}")
    ax.set_xlabel("wall time (s)")
    ax.set_ylabel("error")
    ax.set_title("error against wall time (filled: Pareto front)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case")
    ap.add_argument("--vary", action="append", default=[], metavar="KEY=V1,V2")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--ranks", type=int, default=1)
    ap.add_argument("--out", default="runs/accuracy_cost")
    ap.add_argument("--marker-key")
    args = ap.parse_args()
    vary = parse_vary(args.vary)
    case_path = str(Path(args.case).resolve())
    if parsph.load_case(case_path, args.set).reference.measure == "none":
        raise SystemExit(f"accuracy_cost: {args.case} declares no reference measure "
                         f"(see the README: 'reference' section)")
    out = Path(args.out)
    rows, failed, values = [], [], {}
    combos = list(itertools.product(*vary.values()))
    for k, combo in enumerate(combos):
        sets = args.set + [f"{key}={v}" for key, v in zip(vary, combo)]
        folder = out / "runs" / f"{k:03d}"
        case = parsph.load_case(case_path, sets)          # a bad value stops here, in one line
        s = cached(folder, sets, args.ranks) or run_case(args.ranks, sets, case_path, folder)
        (folder / "accuracy_cost_run.json").write_text(json.dumps({"sets": sets, "ranks": args.ranks,
                                                                   "wall_seconds": s["wall_seconds"]}))
        error, simulated = case_error(case, folder) if not s["error"] else (math.inf, None)
        n = s["n_fluid"] + s["n_boundary"]
        row = {"run": k, **dict(zip(vary, combo)), "error": error, "wall_s": s["wall_seconds"],
               "loop_s": s["loop_seconds"], "particle_steps_per_s": s["particle_steps_per_second"],
               "steps": s["n_steps"], "particles": n}
        (failed if s["error"] else rows).append(row)
        values[k] = simulated
        print(f"[{k + 1}/{len(combos)}] " + " ".join(f"{key}={v}" for key, v in zip(vary, combo))
              + (f": error {error:.4g}" if not s["error"] else f": FAILED ({s['error']})")
              + f", {row['wall_s']:.1f} s", flush=True)
    columns = list((rows or failed)[0])
    with open(out / "accuracy_cost.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, columns)
        writer.writeheader()
        writer.writerows(rows + failed)
    header = " ".join(f"{c:>14s}" for c in columns[1:])
    print(f"\n{case.name}: {len(rows)} runs on {args.ranks} rank(s); error = {case.reference.measure}")
    print(header)
    front = pareto(rows)
    for r in sorted(rows, key=lambda r: r["wall_s"]):
        print(" ".join(f"{r[c]:>14.4g}" if isinstance(r[c], float) else f"{r[c]!s:>14s}"
                       for c in columns[1:]) + ("  *" if r in front else ""))
    print("\nPareto front (* above), fastest first:")
    for r in sorted(front, key=lambda r: r["wall_s"]):
        print(f"  {r['wall_s']:7.1f} s  error {r['error']:.4g}  " +
              " ".join(f"{key}={r[key]}" for key in vary))
    if failed:
        print(f"\n{len(failed)} runs stopped with a diagnosis (error = inf in the CSV):")
        for r in failed:
            print("  " + " ".join(f"{key}={r[key]}" for key in vary) + f" at step {r['steps']}")
    orders = convergence([r for r in rows if not any(
        all(f[k] == r[k] for k in vary if k != DP) for f in failed)], vary, values)
    if orders:
        print("\nobserved convergence in dp:")
        print("\n".join(orders))
    plot(rows, vary, args.marker_key, out / "accuracy_cost.png")
    print(f"\nwrote {out / 'accuracy_cost.csv'} and {out / 'accuracy_cost.png'}")


if __name__ == "__main__":
    main()
