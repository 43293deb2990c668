"""The modified dynamic boundary condition (English et al. 2021; `parsph.physics.mdbc`), its
first-order corrected interpolation (`parsph.interpolate.corrected`), the wall frame it mirrors
across (`parsph.wall_surface`) and pressure gauges on walls (`parsph.gauges.on_walls`)."""
import numpy as np
import pytest

from parsph import geometry
from parsph.gauges import on_walls
from parsph.interpolate.corrected import corrected_at
from parsph.interpolate.particles import sample
from parsph.kernels import get_kernel
from parsph.neighbours import build_grid
from parsph.particles import BOUNDARY, FLUID
from parsph.physics.mdbc import build_mdbc
from parsph.wall_surface import ghost_frame, wall_point

DP, HDX = 0.01, 1.3
H = HDX * DP
KERNEL = get_kernel("cubic")


def half_space(offset=0.5):
    """Fluid particles on the dp lattice in 0 < y < 0.1, |x| < 0.1: a bed at y = 0."""
    ax = (np.arange(-10, 10) + offset) * DP
    ay = (np.arange(0, 10) + 0.5) * DP
    grid = np.stack(np.meshgrid(ax, ay, indexing="ij"), axis=-1).reshape(-1, 2)
    return grid


def linear(x):
    return 2.0 + 30.0 * x[:, 0] - 50.0 * x[:, 1]


@pytest.mark.parametrize("point", [[0.0, 0.5 * DP], [0.003, 0.5 * DP], [0.0, 2.5 * DP]])
def test_corrected_sum_reproduces_a_linear_field_beside_a_wall(point):
    """Half the support empty: the corrected sum gives the field and its gradient exactly;
    Shepard's sum beside the bed is biased by the field's slope (so the test can tell them
    apart)."""
    x = half_space()
    vol = np.full(len(x), DP * DP)
    value, gradient, corrected = corrected_at(point, x, linear(x), vol, KERNEL, H)
    exact = linear(np.array([point]))[0]
    assert corrected
    assert value == pytest.approx(exact, abs=1e-10)
    assert gradient == pytest.approx([30.0, -50.0], abs=1e-8)
    if point[1] < DP:
        shepard = sample("shepard", x, linear(x), vol, KERNEL, H, np.array([point]))[0]
        assert abs(shepard - exact) > 0.05


def test_corrected_sum_falls_back_to_shepard_with_few_neighbours():
    x = np.array([[0.0, 0.5 * DP], [DP, 0.5 * DP]])
    value, gradient, corrected = corrected_at([0.5 * DP, 0.0], x, np.array([1.0, 3.0]),
                                              np.full(2, DP * DP), KERNEL, H)
    assert not corrected and value == pytest.approx(2.0) and not gradient.any()


TANK = [{"type": "tank", "min": [0.0, 0.0], "max": [0.2, 0.1]},
        {"type": "fluid_box", "min": [0.0, 0.0], "max": [0.1, 0.05]},
        {"type": "wall", "min": [0.15, 0.0], "max": [0.17, 0.03]}]


def frame():
    x, kind, _, item = geometry.build_labelled(TANK, DP, "mdbc", 3)
    return x, kind, item, *ghost_frame(TANK, x, kind, item, DP, 3)


def row_at(x, point):
    return int(np.argmin(np.linalg.norm(x - np.asarray(point), axis=1)))


@pytest.mark.parametrize("point, normal, distance", [
    ([-0.005, 0.045], [1.0, 0.0], 0.005),            # first row of the left wall
    ([0.225, 0.045], [-1.0, 0.0], 0.025),            # third row of the right wall
    ([0.105, -0.015], [0.0, 1.0], 0.015),            # second row under the floor
    ([-0.015, -0.015], [2 ** -0.5, 2 ** -0.5], 0.015 * 2 ** 0.5),   # behind the corner
    ([0.155, 0.025], [0.0, 1.0], 0.005),             # the block's top row
    ([0.155, 0.005], [-1.0, 0.0], 0.005),            # its bottom corner: the floor is no face
])
def test_ghost_frame_mirrors_across_the_wetted_surface(point, normal, distance):
    x, kind, _, normals, distances = frame()
    i = row_at(x, point)
    assert kind[i] == BOUNDARY
    assert normals[i] == pytest.approx(normal) and distances[i] == pytest.approx(distance)


