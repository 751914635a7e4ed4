"""The ParaView snapshots of a small run, read by VTK's own XML reader (python3-vtk9) and by
creepdem_results.read_vtp: both readers agree, the collection lists every snapshot in time
order, and the last snapshot is the run's final state."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import vtk
from vtk.util.numpy_support import vtk_to_numpy

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
from creepdem_results import Run, read_vtp  # noqa: E402

CLI = os.environ.get("CREEPDEM_CLI", str(ROOT / "build" / "creepdem"))


@pytest.fixture(scope="module")
def run_with_snapshots(tmp_path_factory):
    folder = tmp_path_factory.mktemp("snapshots")
    text = (ROOT / "examples" / "small_generate.toml").read_text()
    text = text.replace("every_steps = 200", "every_steps = 200\nsnapshot_every_steps = 1000\nprogress = \"never\"")
    (folder / "scenario.toml").write_text(text)
    subprocess.run([CLI, "run", str(folder / "scenario.toml"), "--out", str(folder / "out")], check=True,
                   capture_output=True)
    return Run(folder / "out")


def vtk_read(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    assert reader.GetErrorCode() == 0, path
    return reader.GetOutput()


def test_collection_lists_every_snapshot_in_time_order(run_with_snapshots):
    snapshots = run_with_snapshots.snapshots()
    times = [t for t, _ in snapshots]
    assert len(snapshots) >= 3
    assert times == sorted(set(times))
    assert all(set(parts) == {"spheres", "contacts", "walls"} for _, parts in snapshots)
    for t, parts in snapshots:
        for path in parts.values():
            assert vtk_to_numpy(vtk_read(path).GetFieldData().GetArray("TimeValue"))[0] == t


def test_vtk_and_numpy_readers_agree(run_with_snapshots):
    _, parts = run_with_snapshots.snapshots()[-1]
    spheres = vtk_read(parts["spheres"])
    ours = read_vtp(parts["spheres"])
    assert np.array_equal(vtk_to_numpy(spheres.GetPoints().GetData()), ours["Points/"])
    for name in ["radius_m", "diameter_m", "velocity_m_per_s", "angular_velocity_rad_per_s", "sphere_contacts"]:
        assert np.array_equal(vtk_to_numpy(spheres.GetPointData().GetArray(name)), ours["PointData/" + name]), name
    contacts = vtk_read(parts["contacts"])
    assert contacts.GetNumberOfLines() == len(read_vtp(parts["contacts"])["CellData/normal_force_N"]) > 100
    # Each line joins two spheres that touch: centre distance below the sum of the radii.
    ends = read_vtp(parts["contacts"])["Lines/connectivity"].reshape(-1, 2)
    centres, radii = ours["Points/"], ours["PointData/radius_m"]
    gap = np.linalg.norm(centres[ends[:, 0]] - centres[ends[:, 1]], axis=1) - radii[ends[:, 0]] - radii[ends[:, 1]]
    assert (gap < 0).all()
    walls = vtk_read(parts["walls"])
    assert walls.GetNumberOfPolys() == 6
    # The run ends when the mean stress of each pair of walls is within 0.5 % of 200 kPa and the
    # spheres are at rest; the two walls of a pair then differ by the sample's weightless
    # imbalance at rest: within 1 % (0.08 % seen).
    stress = vtk_to_numpy(walls.GetCellData().GetArray("normal_stress_Pa"))
    assert np.allclose(stress, 2e5, rtol=0.01), stress


def test_last_snapshot_is_the_final_state(run_with_snapshots):
    _, parts = run_with_snapshots.snapshots()[-1]
    # Python's float() reads the shortest round-trip digits of final_state.csv back exactly.
    lines = (run_with_snapshots.folder / "final_state.csv").read_text().splitlines()
    rows = np.array([[float(v) for v in line.split(",")] for line in lines if line[0] not in "#x"])
    ours = read_vtp(parts["spheres"])
    assert np.array_equal(ours["Points/"], rows[:, 0:3])
    assert np.array_equal(ours["PointData/radius_m"], rows[:, 3])
    assert np.array_equal(ours["PointData/velocity_m_per_s"], rows[:, 4:7])
