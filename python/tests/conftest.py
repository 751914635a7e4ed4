"""Runs the Python tests share."""
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CLI = os.environ.get("CREEPDEM_CLI", str(ROOT / "build" / "creepdem"))


@pytest.fixture
def relaxation_run(tmp_path):
    """The small packing sheared for 30 ms, then held between fixed walls (accelerated 100
    times, the slider): a run folder with a stage named "relaxation"."""
    scenario = tmp_path / "relax.toml"
    scenario.write_text(
        '[sample]\nsource = "file"\nfile = "' + str(ROOT / "examples" / "small_packing.csv") + '"\n'
        '[contact]\nfriction_law = "rate_process"\n[output]\nevery_steps = 100\nprogress = "never"\n'
        '[[stage]]\nname = "shear"\naxial_control = "velocity"\naxial_velocity = 1e-3\nlateral_stress = 2e5\n'
        'max_duration = 0.03\n'
        '[[stage]]\nname = "relaxation"\naxial_control = "fixed"\nlateral_control = "fixed"\n'
        'rate_time_scale = 100\nmax_duration = 0.03\n')
    subprocess.run([CLI, "run", str(scenario), "--out", str(tmp_path / "run")], check=True, capture_output=True)
    return tmp_path / "run"
