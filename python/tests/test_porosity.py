"""creepdem_results.Spheres.porosity against closed forms: a simple cubic lattice of touching
spheres leaves 1 - pi/6 of its box void, whether the spheres sit inside the box or straddle the
faces of a periodic cell; and on a real sample, the whole box's count equals the engine's."""
import csv
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
from creepdem_results import Spheres  # noqa: E402

CLI = os.environ.get("CREEPDEM_CLI", str(ROOT / "build" / "creepdem"))
LATTICE_POROSITY = 1.0 - np.pi / 6.0


def _lattice_file(path, offset, spacing=1e-3, count=4):
    """count^3 touching spheres (radius spacing / 2) on a simple cubic lattice shifted by offset
    (fractions of the spacing) and wrapped into the box [0, count spacing]^3."""
    side = count * spacing
    rows = []
    for i in range(count):
        for j in range(count):
            for k in range(count):
                centre = (np.array([i, j, k]) + 0.5 + np.asarray(offset)) * spacing % side
                rows.append(",".join(f"{v!r}" for v in [*centre, spacing / 2] + [0.0] * 6))
    path.write_text(f"# creepdem sphere file: {count ** 3} spheres, SI units\n"
                    f"# box 0 {side!r} 0 {side!r} 0 {side!r}\n"
                    "x_m,y_m,z_m,radius_m,vx_m_per_s,vy_m_per_s,vz_m_per_s,wx_rad_per_s,wy_rad_per_s,wz_rad_per_s\n"
                    + "\n".join(rows) + "\n")
    return path


def test_lattice_inside_its_box_leaves_one_minus_pi_over_six(tmp_path):
    spheres = Spheres(_lattice_file(tmp_path / "lattice.csv", offset=(0, 0, 0)))
    assert spheres.position.shape == (64, 3)
    # The cells cut by a sphere's surface count its curvature only to second order in their
    # size: 16 cells across a diameter are out by 2.1e-3 here, 32 by 2.9e-4, every sphere of a
    # lattice the same way (in a random packing the errors of the spheres, at random offsets to
    # the cells, partly cancel).
    assert abs(spheres.porosity(spheres.lower, spheres.upper) - LATTICE_POROSITY) < 3e-3
    assert abs(spheres.porosity(spheres.lower, spheres.upper, cells_per_diameter=32) - LATTICE_POROSITY) < 5e-4


def test_spheres_across_a_periodic_cells_faces_count_through_their_images(tmp_path):
    # Shifted by a third of the spacing and wrapped, spheres straddle every face.
    spheres = Spheres(_lattice_file(tmp_path / "wrapped.csv", offset=(0.3, 0.7, 0.45)))
    whole = spheres.porosity(spheres.lower, spheres.upper, periodic=True)
    assert abs(whole - LATTICE_POROSITY) < 3e-3  # the grid's error, as above
    # Without the images, the parts of the straddling spheres beyond the faces are missing.
    assert spheres.porosity(spheres.lower, spheres.upper) > LATTICE_POROSITY + 0.05
    # Any sub-box a whole number of spacings wide holds the same fraction.
    inner = spheres.porosity(spheres.lower + 1e-3, spheres.upper - 1e-3, periodic=True)
    assert abs(inner - LATTICE_POROSITY) < 3e-3


def test_the_whole_box_of_a_sample_has_the_engines_porosity(tmp_path):
    scenario = tmp_path / "sample.toml"
    scenario.write_text("[sample]\nlength_x = 0.008\nlength_y = 0.008\nlength_z = 0.016\nseed = 3\n"
                        "growth_steps = 3000\nsettle_steps = 1000\n[output]\nprogress = \"never\"\n"
                        "[[stage]]\nname = \"isotropic\"\nstop_at_target_stress = true\nmax_duration = 0.1\n")
    subprocess.run([CLI, "run", str(scenario), "--out", str(tmp_path / "run")], check=True,
                   stdout=subprocess.DEVNULL)
    with open(tmp_path / "run" / "stages.csv", newline="") as f:
        engine = float(list(csv.DictReader(f))[-1]["porosity"])
    spheres = Spheres(tmp_path / "run" / "final_state.csv")
    # The engine's porosity is exact (sphere volumes over the walls' box); the grid's sum over
    # the same box differs by its cells' error, below the lattice's 3e-3 (spheres at random
    # offsets to the cells).
    assert abs(spheres.porosity(spheres.lower, spheres.upper) - engine) < 1e-3
    # Between walls the wall zone is looser than the inside.
    assert spheres.porosity_away_from_faces(1.0) < engine
    # The command line's table: one row per depth, the same numbers.
    table = subprocess.run([sys.executable, str(ROOT / "python" / "creepdem_results.py"), "porosity",
                            str(tmp_path / "run" / "final_state.csv"), "--diameters", "0", "1"],
                           check=True, capture_output=True, text=True).stdout.splitlines()
    assert table[0] == "file,boundary,spheres,depth_diameters,porosity"
    rows = [line.split(",") for line in table[1:]]
    assert [r[1:4] for r in rows] == [["walls", str(len(spheres.radius)), "0"], ["walls", str(len(spheres.radius)), "1"]]
    assert abs(float(rows[1][4]) - spheres.porosity_away_from_faces(1.0)) < 1e-4  # printed to 4 decimals
