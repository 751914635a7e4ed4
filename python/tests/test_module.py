"""The Python module `creepdem` (pybind11) as a thin layer over the library: a run from Python
writes the files the command line writes, bit for bit, on any thread count; scenario errors
name the key; the key table is the command line's; a System built from a scenario holds the
sample read, steps on the library's clock and reports the library's contacts."""
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
CLI = os.environ.get("CREEPDEM_CLI", str(ROOT / "build" / "creepdem"))
if os.environ.get("CREEPDEM_PYTHON_MODULE") != "built":
    pytest.skip("the Python module was not built (CREEPDEM_BUILD_PYTHON=OFF)", allow_module_level=True)
import creepdem  # noqa: E402  (PYTHONPATH=build/python, set by CTest)

SMALL = ROOT / "examples" / "small_generate.toml"
FILES = ["config.toml", "timeseries.csv", "stages.csv", "final_state.csv", "final_contacts.csv", "creep_rates.csv"]


def test_run_writes_the_files_of_the_command_line(tmp_path):
    subprocess.run([CLI, "run", str(SMALL), "--out", str(tmp_path / "cli")], check=True, capture_output=True)
    result = creepdem.run(creepdem.Scenario.from_file(SMALL), tmp_path / "python")
    two = creepdem.run(creepdem.Scenario.from_file(SMALL), tmp_path / "two", threads=2)
    for name in FILES:
        cli = (tmp_path / "cli" / name).read_bytes()
        assert (tmp_path / "python" / name).read_bytes() == cli, name
        assert (tmp_path / "two" / name).read_bytes() == cli, name
    assert result["finished"] and two["finished"]
    # The stages it returns are stages.csv's (shortest round-trip digits read back exactly).
    rows = [line.split(",") for line in (tmp_path / "cli" / "stages.csv").read_text().splitlines()[1:]]
    assert [s["name"] for s in result["stages"]] == [r[1] for r in rows]
    assert [s["end"] for s in result["stages"]] == [r[2] for r in rows]
    assert [s["q_Pa"] for s in result["stages"]] == [float(r[7]) for r in rows]
    assert "stage 0 'isotropic'" in result["log"]
    # A stage's measurement has every column of timeseries.csv that reads the measurement alone.
    header = (tmp_path / "cli" / "timeseries.csv").read_text().splitlines()[0].split(",")
    of_the_stage = {"stage", "time_in_stage_s", "q_over_p0", "axial_strain_rate_per_s", "physical_time_s",
                    "rate_time_scale", "inertial_number"}
    last = result["stages"][-1]
    assert set(header) - of_the_stage <= set(last)
    assert last["wall_stress_zz_Pa"] == last["wall_stress_Pa"][2]


def test_bad_scenario_names_key_value_and_allowed():
    with pytest.raises(creepdem.ScenarioError, match=r"output\.every_steps' = -1 .*\[1, "):
        creepdem.Scenario.from_text("[output]\nevery_steps = -1\n")
    with pytest.raises(ValueError, match="output.evry_steps"):  # ScenarioError is a ValueError
        creepdem.Scenario.from_text("[output]\nevry_steps = 10\n")


def test_keys_are_those_of_the_command_line():
    listed = subprocess.run([CLI, "--help-keys"], check=True, capture_output=True, text=True).stdout
    keys = creepdem.keys()
    assert len(keys) > 50
    for k in keys:
        assert k["key"] in listed and k["description"] in listed, k["key"]
    snapshot = next(k for k in keys if k["key"] == "output.snapshot_every_steps")
    assert snapshot["type"] == "integer" and snapshot["default"] == 0


def test_system_holds_the_sample_and_steps_on_its_clock(tmp_path):
    packing = ROOT / "examples" / "small_packing.csv"
    scenario = creepdem.Scenario.from_text(
        f'[sample]\nsource = "file"\nfile = "{packing}"\nnumbering = "file"\n[[stage]]\nmax_duration = 0.001\n')
    system = creepdem.System(scenario)
    rows = np.array([[float(v) for v in line.split(",")] for line in packing.read_text().splitlines()
                     if line[0] not in "#x"])
    assert system.size == len(rows)
    assert np.array_equal(system.positions, rows[:, 0:3])  # the file's order and numbers, exactly
    assert np.array_equal(system.radii, rows[:, 3])
    dt = system.time_step
    system.set_wall_inward_speed(2, 0.01)
    system.step(250)
    clock = 0.0
    for _ in range(250):
        clock += dt
    assert system.time == clock and system.step_count == 250
    # Each contact's normal force is the spring's over the overlap of the positions reported.
    c = system.contacts()
    x, r = system.positions, system.radii
    overlap = r[c["sphere_i"]] + r[c["sphere_j"]] - np.linalg.norm(x[c["sphere_j"]] - x[c["sphere_i"]], axis=1)
    assert (overlap > 0).all() and len(overlap) > system.size
    assert np.allclose(c["normal_force_N"], scenario["contact.normal_stiffness"] * overlap, rtol=1e-12, atol=0)
    m = system.measure()
    assert m["p_Pa"] == pytest.approx(sum(m["wall_stress_Pa"]) / 3, rel=1e-12)
    assert m["sphere_contacts"] == len(overlap)
    system.write_sphere_file(tmp_path / "state.csv")
    again = creepdem.System(creepdem.Scenario.from_text(
        f'[sample]\nsource = "file"\nfile = "{tmp_path / "state.csv"}"\nnumbering = "file"\n[[stage]]\nmax_duration = 0.001\n'))
    assert np.array_equal(again.positions, system.positions)


