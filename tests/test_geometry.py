"""Geometry primitives (parsph.geometry) and the particle set built from a case (parsph.setup)."""
import numpy as np
import pytest

import parsph
from parsph import geometry
from parsph.particles import BOUNDARY, FLUID
from parsph.setup import build_particles

TOL = 1e-9


def _nearest(a, b):
    """Distance from each point of ``a`` to its nearest point of ``b`` (brute force, small sets)."""
    return np.sqrt(((a[:, None, :] - b[None, :, :]) ** 2).sum(axis=2)).min(axis=1)


def _axis_values(points, d):
    return np.unique(np.round(points[:, d], 9))


def _case(geometry_items, dp, dim=2, **physics):
    return parsph.load_case({"dimension": dim, "particles": {"dp": dp}, "time": {"end": 0.1},
                             "physics": physics, "geometry": geometry_items})


# ----------------------------------------------------------------------------- lattice
def test_lattice_2d_counts_and_spacing():
    dp = 0.1
    pts = geometry.lattice([0.0, 0.0], [1.0, 0.5], dp)
    assert pts.shape == (50, 2)
    xs, ys = _axis_values(pts, 0), _axis_values(pts, 1)
    np.testing.assert_allclose(xs, 0.05 + dp * np.arange(10), atol=TOL)
    np.testing.assert_allclose(ys, 0.05 + dp * np.arange(5), atol=TOL)
    np.testing.assert_allclose(np.diff(xs), dp, atol=TOL)
    # every point is dp from its nearest neighbour
    d = np.sqrt(((pts[:, None] - pts[None]) ** 2).sum(axis=2))
    np.fill_diagonal(d, np.inf)
    np.testing.assert_allclose(d.min(axis=1), dp, atol=TOL)


def test_lattice_3d_counts_and_spacing():
    dp = 0.05
    lo, hi = np.array([-0.1, 0.2, 0.0]), np.array([0.1, 0.35, 0.4])
    pts = geometry.lattice(lo, hi, dp)
    assert pts.shape == (4 * 3 * 8, 3)
    for d, n in enumerate((4, 3, 8)):
        np.testing.assert_allclose(_axis_values(pts, d), lo[d] + dp * (np.arange(n) + 0.5), atol=TOL)
    assert np.all(pts > lo) and np.all(pts < hi)


def test_lattice_rounds_to_whole_cells_and_offset_zero():
    # 1.04 / 0.1 rounds to 10 cells, 1.06 / 0.1 to 11
    assert len(geometry.lattice([0.0, 0.0], [1.04, 0.1], 0.1)) == 10
    assert len(geometry.lattice([0.0, 0.0], [1.06, 0.1], 0.1)) == 11
    # offset 0: the nodes, both ends included
    pts = geometry.lattice([0.0, 0.0], [0.3, 0.2], 0.1, offset=0.0)
    assert pts.shape == (4 * 3, 2)
    np.testing.assert_allclose(_axis_values(pts, 0), [0.0, 0.1, 0.2, 0.3], atol=TOL)
    # an empty box gives no points
    assert len(geometry.lattice([0.0, 0.0], [0.0, 0.3], 0.1)) == 0


# ----------------------------------------------------------------------------- tank, lattice layout
def test_tank_2d_lattice_count_formula():
    # inner 10 x 5 cells, 3 layers: floor (10 + 2*3) * 3 + walls 2 * 3 * 5 = 78
    dp, nx, nz, L = 0.1, 10, 5, 3
    b = geometry.tank([0.0, 0.0], [nx * dp, nz * dp], dp, "lattice", L)
    assert len(b) == (nx + 2 * L) * L + 2 * L * nz == 78
    assert len(np.unique(np.round(b, 9), axis=0)) == len(b)
    for layers in (1, 2, 4):
        b = geometry.tank([0.0, 0.0], [nx * dp, nz * dp], dp, "lattice", layers)
        assert len(b) == (nx + 2 * layers) * layers + 2 * layers * nz


def test_tank_3d_lattice_count_formula():
    # inner nx x ny x nz cells, L layers: floor (nx+2L)(ny+2L) L, walls ((nx+2L)(ny+2L) - nx ny) nz
    dp, nx, ny, nz, L = 0.1, 4, 3, 2, 2
    b = geometry.tank([0.0, 0.0, 0.0], [nx * dp, ny * dp, nz * dp], dp, "lattice", L)
    floor = (nx + 2 * L) * (ny + 2 * L) * L
    walls = ((nx + 2 * L) * (ny + 2 * L) - nx * ny) * nz
    assert floor + walls == 200
    assert len(b) == floor + walls
    assert len(np.unique(np.round(b, 9), axis=0)) == len(b)


