"""Reading creepdem run folders: timeseries.csv, stages.csv and creep_rates.csv as numpy arrays,
sphere files (final_state.csv) and the porosity of any box within them, and the ParaView
snapshots (snapshots.pvd, paraview/*.vtp) without VTK.

Use Debian's /usr/bin/python3 with python3-numpy (installed by scripts/install-deps).
"""
import csv
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np


class Run:
    """One run folder. Columns are numpy arrays keyed by their CSV names (SI units)."""

    def __init__(self, folder):
        self.folder = Path(folder)
        self.series = _read_numeric(self.folder / "timeseries.csv")
        self.rates = _read_numeric(self.folder / "creep_rates.csv")
        with open(self.folder / "stages.csv", newline="") as f:
            self.stages = list(csv.DictReader(f))

    @property
    def name(self):
        return self.folder.name

    def stage_index(self, name):
        for row in self.stages:
            if row["name"] == name:
                return int(row["stage"])
        raise KeyError(f"{self.folder}: no stage named {name!r}; stages: {[r['name'] for r in self.stages]}")

    def stage_start_time(self, index):
        return float(self.stages[index]["start_time_s"])

    def physical_time(self):
        """Time of each timeseries row as the sample lives it: simulated time, times
        stage.rate_time_scale in accelerated stages (runs before that key: simulated time)."""
        return self.series.get("physical_time_s", self.series["time_s"])

    def physical_stage_start_time(self, index):
        row = self.stages[index]
        return float(row.get("physical_start_time_s") or row["start_time_s"])

    def physical_rates(self):
        """(physical time, physical axial strain rate) of every creep_rates.csv window."""
        r = self.rates
        if "physical_time_in_stage_s" not in r:
            return r["time_s"], r["axial_strain_rate_per_s"]
        starts = np.array([self.physical_stage_start_time(int(s)) for s in r["stage"]])
        return starts + r["physical_time_in_stage_s"], r["physical_axial_strain_rate_per_s"]

    def relaxation_rates(self, stage, first_window=1e-4, per_decade=5):
        """(time in the stage, rate of fall of q in Pa/s) over windows evenly spaced in log time:
        window k spans [t_k, t_k 10^(1/per_decade)], t_0 = first_window (s of physical time from
        the stage's first row), the rate the fall of the deviator stress across it (linear between
        timeseries rows) over its length. The relaxation twin of creep_rates.csv, from
        timeseries.csv: a stage with fixed walls relaxes at a rate that falls with log time."""
        mask = self.series["stage"] == stage
        if not mask.any():
            raise KeyError(f"{self.folder}: no timeseries rows in stage {stage}")
        t = self.physical_time()[mask]
        t = t - t[0]
        q = self.series["q_Pa"][mask]
        ratio = 10.0 ** (1.0 / per_decade)
        times, rates = [], []
        start = first_window
        while start * ratio <= t[-1]:
            end = start * ratio
            times.append(np.sqrt(start * end))
            rates.append((np.interp(start, t, q) - np.interp(end, t, q)) / (end - start))
            start = end
        return np.array(times), np.array(rates)

    def rows(self, first_stage, last_stage=None):
        """Boolean mask of timeseries rows in stages first_stage..last_stage (inclusive)."""
        last_stage = first_stage if last_stage is None else last_stage
        s = self.series["stage"]
        return (s >= first_stage) & (s <= last_stage)

    def snapshots(self):
        """[(time_s, {part: path})] of snapshots.pvd, in time order (empty without snapshots)."""
        pvd = self.folder / "snapshots.pvd"
        if not pvd.exists():
            return []
        by_time = {}
        for d in ET.parse(pvd).getroot().iter("DataSet"):
            by_time.setdefault(float(d.get("timestep")), {})[d.get("name")] = self.folder / d.get("file")
        return sorted(by_time.items())


_VTK_TYPES = {"Float64": np.float64, "Int64": np.int64, "Int32": np.int32}


