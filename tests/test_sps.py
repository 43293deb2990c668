"""SPS turbulence, eqs. 124-125 (`parsph.physics.effects.sps`), and the pre-pass that carries its
stress into the pass (`parsph.physics.prepass`), against numbers worked out without the code:

- rigid rotation has no strain: the eddy viscosity and the stress are zero;
- a uniform shear u_x = g y on a regular lattice interior: |S| = sqrt(2 S_ij S_ij) = g, so
  tau_xy / rho = nu_t g with nu_t = (C_s dp)^2 g, tau_xx / rho = -(2/3) C_I dp^2 g^2, and the
  stress is uniform, so eq. 125 (its divergence) is zero there;
- on a jittered cloud with walls and a non-uniform flow, the pre-pass and the pass equal a
  numpy all-pairs evaluation of the SPH velocity gradient, tau and eq. 125;
- a dam break at dp = a/20 with SPS on runs stably, its front inside the experimental band.
"""
from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

import parsph
from parsph.io.tables import read_gauge
from parsph.kernels import get_kernel
from parsph.neighbours import build_grid
from parsph.particles import BOUNDARY, FLUID
from parsph.physics.effects import enabled
from parsph.physics.forces import build_pass
from parsph.physics.prepass import build_pre_pass
from parsph.setup import build_particles
from parsph.validation import experimental_band, front_arrival_times, read_columns

from .conftest import DATA, ROOT, run_pass

KERNEL = "cubic"
K = get_kernel(KERNEL)
DP = 0.01
H = 1.3 * DP
RHO0 = 1000.0
CS, CI = 0.12, 0.00066
SPS = ("sps", "smagorinsky", (CS, CI, DP))
MOMENTUM = ("momentum", "eq84", ())


def lattice(n):
    side = (np.arange(n) - (n - 1) / 2) * DP
    x = np.stack(np.meshgrid(side, side, indexing="ij"), -1).reshape(-1, 2)
    return x, np.full(len(x), RHO0), np.full(len(x), RHO0 * DP * DP)


def interior(x, depth=1):
    """Rows at least ``depth`` supports inside the lattice."""
    return np.all(np.abs(x) <= np.abs(x).max() - 1.05 * depth * K.support * H, axis=1)


def stress(x, v, rho, m, kind):
    """The pre-pass output tau / rho^2 (xx yy zz xy xz yz), in the caller's row order."""
    order, grid = build_grid(x, K.support * H)
    x_s, v_s, rho_s, m_s = (np.ascontiguousarray(a[order]) for a in (x, v, rho, m))
    out = np.full((len(x), 6), np.nan)
    build_pre_pass(2, KERNEL, H, (MOMENTUM, SPS))(x_s, v_s, rho_s, m_s, kind[order], grid.shape,
                                                  grid.cell_start, (out,))
    result = np.empty_like(out)
    result[order] = out
    return result


def accelerations(x, v, rho, m, kind):
    """dv/dt of the pass with SPS (pressure zero), the pre-pass output handed to it."""
    tau = stress(x, v, rho, m, kind)
    fp = build_pass(2, KERNEL, H, (MOMENTUM, SPS))
    order, _ = build_grid(x, K.support * H)

    def with_pre(*args):
        fp(*args, None, (np.ascontiguousarray(tau[order]),))
    n = len(x)
    return run_pass(with_pre, x, v, rho, m, np.zeros(n), np.full(n, 20.0), kind, np.zeros(2),
                    K.support * H)[0]


def test_rigid_rotation_has_no_eddy_viscosity():
    x, rho, m = lattice(21)
    v = 3.0 * np.stack([-x[:, 1], x[:, 0]], 1)
    tau = stress(x, v, rho, m, np.zeros(len(x), np.int8))
    inside = interior(x)
    assert np.abs(tau[inside]).max() < 1e-15


def test_uniform_shear_eddy_viscosity_and_no_divergence():
    x, rho, m = lattice(25)
    g = 4.0
    v = np.zeros_like(x)
    v[:, 0] = g * x[:, 1]
    kind = np.zeros(len(x), np.int8)
    tau = stress(x, v, rho, m, kind)
    inside = interior(x)
    assert inside.sum() > 100
    # The lattice's SPH gradient of a linear field is mu times the exact one, mu = sum_j V_j
    # (y_j - y_i) dW/dy_i (1.0106 here: the cubic spline at h = 1.3 dp); so is |S|.
    offsets = np.array([(a, b) for a in range(-3, 4) for b in range(-3, 4) if a or b]) * DP
    r = np.linalg.norm(offsets, axis=1)
    mu = -np.sum(DP * DP * K.dwdr(r, H, 2) / r * offsets[:, 1] ** 2 * (r < K.support * H))
    strain = mu * g                             # |S| = sqrt(2 S_ij S_ij), S_xy = mu g / 2
    nu_t = tau[inside, 3] * RHO0 / strain       # tau_xy / rho = nu_t * 2 S_xy
    np.testing.assert_allclose(nu_t, (CS * DP) ** 2 * strain, rtol=1e-12)
    np.testing.assert_allclose(tau[inside, 0] * RHO0, -2 / 3 * CI * DP ** 2 * strain ** 2,
                               rtol=1e-12)
    assert abs(mu - 1.0) < 0.02
    a = accelerations(x, v, rho, m, kind)
    scale = np.abs(tau).max() * np.abs(m).max() * K.support / H ** 3    # one pair's term
    uniform = interior(x, 2)                    # all neighbours with the interior's stress
    assert uniform.sum() > 50
    assert np.abs(a[uniform]).max() < 1e-10 * scale
    assert np.abs(a[~inside]).max() > 1e-3 * scale      # the lattice's edges do feel it