@pytest.mark.parametrize("dim", [2, 3])
def test_tank_lattice_spacing_to_fluid_and_nothing_inside(dim):
    dp, L = 0.1, 3
    hi = [0.8, 0.5, 0.6][:dim - 1] + [0.5]
    lo = [0.0] * dim
    fluid_top = 0.3
    items = [{"type": "tank", "min": lo, "max": hi},
             {"type": "fluid_box", "min": lo, "max": hi[:-1] + [fluid_top]}]
    ps, _ = build_particles(_case(items, dp, dim, boundary={"layout": "lattice", "layers": L}))
    x, kind = ps.x, ps.kind
    fluid, bnd = x[kind == FLUID], x[kind == BOUNDARY]
    lo, hi = np.asarray(lo), np.asarray(hi)
    # no boundary particle inside the inner box
    inside = np.all((bnd > lo + TOL) & (bnd < hi - TOL), axis=1)
    assert not inside.any()
    # nearest boundary particle to the fluid is dp away at the floor and at each wall
    up = dim - 1
    faces = {"floor": bnd[:, up] < lo[up]}
    for d in range(up):
        faces[f"wall {d}-"] = (bnd[:, d] < lo[d]) & (bnd[:, up] > lo[up])
        faces[f"wall {d}+"] = (bnd[:, d] > hi[d]) & (bnd[:, up] > lo[up])
    for name, mask in faces.items():
        assert mask.any(), name
        gap = _nearest(bnd[mask], fluid).min()
        assert gap == pytest.approx(dp, abs=TOL), name
    # the boundary is L rows thick under the floor and behind each wall
    assert len(_axis_values(bnd[faces["floor"]], up)) == L
    for d in range(up):
        assert len(_axis_values(bnd[faces[f"wall {d}-"]], d)) == L
        assert len(_axis_values(bnd[faces[f"wall {d}+"]], d)) == L


def test_tank_far_wall_keeps_its_layers_when_dp_does_not_divide_the_width():
    dp, L = 0.1, 3
    items = [{"type": "tank", "min": [0.0, 0.0], "max": [1.03, 0.5]},
             {"type": "fluid_box", "min": [0.0, 0.0], "max": [1.03, 0.3]}]
    ps, _ = build_particles(_case(items, dp, boundary={"layout": "lattice", "layers": L}))
    fluid, bnd = ps.x[ps.kind == FLUID], ps.x[ps.kind == BOUNDARY]
    right = bnd[(bnd[:, 0] > fluid[:, 0].max()) & (bnd[:, 1] > 0)]
    assert len(_axis_values(right, 0)) == L
    assert _nearest(right, fluid).min() == pytest.approx(dp, abs=TOL)


# ----------------------------------------------------------------------------- tank, staggered layout
def test_tank_2d_staggered_rows():
    dp, nx, nz = 0.1, 10, 5
    lo, hi = np.zeros(2), np.array([nx * dp, nz * dp])
    b = geometry.tank(lo, hi, dp, "staggered")
    # floor: row 1 has nx + 4 points (it runs under both walls), row 2 nx + 5 on the nodes;
    # each wall: nz points in each row, row 2 starting one spacing above the bed.
    assert len(b) == (nx + 4) + (nx + 5) + 2 * (nz + nz)
    assert not np.all((b > lo + TOL) & (b < hi - TOL), axis=1).any()
    # floor: rows dp/2 and 3dp/2 below the bed, the second shifted by dp/2 along it
    floor = b[b[:, 1] < 0]
    np.testing.assert_allclose(_axis_values(floor, 1), [-1.5 * dp, -0.5 * dp], atol=TOL)
    row1 = np.sort(floor[np.isclose(floor[:, 1], -0.5 * dp), 0])
    row2 = np.sort(floor[np.isclose(floor[:, 1], -1.5 * dp), 0])
    np.testing.assert_allclose(row1, -1.5 * dp + dp * np.arange(nx + 4), atol=TOL)
    np.testing.assert_allclose(row2, -2 * dp + dp * np.arange(nx + 5), atol=TOL)
    # left and right walls: dp/2 and 3dp/2 behind the surface; heights shifted by dp/2
    for side, sign, surface in (("left", -1, lo[0]), ("right", 1, hi[0])):
        wall = b[(sign * (b[:, 0] - surface) > 0) & (b[:, 1] >= 0)]
        np.testing.assert_allclose(np.sort(np.abs(_axis_values(wall, 0) - surface)),
                                   [0.5 * dp, 1.5 * dp], atol=TOL, err_msg=side)
        near = np.sort(wall[np.isclose(np.abs(wall[:, 0] - surface), 0.5 * dp), 1])
        far = np.sort(wall[np.isclose(np.abs(wall[:, 0] - surface), 1.5 * dp), 1])
        np.testing.assert_allclose(near, dp * (np.arange(nz) + 0.5), atol=TOL, err_msg=side)
        np.testing.assert_allclose(far, dp * np.arange(1, nz + 1), atol=TOL, err_msg=side)
    # the fluid's number density: no two wall particles closer than dp
    d = np.linalg.norm(b[:, None] - b[None], axis=2) + np.eye(len(b))
    assert d.min() > dp * (1 - 1e-9)