def test_a_periodic_cell_runs_from_python(tmp_path):
    scenario = creepdem.Scenario.from_file(ROOT / "examples" / "periodic" / "small_periodic.toml")
    assert scenario["sample.boundary"] == "periodic"
    system = creepdem.System(scenario)
    assert system.periodic
    (lower, upper) = system.box
    assert np.allclose(np.subtract(upper, lower), [0.008, 0.008, 0.016], rtol=1e-12)
    # Spheres that touch across the faces: some contact joins spheres further apart in the cell
    # than their radii reach, which only its images can make.
    c = system.contacts()
    x, r = system.positions, system.radii
    apart = np.linalg.norm(x[c["sphere_j"]] - x[c["sphere_i"]], axis=1) > r[c["sphere_i"]] + r[c["sphere_j"]]
    assert apart.any()
    result = creepdem.run(scenario, tmp_path / "run")
    assert result["finished"] and [s["end"] for s in result["stages"]][-1] == "duration_elapsed"
    last = result["stages"][-1]
    # No walls: the cell's stress is the contacts' Love-Weber stress, and no contact is a wall's.
    assert last["wall_stress_xx_Pa"] == pytest.approx(last["contact_stress_xx_Pa"], rel=1e-9)
    assert last["wall_stress_zz_Pa"] == pytest.approx(last["contact_stress_zz_Pa"], rel=1e-9)
    assert last["wall_contacts"] == 0
    # Never tilted: no simple shear.
    assert system.tilt == 0.0 and last["shear_strain"] == 0.0


def test_contacts_report_the_rolling_moment_with_a_rolling_law():
    packing = ROOT / "examples" / "small_packing.csv"
    text = (f'[sample]\nsource = "file"\nfile = "{packing}"\nnumbering = "file"\n'
            '[contact]\nrolling_law = "elastic_plastic"\nrolling_friction_coefficient = 0.2\n'
            '[[stage]]\nmax_duration = 0.001\n')
    system = creepdem.System(creepdem.Scenario.from_text(text))
    system.set_wall_inward_speed(2, 0.01)
    system.step(300)
    c = system.contacts()
    r = system.radii
    reduced = r[c["sphere_i"]] * r[c["sphere_j"]] / (r[c["sphere_i"]] + r[c["sphere_j"]])
    # Never past the limit mu_r R* Fn (round-off of the cap), and some contacts carry a moment.
    assert (c["rolling_moment_N_m"] <= 0.2 * reduced * c["normal_force_N"] * (1 + 1e-12)).all()
    assert c["rolling_moment_N_m"].max() > 0
    plain = creepdem.System(creepdem.Scenario.from_text(text.replace('rolling_law = "elastic_plastic"', 'rolling_law = "none"')))
    assert "rolling_moment_N_m" not in plain.contacts()


def _long_hold(packing):
    """The small packing held between fixed walls for 0.2 s: about 460,000 steps, seconds of work."""
    return creepdem.Scenario.from_text(
        f'[sample]\nsource = "file"\nfile = "{packing}"\n[output]\nprogress = "never"\n'
        '[[stage]]\nname = "hold"\naxial_control = "fixed"\nlateral_control = "fixed"\nmax_duration = 0.2\n')


def test_a_system_stepped_by_one_thread_refuses_the_others():
    import threading
    system = creepdem.System(_long_hold(ROOT / "examples" / "small_packing.csv"))
    worker = threading.Thread(target=system.step, args=(300000,))
    worker.start()
    refused = []
    while worker.is_alive() and not refused:
        try:
            system.step(1)
        except RuntimeError as e:
            refused.append(str(e))
    worker.join()
    assert refused and "another thread" in refused[0]
    system.step(1)  # free again once the other thread is done
    assert system.step_count == 300001


def test_values_the_command_line_refuses_are_refused(tmp_path):
    scenario = _long_hold(ROOT / "examples" / "small_packing.csv")
    with pytest.raises(ValueError, match="threads"):
        creepdem.run(scenario, tmp_path / "a", threads=0)
    for bad in (-1.0, float("nan")):
        with pytest.raises(ValueError, match="stop_after_seconds"):
            creepdem.run(scenario, tmp_path / "b", stop_after_seconds=bad)
    system = creepdem.System(scenario)
    with pytest.raises(ValueError, match="finite"):
        system.set_wall_inward_speed(2, float("nan"))
    with pytest.raises(ValueError, match="index"):
        system.write_snapshot(tmp_path / "snapshots", -1)


def test_ctrl_c_stops_a_run_at_a_checkpoint(tmp_path):
    import _thread
    import threading
    scenario = _long_hold(ROOT / "examples" / "small_packing.csv")
    threading.Timer(0.5, _thread.interrupt_main).start()
    with pytest.raises(KeyboardInterrupt):
        creepdem.run(scenario, tmp_path / "run")
    assert (tmp_path / "run" / "checkpoint.bin").exists()
    resumed = creepdem.run(scenario, tmp_path / "run", resume=True)
    assert resumed["finished"] and resumed["stages"][0]["end"] == "duration_elapsed"
