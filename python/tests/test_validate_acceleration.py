"""validate_acceleration.failure_onset on closed-form creep curves: it finds the turn of an
accelerating curve where the rate first passes ten times its minimum, sees none in decelerating
creep, and reads a year of creep without a grid of 50 ms steps."""
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
from validate_acceleration import failure_onset  # noqa: E402


def test_onset_of_accelerating_creep():
    # rate(t) = 1e-3 (1 + ((t - 1) / 0.2)^2): lowest at t = 1 s, ten times it at t = 1.6 s.
    t = np.linspace(0.0, 3.0, 30001)
    strain = 1e-3 * (t + ((t - 1.0) ** 3) / (3 * 0.04))
    onset = failure_onset(t, strain - strain[0])
    # The rule reads rates over 50 ms: the crossing is within that span of 1.6 s.
    assert abs(onset - 1.6) < 0.05


def test_no_onset_in_decelerating_creep_over_a_year():
    year = 3.15576e7
    t = np.geomspace(1e-4, year, 4000)
    strain = 1e-5 * t ** 0.2  # m = -0.8
    # 50 ms spans over a year would be 6e9 samples; the span grows with the stage instead.
    assert np.isnan(failure_onset(t, strain))
