"""Shared test helpers: the repo root, the shared validation data, the --long switch."""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
DATA = Path(os.environ.get("PARSPH_DATA", ROOT.parent / "shared" / "data"))


def pytest_addoption(parser):
    parser.addoption("--long", action="store_true", help="run the full-size validation cases")


def pytest_configure(config):
    config.addinivalue_line("markers", "long: full-size checks, run only with --long")


def pytest_collection_modifyitems(config, items):
    if config.getoption("--long"):
        return
    skip = pytest.mark.skip(reason="full-size check: run with --long")
    for item in items:
        if "long" in item.keywords:
            item.add_marker(skip)


def read_data(name: str) -> dict:
    """Columns of a shared CSV (``#`` lines are its citation) as float arrays."""
    path = DATA / name
    if not path.exists():
        pytest.skip(f"validation data {path} not found (set PARSPH_DATA)")
    rows = [line.strip() for line in path.read_text().splitlines() if line and not line.startswith("#")]
    header = rows[0].split(",")
    values = np.array([[float(v) for v in r.split(",")] for r in rows[1:]])
    return {h: values[:, k] for k, h in enumerate(header)}


def run_pass(fp, x, v, rho, m, p, cs, kind, gravity, cell):
    """Sort by cell, run a compiled force pass, return (a, drhodt, phimax) in the caller's row
    order.  The outputs start as NaN: the pass must overwrite every one it computes."""
    from parsph.neighbours import build_grid
    x = np.asarray(x, float)
    n = len(x)
    order, grid = build_grid(x, cell)
    assert grid.size == cell
    cols = [np.ascontiguousarray(np.asarray(arr)[order]) for arr in (x, v, rho, m, p, cs)]
    kind_s = np.ascontiguousarray(np.asarray(kind, dtype=np.int8)[order])
    a = np.full((n, x.shape[1]), np.nan)
    drhodt = np.full(n, np.nan)
    phimax = np.full(n, np.nan)
    fp(*cols, kind_s, grid.origin, grid.shape, grid.cell_start, np.asarray(gravity, float),
       a, drhodt, phimax)
    inv = np.empty_like(order)
    inv[order] = np.arange(n)
    return a[inv], drhodt[inv], phimax[inv]