def test_tank_3d_staggered_rows():
    dp, nx, ny, nz = 0.1, 4, 3, 2
    lo, hi = np.zeros(3), np.array([nx, ny, nz]) * dp
    b = geometry.tank(lo, hi, dp, "staggered")
    assert not np.all((b > lo + TOL) & (b < hi - TOL), axis=1).any()
    assert len(np.unique(np.round(b / dp, 6), axis=0)) == len(b)
    floor = b[b[:, 2] < 0]
    np.testing.assert_allclose(_axis_values(floor, 2), [-1.5 * dp, -0.5 * dp], atol=TOL)
    assert np.isclose(floor[:, 2], -0.5 * dp).sum() == (nx + 4) * (ny + 4)
    assert np.isclose(floor[:, 2], -1.5 * dp).sum() == (nx + 5) * (ny + 5)
    second = floor[np.isclose(floor[:, 2], -1.5 * dp)]
    # the second row sits on the nodes: shifted by dp/2 along both horizontal axes
    for d in (0, 1):
        frac = np.mod(second[:, d] / dp, 1.0)
        assert np.all(np.minimum(frac, 1 - frac) < 1e-6)
    # corners where two walls meet bring particles no closer than dp/sqrt(2)
    d = np.linalg.norm(b[:, None] - b[None], axis=2) + np.eye(len(b))
    assert d.min() > dp / np.sqrt(2) * (1 - 1e-9)


def test_staggered_fluid_gap_is_one_spacing():
    dp = 0.1
    items = [{"type": "tank", "min": [0.0, 0.0], "max": [1.0, 0.5]},
             {"type": "fluid_box", "min": [0.0, 0.0], "max": [1.0, 0.3]}]
    ps, _ = build_particles(_case(items, dp, boundary={"layout": "staggered"}))
    fluid, bnd = ps.x[ps.kind == FLUID], ps.x[ps.kind == BOUNDARY]
    # the first staggered row is dp/2 behind the wall, the first fluid row dp/2 in front
    assert _nearest(bnd, fluid).min() == pytest.approx(dp, abs=TOL)


# ----------------------------------------------------------------------------- walls
def test_wall_block_removes_overlapping_fluid():
    dp = 0.1
    items = [{"type": "tank", "min": [0.0, 0.0], "max": [1.2, 0.8]},
             {"type": "fluid_box", "min": [0.0, 0.0], "max": [1.2, 0.6]},
             {"type": "wall", "min": [0.4, 0.0], "max": [0.6, 0.3]}]
    ps, _ = build_particles(_case(items, dp))
    fluid, bnd = ps.x[ps.kind == FLUID], ps.x[ps.kind == BOUNDARY]
    assert len(fluid) == 12 * 6 - 2 * 3
    wall = geometry.lattice([0.4, 0.0], [0.6, 0.3], dp)
    assert len(wall) == 6
    # the wall's particles are there, and no fluid particle overlaps the block
    assert _nearest(wall, bnd).max() < TOL
    overlap = np.all((fluid > np.array([0.4, 0.0]) - 0.5 * dp + TOL)
                     & (fluid < np.array([0.6, 0.3]) + 0.5 * dp - TOL), axis=1)
    assert not overlap.any()
    assert _nearest(wall, fluid).min() == pytest.approx(dp, abs=TOL)


def test_wall_block_keeps_fluid_one_spacing_away_regardless_of_round_off():
    dp = 0.1
    items = [{"type": "fluid_box", "min": [0.0, 0.0], "max": [1.2, 0.6]},
             {"type": "wall", "min": [0.7, 0.0], "max": [0.9, 0.3]}]
    ps, _ = build_particles(_case(items, dp))
    assert ps.count(FLUID) == 12 * 6 - 2 * 3


# ----------------------------------------------------------------------------- ids and masses
@pytest.mark.parametrize("dim", [2, 3])
def test_ids_unique_and_masses_uniform(dim):
    dp, rho0 = 0.1, 998.0
    hi = [0.5] * (dim - 1) + [0.4]
    case = parsph.load_case({"dimension": dim, "particles": {"dp": dp, "rho0": rho0},
                             "time": {"end": 0.1},
                             "geometry": [{"type": "tank", "min": [0.0] * dim, "max": hi},
                                          {"type": "fluid_box", "min": [0.0] * dim,
                                           "max": hi[:-1] + [0.2]}]})
    ps, c = build_particles(case)
    assert ps.x.shape == (ps.n, dim)
    assert ps.count(FLUID) == 5 ** (dim - 1) * 2
    assert ps.count(FLUID) + ps.count(BOUNDARY) == ps.n
    assert len(np.unique(ps.id)) == ps.n
    np.testing.assert_array_equal(np.sort(ps.id), np.arange(ps.n))
    np.testing.assert_allclose(ps.m, rho0 * dp ** dim, rtol=1e-14)
    assert c.dim == dim and c.dp == dp and c.h == pytest.approx(1.3 * dp)