def test_every_boundary_particle_but_the_buried_gets_a_ghost_in_the_tank():
    x, kind, item, normals, distances = frame()
    ghost = x + 2 * distances[:, None] * normals
    wet = (kind == BOUNDARY) & (distances > 0)
    inner = np.all((ghost[wet] > -1e-12) & (ghost[wet] < [0.2 + 1e-12, 0.1 + 1e-12]), axis=1)
    assert inner.all()
    floor_under_block = (kind == BOUNDARY) & (item == 0) & (x[:, 0] > 0.15) & (x[:, 0] < 0.17)
    assert floor_under_block.any()      # mirrored into the block: no fluid there, rho0 kept
    assert np.all(distances[(kind == BOUNDARY) & ~floor_under_block] > 0)


@pytest.mark.parametrize("given", [[0.0, 0.02], [-0.005, 0.02], [-0.0123, 0.02]])
def test_a_gauge_on_or_in_a_wall_is_moved_to_its_surface(given):
    spot, normal, index = wall_point(TANK, given, DP, 3)
    assert spot == pytest.approx([0.0, 0.02]) and normal == pytest.approx([1.0, 0.0])
    assert index == 0
    placed = on_walls([{"type": "pressure", "name": "p", "position": given}], TANK, DP, 3,
                      set())[0]
    assert placed["at"] == pytest.approx([0.5 * DP, 0.02])


def test_a_gauge_in_the_fluid_stays_where_it_is():
    assert wall_point(TANK, [0.002, 0.02], DP, 3) is None
    placed = on_walls([{"type": "pressure", "name": "p", "position": [0.002, 0.02]}], TANK, DP,
                      3, set())[0]
    assert "surface" not in placed


def test_a_gauge_on_a_moving_body_is_refused():
    from parsph.config import CaseError
    with pytest.raises(CaseError, match=r"gauges\[0\].position.*moving body"):
        on_walls([{"type": "pressure", "name": "p", "position": [0.15, 0.01]}],
                 [dict(item, body="box") for item in TANK], DP, 3, {2})


def bed_scene(velocity):
    """Fluid above a bed (3 boundary rows below y = 0) with a linear density and a uniform
    velocity, sorted into cells: the arrays mDBC reads."""
    fluid = half_space()
    bx = (np.arange(-10, 10) + 0.5) * DP
    by = -(np.arange(3) + 0.5) * DP
    bed = np.stack(np.meshgrid(bx, by, indexing="ij"), axis=-1).reshape(-1, 2)
    x = np.concatenate([fluid, bed])
    kind = np.concatenate([np.zeros(len(fluid)), np.ones(len(bed))]).astype(np.int8)
    rho = np.where(kind == FLUID, 1000.0 + 300.0 * (0.1 - x[:, 1]), 1000.0)
    v = np.where(kind[:, None] == FLUID, velocity, 0.0)
    normal = np.where(kind[:, None] == BOUNDARY, [0.0, 1.0], 0.0)
    distance = np.where(kind == BOUNDARY, -x[:, 1], 0.0)
    order, grid = build_grid(x, 2 * H * 1.1)
    fields = [a[order] for a in (x, v, rho, kind, normal, distance)]
    return fields, grid


@pytest.mark.parametrize("slip, expected", [("wall", [0.0, 0.0]), ("no_slip", [-0.3, 0.0]),
                                            ("free_slip", [0.3, 0.0])])
def test_mdbc_extrapolates_the_fluid_density_and_mirrors_the_velocity(slip, expected):
    """Boundary density = the fluid's linear density field continued to each row (exact for
    the corrected sum, far inside the bed's width where supports are whole along x); the
    tangential velocity reversed (no slip) or kept (free slip), the normal one the wall's."""
    (x, v, rho, kind, normal, distance), g = bed_scene([0.3, 0.1])
    m = np.full(len(x), 1000.0 * DP * DP)
    m[kind == FLUID] = rho[kind == FLUID] * DP * DP          # uniform volumes dp^2
    update = build_mdbc(2, "cubic", H, slip, False)
    fallbacks = update(x, v, rho, m, kind, normal, distance, np.zeros(0, np.int64), g.origin,
                       g.shape, g.cell_start, g.size, 1000.0)
    assert fallbacks == 0
    middle = (kind == BOUNDARY) & (np.abs(x[:, 0]) < 0.06)
    assert rho[middle] == pytest.approx(1000.0 + 300.0 * (0.1 - x[middle, 1]), rel=1e-12)
    assert v[middle] == pytest.approx(np.tile(expected, (middle.sum(), 1)), abs=1e-12)