def brute_force(x, v, rho, m, kind):
    """numpy all pairs: S_i from grad u_i = sum_j V_j (u_j - u_i) (x) grad_i W_ij, tau / rho^2
    (zero on walls), and eq. 125 for the fluid rows."""
    n = len(x)
    d = x[:, None, :] - x[None, :, :]
    r = np.linalg.norm(d, axis=-1)
    near = (r > 0) & (r < K.support * H) & ~((kind[:, None] == BOUNDARY) & (kind[None, :] == BOUNDARY))
    dwdr = np.where(near, K.dwdr(np.where(near, r, 1.0), H, 2), 0.0)
    grad = dwdr[..., None] * d / np.where(near, r, 1.0)[..., None]           # grad_i W_ij
    du = v[None, :, :] - v[:, None, :]
    gu = np.einsum("j,ija,ijb->iab", m / rho, du, grad)
    s = 0.5 * (gu + gu.transpose(0, 2, 1))
    norm = np.sqrt(2.0 * np.einsum("iab,iab->i", s, s))
    nu_t = (CS * DP) ** 2 * norm
    iso = 2 / 3 * (nu_t * np.trace(s, axis1=1, axis2=2) + CI * DP ** 2 * norm ** 2)
    tau = (2 * nu_t[:, None, None] * s - iso[:, None, None] * np.eye(2)) / rho[:, None, None]
    tau[kind == BOUNDARY] = 0.0
    a = np.einsum("j,ijab,ijb->ia", m, tau[:, None] + tau[None, :], grad)   # walls: the fluid's
    packed = np.zeros((n, 6))
    packed[:, 0], packed[:, 1], packed[:, 3] = tau[:, 0, 0], tau[:, 1, 1], tau[:, 0, 1]
    packed[:, 2] = np.where(kind == BOUNDARY, 0.0, -iso / rho)     # zz: only the isotropic part
    return packed, a


def test_cloud_with_walls_matches_all_pairs():
    rng = np.random.default_rng(7)
    x, rho, m = lattice(16)
    x = x + rng.uniform(-0.2, 0.2, x.shape) * DP
    rho = rho * rng.uniform(0.98, 1.02, len(x))
    kind = np.where(x[:, 1] < x[:, 1].min() + 2.5 * DP, BOUNDARY, FLUID).astype(np.int8)
    v = np.stack([np.sin(20 * x[:, 1]) + 3 * x[:, 0] ** 2, np.cos(15 * x[:, 0]) * x[:, 1]], 1)
    v[kind == BOUNDARY] = 0.0
    tau_ref, a_ref = brute_force(x, v, rho, m, kind)
    tau = stress(x, v, rho, m, kind)
    np.testing.assert_allclose(tau, tau_ref, rtol=1e-10, atol=1e-12 * np.abs(tau_ref).max())
    a = accelerations(x, v, rho, m, kind)
    np.testing.assert_allclose(a, a_ref, rtol=1e-9, atol=1e-10 * np.abs(a_ref).max())
    assert np.abs(a_ref[kind == FLUID]).max() > 0


def test_dam_break_with_sps_is_stable_and_in_the_band():
    a = 0.05715
    end = 3.8 / np.sqrt(2 * 9.81 / a)
    case = parsph.load_case(ROOT / "cases" / "dam_break_2d.yaml",
                            [f"particles.dp={a / 20}", f"time.end={end}",
                             "physics.sps.type=smagorinsky", "output.interval=1"])
    assert ("sps", "smagorinsky", (0.12, 0.00066, a / 20)) in \
        enabled(case.physics, build_particles(case)[1])
    with tempfile.TemporaryDirectory() as out:
        parsph.Simulation(case, output=out, quiet=True).run()
        t, front = read_gauge(Path(out) / "gauges" / "front.csv")
    z = [1.5, 2.0, 2.5, 3.0, 3.5]
    data = [read_columns(p) for p in sorted(DATA.glob("mm1952_front_n2_2_*.csv"))]
    arrival = front_arrival_times(t, front, a, z)
    band = experimental_band(data, z, widen=0.1)
    assert np.all((band[:, 0] <= arrival) & (arrival <= band[:, 1])), (arrival, band)
