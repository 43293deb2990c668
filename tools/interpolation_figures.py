"""Figures 1-10 of the reference's section 2 (numerical interpolation), a 2D accuracy-versus-cost
table of every scattered-data method in parsph.interpolate, and the quadratic MLS rate.

    NUMBA_NUM_THREADS=1 .venv/bin/python tools/interpolation_figures.py OUTDIR \\
        [--sizes 100 1000 10000] [--skip-figures] [--skip-table]

Figures (OUTDIR/figure_NN.png; the reference has no Figure 3 to regenerate, it is quoted
from Morse et al.):
  1  Example 1's four points, their cubic collocation polynomial and 2 exp(-x) cos x on 0..3.
  2  The same on -1..8: outside the data the cubic leaves the function.
  4  Reciprocal multiquadric (c = 1.5) through Example 2's eleven points, with the generating
     function 3 cos(2 pi x / 3) (the text's "3 sin" is a slip, see tests/interpolate/test_rbf.py).
  5  log10 RMS error against c, multiquadric Kansa collocation of Laplace's equation with
     u = e^x sin y on the unit square (11 x 11 nodes, interior jittered by 0.3 spacings, seed 1,
     error on a 41 x 41 grid), as in tests/interpolate/test_kansa.py.
  6  The same for the reciprocal multiquadric.
  7  Wendland's 1D compactly supported RBF (eq. 17), h = 1.
  8  The cubic spline weighting function (eq. 32), h = 1.
  9  Linear and quadratic MLS (eq. 32 weight, h = 0.51) through Example 2's data (Example 3).
 10  Quadratic MLS for several h, and the mean squared error against 3 cos(2 pi x / 3) on a grid
     over the data's range as a function of h, for the linear and quadratic bases.

Table (printed and written to OUTDIR/interpolation_cost.csv): Franke's function sampled at N
uniform random nodes of the unit square (seed 0), evaluated at 2500 uniform random points of
[0.05, 0.95]^2 (seed 1); seconds = build + evaluate, numba compiled beforehand.  Each method
runs in a forked child process, stopped after TIME_LIMIT_S; a failure or a stop is shown in
the table's note column.  The dense solves use numpy's LAPACK with its default thread count.
"""
from __future__ import annotations

import argparse
import csv
import multiprocessing
import pathlib
import sys
import time
import warnings

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from parsph.interpolate import mls
from parsph.interpolate.mls import MLS, Shepard
from parsph.interpolate.polynomial import PolynomialFit
from parsph.interpolate.rbf import (
    RBF,
    KansaLaplace,
    WendlandRBF,
    unit_square_nodes,
    wendland,
)
from parsph.kernels import get_kernel

EXAMPLE_1_X = np.array([0.0, 1.0, 2.0, 3.0])
EXAMPLE_1_Y = np.array([2.0, 0.3975, -0.1126, -0.0986])
EXAMPLE_2_X = np.array([0.2, 0.38, 1.07, 1.29, 1.84, 2.31, 3.12, 3.46, 4.12, 4.32, 4.84])
EXAMPLE_2_Y = np.array([3.00, 2.10, -1.86, -2.71, -2.29, 0.39, 2.91, 1.73, -2.11, -2.79, -2.25])
EXAMPLE_2_GRID = np.linspace(0.2, 4.84, 465)  # the data's range, step 0.01
KANSA_GRID = np.stack(np.meshgrid(np.linspace(0, 1, 41), np.linspace(0, 1, 41)), axis=-1).reshape(-1, 2)

POLYNOMIAL_DEGREE = 6  # 28 monomials: still over-determined at N = 100
WENDLAND_H = 4.0       # support radius in mean spacings: ~pi 4^2 = 50 nodes per row
MLS_H = 1.3            # in mean spacings: ~4 pi 1.3^2 = 21 nodes within the 2h support
TIME_LIMIT_S = 120.0


def example_1_function(x):
    return 2.0 * np.exp(-x) * np.cos(x)


def example_2_function(x):
    return 3.0 * np.cos(2.0 * np.pi * x / 3.0)


def harmonic(p):
    """u = e^x sin y, the exact solution of the Kansa problem."""
    return np.exp(p[:, 0]) * np.sin(p[:, 1])


