"""The damping zone (`parsph.physics.effects.damping`, DualSPHysics' <damping>), against
numbers worked out independently of the code:

- one pass on a lattice at rest pressure: every fluid row's acceleration is exactly
  -lambda s^power factor v with s = clip((x - start).n / L, 0, 1), walls stay at 0, in 2D and
  along an oblique zone in 3D;
- a uniform flow through a box periodic along it, the zone across the flow (free edges across,
  no gravity): each row's velocity decays as exp(-lambda s^power t) (a whole run,
  predictor-corrector and symplectic);
- outside the zone the pass is bit for bit the pass without the effect;
- the case keys: bounds, end == start, end missing, strength x dt above 1, each one line;
  a case without a zone builds the passes it built before.
"""
from __future__ import annotations

import numpy as np
import pytest

import parsph
from parsph.config import CaseError
from parsph.kernels import get_kernel
from parsph.particles import BOUNDARY
from parsph.physics.effects import enabled
from parsph.physics.forces import build_pass, pass_specs
from parsph.plausibility import review

from .conftest import ROOT, run_pass
from .test_force_pass import H, cloud

MOMENTUM = ("momentum", "eq84", ())
ARTIFICIAL = ("artificial_viscosity", "monaghan", (0.5, 1.0, 0.1))
LAMBDA, POWER = 10.0, 2.0


def zone(start, end, strength=LAMBDA, power=POWER, factor=(1.0, 1.0, 1.0)):
    """The effect's spec, as `damping.spec` makes it."""
    start, end = np.pad(start, (0, 3 - len(start))), np.pad(end, (0, 3 - len(end)))
    length = np.linalg.norm(end - start)
    return ("damping", "zone", (*map(float, start), *map(float, (end - start) / length),
                                1.0 / length, strength, power, *map(float, factor)))


def depth(x, start, end):
    """s(x) = clip((x - start) . n / L, 0, 1), n = (end - start)/L."""
    start, end = np.asarray(start), np.asarray(end)
    return np.clip((x - start) @ (end - start) / np.sum((end - start) ** 2), 0.0, 1.0)


def passes(specs, x, v, kind, p=None, gravity=None):
    dim = x.shape[1]
    n = len(x)
    rho, m = np.full(n, 1000.0), np.full(n, 1000.0 * (H / 1.3) ** dim)
    p = np.zeros(n) if p is None else p
    gravity = np.zeros(dim) if gravity is None else gravity
    fp = build_pass(dim, "cubic", H, specs)
    return run_pass(fp, x, v, rho, m, p, np.full(n, 20.0), kind, gravity,
                    get_kernel("cubic").support * H)


@pytest.mark.parametrize("dim", [2, 3])
def test_one_pass_gives_the_relaxation_rate(dim):
    dp = H / 1.3
    side = (np.arange(12) + 0.5) * dp
    x = np.stack(np.meshgrid(*[side] * dim, indexing="ij"), -1).reshape(-1, dim)
    rng = np.random.default_rng(dim)
    v = np.tile(rng.normal(0.0, 0.5, dim), (len(x), 1))   # uniform: no pair term at p = 0
    kind = (rng.random(len(x)) < 0.2).astype(np.int8)
    start = np.array([0.2, 0.1, 0.0])[:dim] * 12 * dp     # oblique in 3D: along (x, z) - y
    end = np.array([0.8, 0.1, 0.0])[:dim] * 12 * dp if dim == 2 else \
        np.array([0.6, -0.3, 0.5]) * 12 * dp
    factor = (1.0, 0.5, 0.25)
    a = passes((MOMENTUM, zone(start, end, factor=factor)), x, v, kind)[0]
    s = depth(x, start, end)
    assert (s == 0).any() and (s == 1).any() and ((s > 0.1) & (s < 0.9)).sum() > 10
    expected = -LAMBDA * s[:, None] ** POWER * np.array(factor[:dim]) * v
    expected[kind == BOUNDARY] = 0.0
    np.testing.assert_allclose(a, expected, rtol=1e-12, atol=1e-15)
    wrong_power = -LAMBDA * s[:, None] * np.array(factor[:dim]) * v
    assert np.abs(wrong_power - expected).max() > 0.1 * np.abs(expected).max()


def test_outside_the_zone_the_pass_is_unchanged_bit_for_bit():
    x, v, rho, m, p, cs, kind = cloud((14, 14), seed=7)
    gravity = np.array([0.0, -9.81])
    specs = (("continuity", "eq75", ()), MOMENTUM, ARTIFICIAL)
    lo, hi = x.min(axis=0), x.max(axis=0)
    middle = 0.5 * (lo + hi)
    fp = build_pass(2, "cubic", H, specs)
    without = run_pass(fp, x, v, rho, m, p, cs, kind, gravity, 2.0 * H)
    with_zone = build_pass(2, "cubic", H, specs + (zone(middle, [hi[0], middle[1]]),))
    got = run_pass(with_zone, x, v, rho, m, p, cs, kind, gravity, 2.0 * H)
    before = x[:, 0] <= middle[0]
    assert before.sum() > 50 and (~before).sum() > 50
    np.testing.assert_array_equal(got[0][before], without[0][before])
    for one, other in zip(got[1:], without[1:]):        # drho/dt and phimax: all rows
        np.testing.assert_array_equal(one, other)
    s = depth(x, middle, [hi[0], middle[1]])
    expected = without[0] - LAMBDA * s[:, None] ** POWER * v
    expected[kind == BOUNDARY] = without[0][kind == BOUNDARY]   # walls: the fluid's force, undamped
    np.testing.assert_allclose(got[0], expected, rtol=1e-12, atol=1e-9)
    assert np.abs(got[0] - without[0])[~before].max() > 1.0


