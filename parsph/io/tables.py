"""Plain-text outputs of a run: gauge CSV files and the summary JSON."""
from __future__ import annotations

import json
from pathlib import Path


class GaugeWriter:
    """``OUTPUT/gauges/NAME.csv``: time in the first column, the gauge's value after it."""

    def __init__(self, folder: Path, names: list[str]):
        self.folder = Path(folder) / "gauges"
        self.folder.mkdir(parents=True, exist_ok=True)
        self.files = {}
        for name in names:
            f = open(self.folder / f"{name}.csv", "w")
            f.write(f"time,{name}\n")
            self.files[name] = f

    def write(self, time: float, values: dict) -> None:
        for name, value in values.items():
            self.files[name].write(f"{time:.9g},{value:.9g}\n")

    def flush(self) -> None:
        for f in self.files.values():
            f.flush()

    def close(self) -> None:
        for f in self.files.values():
            f.close()


def read_gauge(path: Path):
    """(times, values) of a gauge CSV as lists of floats."""
    times, values = [], []
    with open(path) as f:
        next(f)
        for line in f:
            t, v = line.split(",")
            times.append(float(t))
            values.append(float(v))
    return times, values


def write_json(path: Path, data: dict) -> None:
    Path(path).write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")