def franke(p):
    """Franke's (1979) test function on the unit square."""
    x, y = 9.0 * p[:, 0], 9.0 * p[:, 1]
    return (0.75 * np.exp(-((x - 2) ** 2 + (y - 2) ** 2) / 4) + 0.75 * np.exp(-((x + 1) ** 2) / 49 - (y + 1) / 10)
            + 0.5 * np.exp(-((x - 7) ** 2 + (y - 3) ** 2) / 4) - 0.2 * np.exp(-((x - 4) ** 2) - (y - 7) ** 2))


def quiet_mls(nodes, values, h, degree, points):
    """MLS at the points, its 'NaN where undefined' warning silenced (callers count the NaNs)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return MLS(nodes, values, h, degree=degree)(points)


def save(fig, ax, outdir, number, title):
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    path = outdir / f"figure_{number:02d}.png"
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def polynomial_figure(outdir, number, lo, hi, what):
    fit = PolynomialFit.collocation(EXAMPLE_1_X, EXAMPLE_1_Y)
    x = np.linspace(lo, hi, 400)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(x, example_1_function(x), "b-", label=r"exact $2e^{-x}\cos x$")
    ax.plot(x, fit(x), "r-", label="cubic collocation fit")
    ax.plot(EXAMPLE_1_X, EXAMPLE_1_Y, "bo", label="Example 1 points")
    ax.set(xlabel="x", ylabel="y")
    ax.legend()
    a = fit.coefficients
    return save(fig, ax, outdir, number, f"Fig. {number}: {what}\n"
                f"$y_p = {a[0]:.4f} {a[1]:+.4f}x {a[2]:+.4f}x^2 {a[3]:+.4f}x^3$")


def rmq_figure(outdir):
    fit = RBF(EXAMPLE_2_X, EXAMPLE_2_Y, kind="reciprocal_multiquadric", c=1.5)
    fine = np.linspace(0.0, 5.0, 101)
    line = np.linspace(0.0, 5.0, 400)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(line, example_2_function(line), "k-", label=r"$3\cos(2\pi x/3)$")
    ax.plot(fine, fit(fine), "r+", label="RMQ interpolant")
    ax.plot(EXAMPLE_2_X, EXAMPLE_2_Y, "bx", markersize=12, mew=2, label="Example 2 data")
    ax.set(xlabel="x", ylabel="y", ylim=(-3.5, 5.5))
    ax.legend(loc="upper center", ncol=2, fontsize=8)
    return save(fig, ax, outdir, 4, "Fig. 4: reciprocal multiquadric fit (c = 1.5) to Example 2's data")


def kansa_figure(outdir, number, kind, label):
    interior, boundary = unit_square_nodes(11, jitter=0.3, seed=1)
    shape_parameters = np.geomspace(0.1, 5.0, 40)
    log_rms = [np.log10(np.sqrt(np.mean(
        (KansaLaplace(interior, boundary, harmonic(boundary), kind, c)(KANSA_GRID) - harmonic(KANSA_GRID)) ** 2)))
        for c in shape_parameters]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.semilogx(shape_parameters, log_rms, "o-", markersize=3)
    ax.set(xlabel="c", ylabel="log10(RMS error)")
    best = int(np.argmin(log_rms))
    return save(fig, ax, outdir, number, f"Fig. {number}: log10 RMS error vs c, {label}\n"
                f"Kansa solution of Laplace's eq., $u = e^x \\sin y$, 11 x 11 nodes\n"
                f"(least {log_rms[best]:.2f} at c = {shape_parameters[best]:.2f})")


def weight_figure(outdir, number, r, w, title):
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(r, w, "b-")
    ax.set(xlabel="r", ylabel="W")
    return save(fig, ax, outdir, number, title)


def mls_example_figure(outdir):
    points = np.linspace(0.2, 4.84, 59)
    line = np.linspace(0.0, 5.0, 400)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(line, example_2_function(line), "k-", label=r"$3\cos(2\pi x/3)$")
    ax.plot(EXAMPLE_2_X, EXAMPLE_2_Y, "bo", mfc="none", markersize=9, label="Example 2 data")
    for degree, style in ((1, "g*"), (2, "r*")):
        mse = np.mean((quiet_mls(EXAMPLE_2_X, EXAMPLE_2_Y, 0.51, degree, EXAMPLE_2_GRID)
                       - example_2_function(EXAMPLE_2_GRID)) ** 2)
        ax.plot(points, quiet_mls(EXAMPLE_2_X, EXAMPLE_2_Y, 0.51, degree, points), style,
                label=f"MLS degree {degree} (MSE {mse:.4f})")
    ax.set(xlabel="x", ylabel="y", ylim=(-3.5, 5.5))
    ax.legend(loc="upper center", ncol=2, fontsize=8)
    return save(fig, ax, outdir, 9, "Fig. 9: MLS fit to Example 2's data, cubic spline weight, h = 0.51\n"
                "(MSE against the function on a 0.01 grid over the data's range)")


def mls_h_figure(outdir):
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
    left.plot(EXAMPLE_2_GRID, example_2_function(EXAMPLE_2_GRID), "k-", label=r"$3\cos(2\pi x/3)$")
    left.plot(EXAMPLE_2_X, EXAMPLE_2_Y, "bo", mfc="none", markersize=9, label="data")
    for h in (0.5, 0.8, 1.2, 2.0):
        left.plot(EXAMPLE_2_GRID, quiet_mls(EXAMPLE_2_X, EXAMPLE_2_Y, h, 2, EXAMPLE_2_GRID), label=f"h = {h}")
    left.set(xlabel="x", ylabel="y", title="quadratic MLS, several h")
    left.legend(fontsize=8, loc="lower left")
    left.grid(alpha=0.3)
    hs = np.round(np.arange(0.30, 2.001, 0.02), 2)
    for degree in (1, 2):
        errors = np.array([np.mean((quiet_mls(EXAMPLE_2_X, EXAMPLE_2_Y, h, degree, EXAMPLE_2_GRID)
                                    - example_2_function(EXAMPLE_2_GRID)) ** 2) for h in hs])
        right.semilogy(hs, errors, "o-", markersize=3, label=f"degree {degree}")  # NaN (undefined) left out
    right.set(xlabel="h", ylabel="mean squared error")
    right.legend()
    return save(fig, right, outdir, 10, "Fig. 10: MSE against the function vs h\n"
                "(h where every grid point has enough nodes in reach)")


def figures(outdir):
    q = np.linspace(-3.0, 3.0, 601)
    r = np.linspace(-1.5, 1.5, 601)
    return [
        polynomial_figure(outdir, 1, 0.0, 3.0, "cubic through Example 1's four points"),
        polynomial_figure(outdir, 2, -1.0, 8.0, "the same cubic in an extended range"),
        rmq_figure(outdir),
        kansa_figure(outdir, 5, "multiquadric", "multiquadric"),
        kansa_figure(outdir, 6, "reciprocal_multiquadric", "reciprocal multiquadric"),
        weight_figure(outdir, 7, r, wendland(r, 1.0, 1), r"Fig. 7: Wendland 1D RBF (eq. 17), "
                      r"$(1-r/h)^3(3r/h+1)$, h = 1"),
        weight_figure(outdir, 8, q, get_kernel("cubic").value(np.abs(q), 1.0, 1),
                      "Fig. 8: cubic spline weighting function (eq. 32), h = 1"),
        mls_example_figure(outdir),
        mls_h_figure(outdir),
    ]


# Shape parameters follow the mean node spacing dp = 1/sqrt(N), so every basis keeps the same
# width in nodes as N grows: (reciprocal) multiquadric c = dp (a length); Gaussian c = 0.5/dp
# (an inverse length: exp(-(r / 2dp)^2)): c = 1/dp is too narrow for the gaps between random
# nodes (RMS error 0.08 at N = 1000, 0.002 with 0.5/dp); the thin plate spline has no parameter.
METHODS = {
    f"polynomial LS degree {POLYNOMIAL_DEGREE}": lambda nodes, u, dp: PolynomialFit(nodes, u, POLYNOMIAL_DEGREE),
    "RBF multiquadric c=dp": lambda nodes, u, dp: RBF(nodes, u, "multiquadric", c=dp),
    "RBF reciprocal MQ c=dp": lambda nodes, u, dp: RBF(nodes, u, "reciprocal_multiquadric", c=dp),
    "RBF gaussian c=0.5/dp": lambda nodes, u, dp: RBF(nodes, u, "gaussian", c=0.5 / dp),
    "RBF thin plate": lambda nodes, u, dp: RBF(nodes, u, "thin_plate"),
    f"Wendland sparse h={WENDLAND_H:g}dp": lambda nodes, u, dp: WendlandRBF(nodes, u, WENDLAND_H * dp),
    f"MLS linear h={MLS_H:g}dp": lambda nodes, u, dp: MLS(nodes, u, MLS_H * dp, degree=1),
    f"MLS quadratic h={MLS_H:g}dp": lambda nodes, u, dp: MLS(nodes, u, MLS_H * dp, degree=2),
    f"Shepard h={MLS_H:g}dp": lambda nodes, u, dp: Shepard(nodes, u, MLS_H * dp),
}


def measure(method, n):
    """(rms error, max error, seconds, note) of one method on N nodes of Franke's function."""
    nodes = np.random.default_rng(0).random((n, 2))
    points = np.random.default_rng(1).uniform(0.05, 0.95, (2500, 2))
    start = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        approx = METHODS[method](nodes, franke(nodes), 1.0 / np.sqrt(n))(points)
    seconds = time.perf_counter() - start
    error = np.abs(approx - franke(points))
    undefined = int(np.isnan(error).sum())
    note = f"{undefined} of {len(points)} points undefined (left out)" if undefined else ""
    return float(np.sqrt(np.nanmean(error ** 2))), float(np.nanmax(error)), seconds, note