def flow_case(integrator, **damping):
    return parsph.load_case({
        "dimension": 2, "particles": {"dp": 0.01}, "time": {"end": 0.1, "integrator": integrator},
        "physics": {"gravity": [0.0, 0.0], "eos": {"c0": 10.0}, "viscosity": {"type": "none"},
                    "reinit": {"method": "none"}, "damping": damping},
        "domain": {"min": [0, -0.1], "max": [0.2, 0.3], "periodic": [True, False]},
        "geometry": [{"type": "fluid_box", "min": [0, 0], "max": [0.2, 0.2],
                      "velocity": [0.1, 0.0]}]})


@pytest.mark.parametrize("integrator", ["predictor_corrector", "symplectic"])
def test_uniform_flow_decays_exponentially_across_the_zone(integrator, tmp_path):
    start, end = [0.0, 0.05], [0.0, 0.15]     # across the flow: s is constant along a path
    case = flow_case(integrator, start=start, end=end, strength=LAMBDA, power=POWER,
                     factor=[1.0, 1.0])
    sim = parsph.Simulation(case, output=tmp_path, quiet=True)
    sim.compile()
    y0 = sim.ps.sorted_by_id("x")[:, 1]
    while sim.t < case.time.end:
        sim.step()
    v = sim.ps.sorted_by_id("v")
    s = depth(np.stack([np.zeros_like(y0), y0], 1), start, end)
    exact = 0.1 * np.exp(-LAMBDA * s ** POWER * sim.t)
    assert exact.min() < 0.4 and exact.max() == 0.1
    np.testing.assert_allclose(v[:, 0], exact, rtol=0.0, atol=5e-6)    # measured: 6.6e-7
    assert np.abs(v[:, 1]).max() < 3e-4            # the shear's own SPH noise (9.4e-5)
    linear = 0.1 * np.exp(-LAMBDA * s * sim.t)     # a wrong power: 0.018 off
    assert np.abs(linear - exact).max() > 1000 * 5e-6


def hydrostatic(*sets):
    return parsph.load_case(ROOT / "cases" / "hydrostatic_2d.yaml", list(sets))


@pytest.mark.parametrize("sets, words", [
    (["physics.damping.power=0"], "physics.damping.power = 0: must be a number > 0"),
    (["physics.damping.strength=-1"], "physics.damping.strength = -1: must be a number >= 0"),
    (["physics.damping.factor=[1.0, 2.0]"], "physics.damping.factor = [1.0, 2.0]: must be"),
    (["physics.damping.start=[0.5]"], "physics.damping.start = [0.5]: must be a list of 2"),
])
def test_bad_keys_are_refused_by_the_loader_in_one_line(sets, words):
    with pytest.raises(CaseError) as err:
        hydrostatic(*sets)
    assert str(err.value).startswith(words) and "\n" not in str(err.value)


@pytest.mark.parametrize("sets, words", [
    (["physics.damping.start=[0.5, 0.0]", "physics.damping.end=[0.5, 0.0]"],
     "physics.damping.end = [0.5, 0.0]: must differ from physics.damping.start"),
    (["physics.damping.start=[0.5, 0.0]"], "physics.damping.end = None: must be given"),
])
def test_a_zone_without_length_is_refused_in_one_line(sets, words):
    with pytest.raises(CaseError) as err:
        parsph.Simulation(hydrostatic(*sets), output=None, quiet=True)
    assert str(err.value).startswith(words) and "\n" not in str(err.value)


def test_strength_times_the_time_step_above_one_is_refused():
    sets = ["physics.damping.start=[0.5, 0.0]", "physics.damping.end=[1.0, 0.0]", "time.dt=1e-3"]
    assert review(hydrostatic(*sets, "physics.damping.strength=1000")) == []
    with pytest.raises(CaseError,
                       match=r"^physics.damping.strength = 1001: .* gives 1.001; must be at most"):
        review(hydrostatic(*sets, "physics.damping.strength=1001"))


def test_a_case_without_a_zone_builds_the_passes_it_built_before():
    case = hydrostatic()
    const = parsph.setup.build_particles(case)[1]
    specs = enabled(case.physics, const)
    assert not any(name == "damping" for name, _, _ in specs)
    assert specs == enabled(hydrostatic("physics.damping.start=null").physics, const)
    assert specs == (("continuity", "eq75", ()), MOMENTUM,
                     ("artificial_viscosity", "monaghan", (0.1, 0.0, 0.1)))
    on = enabled(hydrostatic("physics.damping.start=[0.5, 0.0]",
                             "physics.damping.end=[1.0, 0.0]").physics, const)
    assert on[:-1] == specs and on[-1] == zone([0.5, 0.0], [1.0, 0.0], factor=(1.0, 1.0, 0.0))
    assert [s[0] for s in pass_specs(on, "density")] == ["continuity"]
    assert pass_specs(on, "forces")[-1][0] == "damping"
