"""Far-wall pressure of Buchner's dam break, per boundary layout
(cases/dam_break_wall_pressure_2d.yaml).

    python tools/dam_break_pressure.py run --layout mdbc [--divisor 60] [--out runs/dbp]
    python tools/dam_break_pressure.py report runs/dbp [--png docs/dam_break_wall_pressure.png]

``run`` puts at 0.1H, 0.2H and 0.27H: a gauge on the far wall's surface (``on``), one half a
dp inside the wall (``in``; both are wall gauges, `parsph.gauges.on_walls`), and fluid gauges
(Shepard) 1, 1.5 and 3 dp in front of the wall, the offsets a user might choose.  ``report``
prints per layout and height the first impact (T = t sqrt(g/H) where p first reaches 0.3 rho g H),
the peak of each gauge, the largest |on - in| as a share of the peak, and the means over the
run-up T in [3, 4.5] against Buchner's (2002) measurements at 0.2H
(`../shared/data/buchner2002_p_2d_dambreak_pysph.csv`).
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import parsph  # noqa: E402
from parsph.validation import read_columns  # noqa: E402

H, G, RHO0, WALL = 0.6, 9.81, 1000.0, 3.22
HEIGHTS = {"0_1H": 0.1, "0_2H": 0.2, "0_27H": 0.27}
FLUID_OFFSETS = (1.0, 1.5, 3.0)         # dp in front of the wall
RUN_UP = (3.0, 4.5)                     # T window of the run-up after the impact
IMPACT = 0.3                            # p / (rho g H) that marks the first impact (the data's
                                        # noise before it reaches 0.16)
BUCHNER = ROOT.parent / "shared" / "data" / "buchner2002_p_2d_dambreak_pysph.csv"


def gauges(dp: float) -> list[dict]:
    out = []
    for label, share in HEIGHTS.items():
        y = share * H
        out.append({"type": "pressure", "name": f"on_{label}", "position": [WALL, y]})
        out.append({"type": "pressure", "name": f"in_{label}", "position": [WALL + 0.5 * dp, y]})
        out += [{"type": "pressure", "name": f"fluid{s:g}dp_{label}".replace(".", "_"),
                 "position": [WALL - s * dp, y]} for s in FLUID_OFFSETS]
    return out


def run(layout: str, divisor: float, out: Path, end_t: float = 7.0, overrides=()) -> dict:
    """One run of the case at dp = H/divisor with `layout`; returns its summary."""
    dp = H / divisor
    text = yaml.safe_load((ROOT / "cases" / "dam_break_wall_pressure_2d.yaml").read_text())
    text["gauges"] = gauges(dp)
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"case_{layout}.yaml"
    path.write_text(yaml.safe_dump(text))
    end = end_t * math.sqrt(H / G)
    case = parsph.load_case(path, [f"particles.dp={dp}", f"physics.boundary.layout={layout}",
                                   f"time.end={end}", f"output.interval={end / 4}",
                                   *overrides])
    summary = parsph.Simulation(case, output=out / layout, quiet=True).run()
    (out / layout / "settings.json").write_text(json.dumps({"dp": dp, "layout": layout}))
    return summary


def series(folder: Path) -> dict:
    """{gauge name: (T, p/(rho0 g H))} of one run folder."""
    out = {}
    for csv in sorted((folder / "gauges").glob("*.csv")):
        cols = read_columns(csv)
        if csv.stem != "front":
            out[csv.stem] = (cols["time"] * math.sqrt(G / H), cols[csv.stem] / (RHO0 * G * H))
    return out


def impact_time(t, p, level=IMPACT) -> float:
    """The first T at which p reaches ``level`` (NaN if never)."""
    above = np.flatnonzero(p >= level)
    return float(t[above[0]]) if len(above) else math.nan


def window_mean(t, p, window=RUN_UP) -> float:
    pick = (t >= window[0]) & (t <= window[1]) & np.isfinite(p)
    return float(np.mean(p[pick])) if pick.any() else math.nan


def figures(folder: Path) -> dict:
    """Per height: peaks, the largest |on - in| / peak, and run-up means of every gauge."""
    s = series(folder)
    rows = {}
    for label in HEIGHTS:
        t, on = s[f"on_{label}"]
        _, inside = s[f"in_{label}"]
        peak = float(np.nanmax(on))
        rows[label] = {"impact": impact_time(t, on), "peak_on": peak,
                       "peak_in": float(np.nanmax(inside)),
                       "on_in_gap": float(np.nanmax(np.abs(on - inside)) / peak),
                       "mean_on": window_mean(t, on), "mean_in": window_mean(t, inside)}
        for offset in FLUID_OFFSETS:
            tf, pf = s[f"fluid{offset:g}dp_{label}".replace(".", "_")]
            rows[label][f"mean_fluid{offset:g}dp"] = window_mean(tf, pf)
            rows[label][f"peak_fluid{offset:g}dp"] = float(np.nanmax(pf))
    return rows


def buchner() -> tuple[np.ndarray, np.ndarray]:
    cols = read_columns(BUCHNER)
    order = np.argsort(cols["T"])
    return cols["T"][order], cols["p_over_rhogH"][order]


def report(folders: list[Path], png: str | None) -> None:
    tb, pb = buchner()
    print(f"# Buchner (2002) at 0.2H: impact T = {impact_time(tb, pb):.3f}, peak {pb.max():.3f} "
          f"at T = {tb[np.argmax(pb)]:.2f}, run-up mean (T {RUN_UP[0]:g}-{RUN_UP[1]:g}) "
          f"{window_mean(tb, pb):.3f}")
    print("layout   dp/H      height  impact T  peak on  peak in  |on-in|/peak  run-up mean: on "
          "    in  " + "  ".join(f"fluid {s:g} dp" for s in FLUID_OFFSETS))
    for folder in folders:
        settings = json.loads((folder / "settings.json").read_text())
        for label, r in figures(folder).items():
            fluid = "  ".join(f"{r[f'mean_fluid{s:g}dp']:11.3f}" for s in FLUID_OFFSETS)
            print(f"{settings['layout']:8s} 1/{H / settings['dp']:<6.0f} {label:6s} "
                  f"{r['impact']:8.3f} {r['peak_on']:8.3f} {r['peak_in']:8.3f} {r['on_in_gap']:13.4f} "
                  f"{r['mean_on']:14.3f} {r['mean_in']:6.3f}  {fluid}")
    if png:
        plot(folders, tb, pb, png)


def running_mean(t, p, width: float = 0.1):
    """(T, p averaged over a window of ``width`` in T): the impact's acoustic ringing averaged
    out, the window kept whole (no padding at the ends)."""
    step = float(np.median(np.diff(t)))
    n = max(int(round(width / step)), 1)
    return t[n // 2:n // 2 + len(t) - n + 1], np.convolve(np.nan_to_num(p), np.ones(n) / n,
                                                          mode="valid")


def plot(folders, tb, pb, png: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.5, 3.6))
    ax.plot(tb, pb, "k.", ms=4, label="Buchner (2002)")
    for folder in folders:
        layout = json.loads((folder / "settings.json").read_text())["layout"]
        s = series(folder)
        t, p = s["on_0_2H"]
        ax.plot(*running_mean(t, p), lw=1.2, label=f"{layout}: on the wall")
        t, p = s["fluid3dp_0_2H"]
        ax.plot(*running_mean(t, p), lw=0.8, ls="--", label=f"{layout}: Shepard 3 dp off")
    ax.set_xlabel("T = t sqrt(g/H)")
    ax.set_ylabel("p / (rho g H) at 0.2H, mean over dT = 0.1")
    ax.set_xlim(0, 7.4)
    ax.set_ylim(-0.3, 1.6)
    ax.legend(fontsize=7, ncol=2, loc="upper left")
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    print(f"# wrote {png}")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run")
    r.add_argument("--layout", default="mdbc", choices=("lattice", "staggered", "mdbc"))
    r.add_argument("--divisor", type=float, default=60.0, help="dp = H / divisor")
    r.add_argument("--end", type=float, default=7.0, help="end time T = t sqrt(g/H)")
    r.add_argument("--out", default=None, help="folder for the run (default: a temporary one)")
    r.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    p = sub.add_parser("report")
    p.add_argument("folders", nargs="+", help="run folders (`run --out`), or their parent")
    p.add_argument("--png", default=None)
    args = ap.parse_args(argv)
    if args.command == "run":
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(args.out or tmp)
            run(args.layout, args.divisor, out, args.end, args.set)
            report([out / args.layout], None)
        return
    folders = []
    for folder in map(Path, args.folders):
        folders += [folder] if (folder / "settings.json").exists() else \
            sorted(f.parent for f in folder.glob("*/settings.json"))
    report(folders, args.png)


if __name__ == "__main__":
    main()