def _child(conn, method, n):
    try:
        conn.send(measure(method, n))
    except (ValueError, np.linalg.LinAlgError, MemoryError) as exc:
        conn.send(f"failed: {exc}")
    conn.close()


def measure_limited(method, n):
    """measure() in a forked child (numba code already compiled in the parent), stopped after TIME_LIMIT_S."""
    ctx = multiprocessing.get_context("fork")
    receive, send = ctx.Pipe(duplex=False)
    child = ctx.Process(target=_child, args=(send, method, n))
    child.start()
    send.close()
    try:
        result = receive.recv() if receive.poll(TIME_LIMIT_S) else f"stopped after {TIME_LIMIT_S:.0f} s"
    except EOFError:
        result = "failed: the process died (out of memory?)"
    child.terminate()
    child.join()
    return result if isinstance(result, tuple) else (None, None, None, result)


def cost_table(outdir, sizes):
    tiny = np.random.default_rng(2).random((50, 2))
    quiet_mls(tiny, tiny[:, 0], 0.3, 2, tiny[:5])  # compile the numba MLS loop before timing
    print(f"\nFranke's function, N uniform random nodes in [0, 1]^2 (seed 0), dp = 1/sqrt(N); errors at "
          f"2500 uniform random points in [0.05, 0.95]^2 (seed 1);\nseconds = build + evaluate; "
          f"dense RBF solves use LAPACK's default threads; limit {TIME_LIMIT_S:.0f} s per run.\n"
          "Cubic splines (CubicSpline1D) are 1D only: left out of this 2D table.\n")
    print(f"{'method':30s} {'N':>6s} {'rms_error':>10s} {'max_error':>10s} {'seconds':>9s}  note")
    rows = []
    for method in METHODS:
        for n in sizes:
            rms, worst, seconds, note = measure_limited(method, n)
            rows.append((method, n, rms, worst, seconds, note))
            cells = ["-" if v is None else f"{v:.3e}" for v in (rms, worst)]
            print(f"{method:30s} {n:6d} {cells[0]:>10s} {cells[1]:>10s} "
                  f"{'-' if seconds is None else f'{seconds:.3f}':>9s}  {note}", flush=True)
    with open(outdir / "interpolation_cost.csv", "w", newline="") as f:
        out = csv.writer(f)
        out.writerow(["method", "N", "rms_error", "max_error", "seconds", "note"])
        out.writerows(["" if v is None else v for v in row] for row in rows)
    print(f"\nwrote {outdir / 'interpolation_cost.csv'}")


def mls_rate():
    result = mls.benchmark()
    rate = result["evaluations_per_s"]
    print(f"\nquadratic MLS, 2D, {result['n_nodes']:.0e} nodes, {result['n_points']:.0e} points, h = 1.3 dp "
          f"(~{result['mean_neighbours']:.0f} nodes within 2h), one thread: {rate:.3g} evaluations/s "
          f"(target >= 2e5 per core: {'met' if rate >= 2e5 else 'NOT met'})")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("outdir", type=pathlib.Path)
    ap.add_argument("--sizes", type=int, nargs="+", default=[100, 1000, 10000])
    ap.add_argument("--skip-figures", action="store_true")
    ap.add_argument("--skip-table", action="store_true")
    args = ap.parse_args()
    args.outdir.mkdir(parents=True, exist_ok=True)
    if not args.skip_figures:
        for path in figures(args.outdir):
            print(f"wrote {path}")
    if not args.skip_table:
        cost_table(args.outdir, args.sizes)
    mls_rate()


if __name__ == "__main__":
    main()
