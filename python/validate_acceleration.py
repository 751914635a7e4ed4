#!/usr/bin/python3
"""Automatic creep acceleration against brute force: pairs of runs that are the same up to a
creep stage, run once as they are and once with stage.auto_acceleration.

    /usr/bin/python3 python/validate_acceleration.py BRUTE_DIR AUTO_DIR [BRUTE_DIR AUTO_DIR ...]
        [--stage creep] [--csv OUT.csv]

For each pair: the creep strain of the auto run against brute force at 40 times evenly spaced
in log time from 1 ms to the shorter run's end (largest relative difference), the log-log
slope m of the windowed creep rate over the same span for both (10 ms to half that end), whether and when each run ended in creep failure (physical time, axial strain),
the onset of accelerating creep read the same way from both curves, and the steps each took. Prints a table and, with --csv, writes it.
"""
import argparse
import csv
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from creepdem_results import Run  # noqa: E402


def creep_curve(run, stage):
    """Physical time in the stage and creep strain of every row of stage `stage`."""
    rows = run.series["stage"] == stage
    t = run.series["physical_time_s"][rows]
    e = run.series["axial_strain"][rows]
    return t - t[0], e - e[0]


def slope(run, stage, first, last):
    """m from the windowed physical rates of the stage between `first` and `last` s."""
    rows = run.rates["stage"] == stage
    t = run.rates["physical_time_in_stage_s"][rows]
    r = run.rates["physical_axial_strain_rate_per_s"][rows]
    keep = (t >= first) & (t <= last) & (r > 0)
    if np.count_nonzero(keep) < 3:
        return float("nan")
    return float(np.polyfit(np.log10(t[keep]), np.log10(r[keep]), 1)[0])


def failure_onset(t, e, span=0.05, factor=10.0, after=0.1):
    """The same rule for both runs, whatever their rate windows: the creep rate over `span` s
    of physical time, its minimum after `after` s, and the first time past that minimum where
    the rate exceeds `factor` times it (NaN if never). Over stages longer than 10,000 spans the
    span grows to a 10,000th of the stage, so that a year of creep is not cut into 50 ms."""
    span = max(span, t[-1] / 10000)
    if t[-1] < after + 2 * span:
        return float("nan")
    grid = np.arange(0.0, t[-1], span / 5)
    strain = np.interp(grid, t, e)
    lag = 5
    rate = (strain[lag:] - strain[:-lag]) / (grid[lag:] - grid[:-lag])
    centre = 0.5 * (grid[lag:] + grid[:-lag])
    usable = centre >= after
    if not usable.any():
        return float("nan")
    index = np.flatnonzero(usable)
    lowest = index[np.argmin(rate[index])]
    past = np.flatnonzero((np.arange(len(rate)) > lowest) & (rate > factor * max(rate[lowest], 0.0)))
    return float(centre[past[0]]) if len(past) and rate[lowest] > 0 else float("nan")


def compare(brute_dir, auto_dir, stage_name):
    brute, auto = Run(brute_dir), Run(auto_dir)
    stage = brute.stage_index(stage_name)
    tb, eb = creep_curve(brute, stage)
    ta, ea = creep_curve(auto, stage)
    end = min(tb[-1], ta[-1])
    times = np.geomspace(1e-3, end * (1 - 1e-9), 40)
    strain_brute = np.interp(times, tb, eb)
    strain_auto = np.interp(times, ta, ea)
    worst = int(np.argmax(np.abs(strain_auto / strain_brute - 1)))
    row = {
        "brute_force": str(brute_dir),
        "automatic": str(auto_dir),
        "compared_to_s": end,
        "creep_strain_brute_at_end": strain_brute[-1],
        "creep_strain_auto_at_end": strain_auto[-1],
        "largest_strain_difference": strain_auto[worst] / strain_brute[worst] - 1,
        "at_time_s": times[worst],
        # Over the same span for both: 10 ms to half the compared time (before late events).
        "m_brute": slope(brute, stage, 1e-2, end / 2),
        "m_auto": slope(auto, stage, 1e-2, end / 2),
    }
    for tag, run, t, e in (("brute", brute, tb, eb), ("auto", auto, ta, ea)):
        s = run.stages[stage]
        row[f"end_{tag}"] = s["end"]
        row[f"physical_duration_{tag}_s"] = float(s["physical_duration_s"])
        row[f"axial_strain_at_end_{tag}"] = float(s["axial_strain"])
        row[f"steps_{tag}"] = int(s["steps"])
    row["failure_onset_brute_s"] = failure_onset(tb, eb)
    row["failure_onset_auto_s"] = failure_onset(ta, ea)
    row["failure_onset_difference"] = row["failure_onset_auto_s"] / row["failure_onset_brute_s"] - 1
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folders", nargs="+", help="pairs of run folders: brute force, then automatic")
    parser.add_argument("--stage", default="creep", help="name of the creep stage (default: creep)")
    parser.add_argument("--csv", help="write the table here")
    args = parser.parse_args()
    if len(args.folders) % 2:
        parser.error("give the run folders in pairs: brute force, then automatic")
    rows = [compare(args.folders[k], args.folders[k + 1], args.stage) for k in range(0, len(args.folders), 2)]
    for r in rows:
        print(f"{r['automatic']} against {r['brute_force']}:")
        print(f"  creep strain to {r['compared_to_s']:.4g} s: {r['creep_strain_auto_at_end']:.5g} against "
              f"{r['creep_strain_brute_at_end']:.5g}; largest difference {100 * r['largest_strain_difference']:+.2f} % "
              f"at {r['at_time_s']:.3g} s")
        print(f"  m (10 ms to {r['compared_to_s'] / 2:.3g} s): {r['m_auto']:.3f} against {r['m_brute']:.3f}")
        print(f"  end: {r['end_auto']} after {r['physical_duration_auto_s']:.4g} s at e1 = {r['axial_strain_at_end_auto']:.4f} "
              f"({r['steps_auto']} steps) against {r['end_brute']} after {r['physical_duration_brute_s']:.4g} s at "
              f"e1 = {r['axial_strain_at_end_brute']:.4f} ({r['steps_brute']} steps)")
        print(f"  onset of accelerating creep (rate over 50 ms > 10 x its minimum): {r['failure_onset_auto_s']:.4g} s "
              f"against {r['failure_onset_brute_s']:.4g} s")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            writer.writeheader()
            writer.writerows(rows)


if __name__ == "__main__":
    main()
