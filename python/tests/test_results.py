"""creepdem_results.Run.relaxation_rates against a closed form, and on a real relaxation stage:
the deviator stress of a sample held between fixed walls falls ever more slowly."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
from creepdem_results import Run  # noqa: E402

CLI = os.environ.get("CREEPDEM_CLI", str(ROOT / "build" / "creepdem"))


def _folder(tmp_path, times, q):
    """A run folder whose stage 1 is a logarithmic relaxation q(t), with a stage 0 before it."""
    tmp_path.mkdir(parents=True, exist_ok=True)
    lines = ["stage,time_s,physical_time_s,q_Pa"]
    lines += [f"0,{t},{t},{1e6}" for t in np.linspace(0.0, 0.5, 6)]
    lines += [f"1,{0.5 + t},{0.5 + t},{v!r}" for t, v in zip(times, q)]
    (tmp_path / "timeseries.csv").write_text("\n".join(lines) + "\n")
    (tmp_path / "creep_rates.csv").write_text("stage,time_s,axial_strain_rate_per_s\n")
    (tmp_path / "stages.csv").write_text("stage,name,start_time_s\n0,load,0\n1,relaxation,0.5\n")
    return tmp_path


def test_relaxation_rates_of_logarithmic_relaxation(tmp_path):
    # q = q0 - c ln(1 + t / tau): the fall across [a, b] is c ln((tau + b) / (tau + a)).
    c, tau = 2e4, 1e-3
    times = np.concatenate([[0.0], np.geomspace(1e-6, 2.0, 20001)])
    run = Run(_folder(tmp_path, times, 1e6 - c * np.log1p(times / tau)))
    centres, rates = run.relaxation_rates(1, first_window=1e-4, per_decade=5)
    ratio = 10 ** 0.2
    starts = centres / np.sqrt(ratio)
    ends = starts * ratio
    exact = c * np.log((tau + ends) / (tau + starts)) / (ends - starts)
    assert len(centres) == 21  # 1e-4 s to 1.58 s, five a decade, within the 2 s recorded
    # Linear interpolation between rows 1.5e-4 of a decade apart: a relative error of ~1e-6.
    assert np.allclose(rates, exact, rtol=1e-4, atol=0)
    assert (np.diff(rates) < 0).all()


def test_relaxation_of_a_small_sample_between_fixed_walls_slows(relaxation_run):
    run = Run(relaxation_run)
    centres, rates = run.relaxation_rates(run.stage_index("relaxation"), first_window=0.05, per_decade=2)
    # From 50 ms of physical time (past the platens' stop) to 3 s: q falls in every window, and
    # a decade and a half later at less than a third of the first window's rate.
    assert len(centres) == 3
    assert (rates > 0).all()
    assert rates[-1] < rates[0] / 3
