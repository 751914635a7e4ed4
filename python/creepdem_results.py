"""Reading creepdem run folders: timeseries.csv, stages.csv and creep_rates.csv as numpy arrays.

Use Debian's /usr/bin/python3 with python3-numpy (installed by scripts/install-deps).
"""
import csv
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

    def rows(self, first_stage, last_stage=None):
        """Boolean mask of timeseries rows in stages first_stage..last_stage (inclusive)."""
        last_stage = first_stage if last_stage is None else last_stage
        s = self.series["stage"]
        return (s >= first_stage) & (s <= last_stage)


def _read_numeric(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        data = np.array([[float(v) for v in row] for row in reader if row])
    if data.size == 0:
        data = np.zeros((0, len(header)))
    return {name: data[:, k] for k, name in enumerate(header)}
