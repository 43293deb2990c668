"""Goring's solitary-wave piston (`parsph.motion.solitary`): the paddle moves with the wave's
depth-averaged velocity, its stroke and generation time against
../shared/data/solitary_wave_runup_formulas.csv, and the case keys that select it."""
import numpy as np
import pytest

import parsph
from parsph.config import CaseError
from parsph.motion.solitary import celerity, first_order_stroke, generation_time, solitary_stroke
from parsph.validation import read_columns

from .conftest import ROOT

G = 9.81
TABLE = read_columns(ROOT.parent / "shared" / "data" / "solitary_wave_runup_formulas.csv")


@pytest.mark.parametrize("row", [1, 6, 9])            # H/d = 0.01, 0.04, 0.3
def test_stroke_and_duration_against_the_table(row):
    depth, height = 0.5, 0.5 * TABLE["H_over_d"][row]
    stroke = solitary_stroke(height, depth, G)
    tau = generation_time(height, depth, G)
    assert tau * np.sqrt(G / depth) == pytest.approx(TABLE["piston_duration_sqrt_g_over_d"][row],
                                                     rel=1e-4)
    assert first_order_stroke(height, depth) / depth == pytest.approx(
        TABLE["piston_stroke_over_d"][row], rel=1e-4)
    assert stroke(tau) == pytest.approx(first_order_stroke(height, depth), rel=2e-3)
    assert stroke(2 * tau) == stroke(tau) and stroke.rate(2 * tau) == 0.0   # then it stands


def test_the_paddle_moves_with_the_waves_depth_averaged_velocity():
    depth, height = 0.4, 0.08
    stroke = solitary_stroke(height, depth, G)
    c, tau = celerity(height, depth, G), generation_time(height, depth, G)
    t = np.linspace(0.02, 0.98, 60) * tau
    eta = stroke.elevation(t, stroke(t))
    np.testing.assert_allclose(stroke.rate(t), c * eta / (depth + eta), atol=1e-5 * c)
    assert stroke.rate(t).max() == pytest.approx(c * height / (depth + height), rel=1e-3)
    assert eta.max() == pytest.approx(height, rel=1e-3)       # the crest passes the paddle


FLUME = ROOT / "cases" / "solitary_flume_2d.yaml"


@pytest.mark.parametrize("change, message", [
    ("motions[0].paddle=flap", r"waves = solitary needs a piston"),
    ("motions[0].height=null", r"waves = solitary needs height"),
    ("motions[0].absorption=active", r"absorption = active"),
])
def test_solitary_case_errors(change, message):
    with pytest.raises(CaseError, match=message):
        parsph.load_case(FLUME, [change, "motions[0].hinge=[0.0, 0.0]"])


def test_check_describes_the_solitary_wave(capsys):
    from parsph.cli import main
    assert main(["check", str(FLUME)]) == 0
    out = capsys.readouterr().out
    assert "solitary wave, H = 0.04 m" in out and "c = 1.534 m/s" in out
