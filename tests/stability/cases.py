"""The hard cases of the stability suite, at CI size (``make test``) and full size (``--long``).

Each entry: the case file, its ``--set`` overrides per size, and the limits of
`parsph.stability.StabilityWatch` beyond the common ones (no NaN, no particle out of the domain
or through a wall, density in band, energy never above E0 by more than 1%).
"""
import math

G, A = 9.81, 0.05715                       # dam break: column a wide, 2a high


def dam_break_time(big_t: float) -> float:
    """t for the dimensionless T = t sqrt(2g/a)."""
    return big_t / math.sqrt(2 * G / A)


def tank(width, fluid_depth, dp, periods=100.0):
    """Still water `fluid_depth` deep, run for `periods` x sqrt(H/g)."""
    return [f"geometry[0].max=[{width}, {1.5 * fluid_depth}]",
            f"geometry[1].max=[{width}, {fluid_depth}]", f"particles.dp={dp}",
            f"time.end={periods * math.sqrt(fluid_depth / G)}", "output.interval=1000",
            "gauges=[]", "reference.measure=none"]


# Two halves of a square patch, no gravity and no walls, pulled apart at 2% of c0: the middle
# goes into tension (p down to about -0.14 B), the regime of the tensile instability.
PATCH = ["dimension=2", "physics.gravity=[0.0, 0.0]", "physics.eos.c0=10.0",
         "geometry=[{type: fluid_box, min: [0.0, 0.0], max: [0.05, 0.1], velocity: [-0.2, 0.0]},"
         " {type: fluid_box, min: [0.05, 0.0], max: [0.1, 0.1], velocity: [0.2, 0.0]}]",
         "domain.min=[-0.2, -0.2]", "domain.max=[0.3, 0.3]", "gauges=[]",
         "reference.measure=none", "output.interval=1000"]

HYDROSTATIC_LIMITS = {"speed": 0.01, "heave": 0.5}
CASES = {
    "hydrostatic": ("cases/hydrostatic_2d.yaml", {"ci": tank(0.2, 0.1, 0.01),
                                                  "long": tank(1.0, 0.5, 0.02)},
                    HYDROSTATIC_LIMITS),
    "dam_break_T12": ("cases/dam_break_2d.yaml",
                      {"ci": [f"particles.dp={A / 20}", f"time.end={dam_break_time(12)}",
                              "output.interval=1000"],
                       "long": [f"particles.dp={A / 40}", f"time.end={dam_break_time(12)}",
                                "output.interval=1000"]}, {}),
    "dam_break_low_c0": ("cases/dam_break_2d.yaml",
                         {"ci": [f"particles.dp={A / 20}", "physics.eos.c0_coefficient=10",
                                 f"time.end={dam_break_time(12)}", "output.interval=1000"],
                          "long": [f"particles.dp={A / 80}", "physics.eos.c0_coefficient=10",
                                   f"time.end={dam_break_time(12)}", "output.interval=1000"]}, {}),
    "tensile_patch": ("cases/dam_break_2d.yaml",
                      {"ci": PATCH + ["particles.dp=0.004", "time.end=0.05"],
                       "long": PATCH + ["particles.dp=0.002", "time.end=0.1"]},
                      {"pair_distance": 0.5}),
}
