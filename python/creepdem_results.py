"""Reading creepdem run folders: timeseries.csv, stages.csv and creep_rates.csv as numpy arrays,
and the ParaView snapshots (snapshots.pvd, paraview/*.vtp) without VTK.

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


def _read_numeric(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        data = np.array([[float(v) for v in row] for row in reader if row])
    if data.size == 0:
        data = np.zeros((0, len(header)))
    return {name: data[:, k] for k, name in enumerate(header)}