def read_vtp(path):
    """The arrays of a creepdem .vtp (appended raw data), keyed "Section/Name", e.g.
    "Points/", "PointData/radius_m", "CellData/normal_force_N", "Lines/connectivity";
    arrays of several components come as (n, components)."""
    data = Path(path).read_bytes()
    start = data.index(b'<AppendedData encoding="raw">')
    appended = data.index(b"_", start) + 1
    header = data[:start].decode()
    arrays = {}
    for section, body in re.findall(r"<(FieldData|PointData|CellData|Points|Verts|Lines|Polys)>(.*?)</\1>", header, re.S):
        for tag in re.findall(r"<DataArray ([^>]*)/>", body):
            attributes = dict(re.findall(r'(\w+)="([^"]*)"', tag))
            at = appended + int(attributes["offset"])
            count = int(np.frombuffer(data, np.uint64, 1, at)[0])
            dtype = _VTK_TYPES[attributes["type"]]
            values = np.frombuffer(data, dtype, count // np.dtype(dtype).itemsize, at + 8)
            components = int(attributes.get("NumberOfComponents", "1"))
            arrays[f"{section}/{attributes.get('Name', '')}"] = values.reshape(-1, components) if components > 1 else values
    return arrays


class Spheres:
    """A sphere file (final_state.csv, a sample file): positions (n, 3) and radii (m), the box or
    periodic cell it was written in (lower, upper corners, m)."""

    def __init__(self, path):
        lower = upper = None
        with open(path) as f:
            for line in f:
                if not line.startswith("#"):
                    break
                words = line.split()
                if len(words) == 8 and words[1] == "box":
                    v = [float(w) for w in words[2:]]
                    lower, upper = np.array(v[0::2]), np.array(v[1::2])
        if lower is None:
            raise ValueError(f"{path}: no '# box' line; is it a creepdem sphere file?")
        table = _read_numeric(path)
        self.position = np.column_stack([table["x_m"], table["y_m"], table["z_m"]])
        self.radius = table["radius_m"]
        self.lower, self.upper = lower, upper

    def mean_diameter(self):
        return 2.0 * float(self.radius.mean())

    def porosity(self, lower, upper, periodic=False, cells_per_diameter=16):
        """Void fraction of the box [lower, upper] (m), summed over a grid of cells
        (cells_per_diameter across the mean diameter), each cell's solid part from its centre's
        depth in the nearest sphere surface (overlaps count once, as the deepest sphere's).
        periodic: the spheres' images across the cell's faces count too (an untilted periodic
        cell), so a box may reach its faces."""
        lower, upper = np.asarray(lower, float), np.asarray(upper, float)
        counts = np.maximum(np.ceil((upper - lower) / self.mean_diameter() * cells_per_diameter).astype(int), 1)
        size = (upper - lower) / counts
        width = float(np.cbrt(np.prod(size)))
        solid = np.zeros(counts)
        shifts = [np.zeros(3)]
        if periodic:
            period = self.upper - self.lower
            shifts = [period * np.array([a, b, c]) for a in (-1, 0, 1) for b in (-1, 0, 1) for c in (-1, 0, 1)]
        for shift in shifts:
            for centre, r in zip(self.position + shift, self.radius):
                first = np.maximum(np.floor((centre - r - lower) / size).astype(int), 0)
                last = np.minimum(np.ceil((centre + r - lower) / size).astype(int), counts)
                if np.any(last <= first):
                    continue
                axes = [lower[k] + (np.arange(first[k], last[k]) + 0.5) * size[k] - centre[k] for k in range(3)]
                distance = np.sqrt(axes[0][:, None, None] ** 2 + axes[1][None, :, None] ** 2 + axes[2][None, None, :] ** 2)
                # The cell's solid part, linear in its centre's depth below the surface across one
                # cell's width: exact for a flat surface, whatever the offset, where a count of
                # centres inside would be out by up to half a cell.
                inside = np.clip(0.5 + (r - distance) / width, 0.0, 1.0)
                part = solid[first[0]:last[0], first[1]:last[1], first[2]:last[2]]
                np.maximum(part, inside, out=part)
        return 1.0 - float(solid.mean())

    def porosity_away_from_faces(self, diameters, periodic=False, cells_per_diameter=16):
        """Porosity of the box's inner part, `diameters` mean sphere diameters in from every face:
        between walls, the sample without its wall zones."""
        margin = diameters * self.mean_diameter()
        return self.porosity(self.lower + margin, self.upper - margin, periodic, cells_per_diameter)


def _read_numeric(path):
    with open(path, newline="") as f:
        reader = csv.reader(line for line in f if not line.startswith("#"))
        header = next(reader)
        data = np.array([[float(v) for v in row] for row in reader if row])
    if data.size == 0:
        data = np.zeros((0, len(header)))
    return {name: data[:, k] for k, name in enumerate(header)}


def _porosity_by_depth(argv=None):
    """porosity FILE...: the porosity of each sphere file's box at depths of whole mean diameters
    from its faces, as CSV (periodic cells read from the file's run folder config.toml)."""
    import argparse
    import tomllib

    parser = argparse.ArgumentParser(prog="creepdem_results.py porosity", description=_porosity_by_depth.__doc__)
    parser.add_argument("files", nargs="+", help="sphere files (a run's final_state.csv)")
    parser.add_argument("--diameters", type=float, nargs="+", default=[0, 0.5, 1, 2, 3, 4],
                        help="depths from the faces, in mean sphere diameters")
    args = parser.parse_args(argv)
    print("file,boundary,spheres,depth_diameters,porosity")
    for name in args.files:
        config = Path(name).parent / "config.toml"
        periodic = config.exists() and tomllib.loads(config.read_text()).get("sample", {}).get("boundary") == "periodic"
        spheres = Spheres(name)
        for depth in args.diameters:
            value = spheres.porosity_away_from_faces(depth, periodic)
            print(f"{name},{'periodic' if periodic else 'walls'},{len(spheres.radius)},{depth:g},{value:.4f}")


if __name__ == "__main__":
    import sys

    if len(sys.argv) < 2 or sys.argv[1] != "porosity":
        sys.exit("usage: creepdem_results.py porosity FILE... [--diameters D...]")
    _porosity_by_depth(sys.argv[2:])
