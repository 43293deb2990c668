"""``parsph probe`` and the particle interpolation methods it shares with the gauges.

Checked against numbers known without parsph: a linear field sampled from a jittered particle
cloud (MLS exact, Shepard biased at the edge, RBF through the particle values), and the
hydrostatic pressure of the still-water tank's first snapshot (eq. 89's density gives the Tait
pressure rho0 g (H - y) to the compressibility's small share).
"""
import numpy as np
import pytest

import parsph
from parsph.cli import EXIT_CASE_ERROR, main
from parsph.interpolate.particles import sample
from parsph.kernels import get_kernel
from parsph.probe import grid_points, line_points

from .conftest import ROOT

DP = 0.01


@pytest.fixture(scope="module")
def cloud():
    rng = np.random.default_rng(3)
    g = np.arange(0.0, 0.3, DP)
    x = np.stack(np.meshgrid(g, g, indexing="ij"), -1).reshape(-1, 2)
    x += rng.uniform(-0.2, 0.2, x.shape) * DP
    return x, np.full(len(x), DP * DP)


def linear(x):
    return 2.0 + 3.0 * x[:, 0] + 5.0 * x[:, 1]


def test_mls_is_exact_for_a_linear_field_and_shepard_is_not(cloud):
    x, vol = cloud
    kernel = get_kernel("cubic")
    pts = np.array([[0.15, 0.15], [0.02, 0.1], [0.29, 0.29]])   # interior, near an edge, corner
    mls = sample("mls", x, linear(x), vol, kernel, 1.3 * DP, pts)
    np.testing.assert_allclose(mls, linear(pts), rtol=1e-10)
    shepard = sample("shepard", x, linear(x), vol, kernel, 1.3 * DP, pts)
    assert abs(shepard[0] - linear(pts[:1])[0]) < 0.02                 # fine inside
    assert abs(shepard[2] - linear(pts[2:])[0]) > 0.01                 # one-sided at the corner


def test_rbf_passes_through_the_particles(cloud):
    x, vol = cloud
    pick = [40, 450, 800]
    values = np.sin(20 * x[:, 0]) + x[:, 1]
    got = sample("rbf", x, values, vol, get_kernel("cubic"), 1.3 * DP, x[pick])
    np.testing.assert_allclose(got, values[pick], rtol=1e-8)


def test_no_particle_in_reach_gives_nan(cloud):
    x, vol = cloud
    for method in ("shepard", "mls", "rbf"):
        assert np.isnan(sample(method, x, linear(x), vol, get_kernel("cubic"), 1.3 * DP,
                               np.array([[5.0, 5.0]]))[0])


def test_line_and_grid_specs():
    np.testing.assert_allclose(line_points("0,0:1,2:3"), [[0, 0], [0.5, 1], [1, 2]])
    assert grid_points("0,0,0:1,1,1:2,3,4").shape == (24, 3)
    with pytest.raises(ValueError, match="--line"):
        line_points("0,0:1")


@pytest.fixture(scope="module")
def still_water(tmp_path_factory):
    out = tmp_path_factory.mktemp("probe_run")
    case = parsph.load_case(ROOT / "cases" / "hydrostatic_2d.yaml",
                            ["time.max_steps=3", "particles.dp=0.02"])
    parsph.Simulation(case, output=out, quiet=True).run()
    return out, case


@pytest.mark.parametrize("method, tolerance", [("shepard", 0.03), ("mls", 0.01), ("rbf", 0.03)])
def test_probe_gives_hydrostatic_pressure(still_water, tmp_path, capsys, method, tolerance):
    out, case = still_water
    csv = tmp_path / "p.csv"
    code = main(["probe", str(out), "--line", "0.5,0.05:0.5,0.45:9", "--method", method,
                 "--snapshot", "0", "-o", str(csv)])
    assert code == 0 and "wrote 9 rows" in capsys.readouterr().out
    rows = np.genfromtxt(csv, delimiter=",", names=True)
    assert list(rows.dtype.names) == ["time", "step", "point", "x", "y", "pressure"]
    depth = case.geometry[1]["max"][1]
    expected = 1000.0 * 9.81 * (depth - rows["y"])
    assert np.all(np.abs(rows["pressure"] - expected) < tolerance * 1000.0 * 9.81 * depth)


def test_probe_every_snapshot_and_vector_field(still_water, tmp_path):
    out, _ = still_water
    csv = tmp_path / "v.csv"
    assert main(["probe", str(out), "--grid", "0.2,0.1:0.8,0.3:3,2", "--field", "velocity",
                 "-o", str(csv)]) == 0
    rows = np.genfromtxt(csv, delimiter=",", names=True)
    assert rows.dtype.names[-2:] == ("velocity_x", "velocity_y")
    assert len(rows) == 6 * len(list(out.glob("snap_0*.h5"))) and np.all(np.isfinite(rows["velocity_x"]))


def test_probe_errors_are_one_line(still_water, tmp_path, capsys):
    out, _ = still_water
    assert main(["probe", str(out), "--line", "0,0:1,1:5", "--field", "nope"]) == EXIT_CASE_ERROR
    err = capsys.readouterr().err.strip()
    assert err.startswith("parsph: error: --field nope") and "\n" not in err
    assert main(["probe", str(tmp_path), "--line", "0,0:1,1:5"]) == EXIT_CASE_ERROR
    assert "no snapshot" in capsys.readouterr().err
