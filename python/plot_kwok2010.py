#!/usr/bin/python3
"""Figures in the manner of Kwok & Bolton (2010) from creepdem run folders.

  /usr/bin/python3 python/plot_kwok2010.py fig5 RUN [RUN ...] --out fig5.png
  /usr/bin/python3 python/plot_kwok2010.py fig6 RUN [RUN ...] --qmax 2.1e6 --out fig6.png
  /usr/bin/python3 python/plot_kwok2010.py fig7 RUN [RUN ...] --out fig7.png
  /usr/bin/python3 python/plot_kwok2010.py fig8 RUN [RUN ...] --out fig8.png
  /usr/bin/python3 python/plot_kwok2010.py triaxial RUN [RUN ...] --out triaxial.png
  /usr/bin/python3 python/plot_kwok2010.py simple-shear RUN [RUN ...] --out simple_shear.png

fig5: q/p0 against axial strain from the start of triaxial compression (stage "triaxial" on).
triaxial: (a) q/p0 and (b) volumetric strain against axial strain from the start of triaxial
compression, each run labelled with its boundary (walls or periodic cell) and sphere count.
fig6: (a) q/qmax and (b) volumetric strain against axial strain, triaxial and creep stages.
simple-shear: (a) tau/sigma_zz and (b) volumetric strain against the shear strain of a periodic
cell's simple shear (stage.shear_control), from the first stage that tilts it.
fig7: log axial strain rate (%/min) against log time since the start of triaxial compression.
fig8: log axial strain against log time since the start of triaxial compression.

  /usr/bin/python3 python/plot_kwok2010.py fig11 RUN [RUN ...] --out fig11.png [--time 600]

fig11: the axial strain rate --time seconds (default 600: 10 minutes) after the creep stage
began, against each run's activation energy dF (contact.activation_energy), with the line
DESIGN predicts from time rescaling, d ln(rate) / d dF = -(1 + m) / RT (m: the runs' mean
creep slope); prints each run's rate and m. Runs reach 10 minutes by accelerated stages
(examples/sweeps/fig11_rate_at_10min.toml).

  /usr/bin/python3 python/plot_kwok2010.py fig10 RUN [RUN ...] --out fig10.png [--time 600] [--qmax Q]

fig10: (a) the axial strain rate --time seconds after the creep stage began and (b) the creep
slope m over the decade before, against q/qmax at the start of creep (qmax: --qmax, or the
run's stage.peak_deviator_stress); prints each run's values
(examples/kwok2010/creep_series/fig10_10min_sweep.toml).

  /usr/bin/python3 python/plot_kwok2010.py relaxation RUN [RUN ...] --stage relaxation --out relaxation.png

relaxation: (a) q over its value at the start of the stage --stage and (b) the rate at which
q falls (Run.relaxation_rates, windows from 1 ms, five a decade) against physical time, one
line per run labelled with its friction law; prints the fall of q and the log-log slopes of
the rate before and after 10 ms.

  /usr/bin/python3 python/plot_kwok2010.py peak RUN [RUN ...]

peak: prints qmax (the peak deviator stress of the triaxial stage, for a scenario's
peak_deviator_stress), the axial strain there, and the largest dilatancy rate -dev/de1.

  /usr/bin/python3 python/plot_kwok2010.py series RUN [RUN ...] [--triaxial RUN] [--qmax Q]

series: a CSV table, a row per run of a creep series: q/qmax, how the creep stage ended and
after how much physical time, the creep strain, m over the decelerating part (windows from
10 ms to the minimum rate), the axial strain and dilatancy rate -dev/de1 at the end, and with
--triaxial the creep path's volumetric strain less the triaxial test's at the same e1.

  /usr/bin/python3 python/plot_kwok2010.py creep RUN [RUN ...] [--stage creep]

creep: per stage named creep (or --stage), the axial strains, the first and last windowed strain rates and the
log-log slope m of rate against time since the stage start (over all windows and over the
last decade of time).
"""
import argparse
import re
import sys
import tomllib
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from creepdem_results import Run  # noqa: E402

PER_S_TO_PERCENT_PER_MIN = 100.0 * 60.0


def from_triaxial(run):
    """Rows from the triaxial stage to the end, and the (physical) time since that stage began."""
    first = run.stage_index("triaxial")
    mask = run.series["stage"] >= first
    return mask, run.physical_time()[mask] - run.physical_stage_start_time(first), first


def fig5(runs, args):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for run in runs:
        mask, _, _ = from_triaxial(run)
        ax.plot(100 * run.series["axial_strain"][mask], run.series["q_over_p0"][mask], label=run.name)
    ax.set_xlabel("axial strain, %")
    ax.set_ylabel("q / p0")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig


def boundary_label(run):
    """A run's legend: its name, boundary and number of spheres."""
    config = tomllib.loads((run.folder / "config.toml").read_text())
    boundary = config.get("sample", {}).get("boundary", "walls")
    found = re.search(r"^sample: (\d+) spheres", (run.folder / "run.log").read_text(), re.MULTILINE)
    spheres = f", {found.group(1)} spheres" if found else ""
    return f"{run.name}: {'periodic cell' if boundary == 'periodic' else 'walls'}{spheres}"


def stress_and_volume(runs, stress, stress_label, label, strain=None, strain_label="axial strain, %"):
    """(a) stress(run, mask) and (b) volumetric strain against strain(run) (default: axial
    strain from the start of triaxial compression), over the rows mask(run); each run's line
    labelled label(run)."""
    strain = strain or (lambda run: (run.series["axial_strain"], from_triaxial(run)[0]))
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6, 7), sharex=True)
    for run in runs:
        x, mask = strain(run)
        top.plot(100 * x[mask], stress(run, mask), label=label(run))
        bottom.plot(100 * x[mask], 100 * run.series["volumetric_strain"][mask])
    top.set_ylabel(stress_label)
    top.legend(fontsize=8)
    bottom.set_xlabel(strain_label)
    bottom.set_ylabel("volumetric strain, %")
    for ax in (top, bottom):
        ax.grid(alpha=0.3)
    return fig


def triaxial(runs, args):
    return stress_and_volume(runs, lambda run, mask: run.series["q_over_p0"][mask], "q / p0", boundary_label)


def from_tilting(run):
    """The shear strain, and the rows from the first stage that tilts the cell on."""
    if "shear_strain" not in run.series:
        raise SystemExit(f"{run.folder}: no shear_strain column (a periodic cell's run sheared by "
                         "stage.shear_control)")
    gamma = run.series["shear_strain"]
    tilted = run.series["stage"][np.flatnonzero(gamma != 0.0)]
    if tilted.size == 0:
        raise SystemExit(f"{run.folder}: the cell never tilted")
    return gamma, run.series["stage"] >= tilted[0]


def simple_shear(runs, args):
    """(a) tau / sigma_zz and (b) volumetric strain against the shear strain gamma, from the
    first stage that tilts the cell on, each run labelled with its sphere count."""
    tau = lambda run, mask: run.series["shear_stress_Pa"][mask] / run.series["wall_stress_zz_Pa"][mask]  # noqa: E731
    return stress_and_volume(runs, tau, "tau / sigma_zz", boundary_label, from_tilting, "shear strain gamma, %")


def label_of(run):
    """A creep run's legend: its stress level (stage.stop_mobilisation) where it has one."""
    stages = tomllib.loads((run.folder / "config.toml").read_text()).get("stage", [])
    level = next((s["stop_mobilisation"] for s in stages if "stop_mobilisation" in s), None)
    return f"q/qmax = {level:g} ({run.name})" if level is not None else run.name


def fig6(runs, args):
    return stress_and_volume(runs, lambda run, mask: run.series["q_Pa"][mask] / args.qmax, "q / qmax", label_of)


def rate_history(run):
    """Axial strain rate (1/s) and time since the start of triaxial compression (s):
    the imposed rate while loading, then the log-time windows of each creep stage."""
    mask, time, first = from_triaxial(run)
    loading = mask & (run.series["stage"] == first)
    t = [time[loading[mask]]]
    rate = [run.series["axial_strain_rate_per_s"][loading]]
    window_time, window_rate = run.physical_rates()
    later = run.rates["stage"] > first
    t.append(window_time[later] - run.physical_stage_start_time(first))
    rate.append(window_rate[later])
    t, rate = np.concatenate(t), np.concatenate(rate)
    keep = (t > 0) & (rate > 0)
    return t[keep], rate[keep]


def fig7(runs, args):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for run in runs:
        t, rate = rate_history(run)
        ax.loglog(t, rate * PER_S_TO_PERCENT_PER_MIN, ".-", ms=3, label=label_of(run))
    ax.set_xlabel("time since start of triaxial compression, s")
    ax.set_ylabel("axial strain rate, %/min")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    return fig


def fig8(runs, args):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for run in runs:
        mask, time, _ = from_triaxial(run)
        e1 = run.series["axial_strain"][mask]
        keep = (time > 0) & (e1 > 0)
        ax.loglog(time[keep], 100 * e1[keep], label=label_of(run))
    ax.set_xlabel("time since start of triaxial compression, s")
    ax.set_ylabel("axial strain, %")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    return fig


GAS_CONSTANT = 8.314462618  # J/(mol K)


def rate_at(run, time, stage_name):
    """Physical axial strain rate `time` s after stage `stage_name` began, and the creep slope m:
    the least-squares line of log rate on log time through the windows of that stage and those
    after it that lie within the decade of time before `time`, read at `time`."""
    first = run.stage_index(stage_name)
    start = run.physical_stage_start_time(first)
    t, rate = run.physical_rates()
    t = t - start
    keep = (run.rates["stage"] >= first) & (rate > 0) & (t > time / 10) & (t <= time * 1.0001)
    if np.count_nonzero(keep) < 2:
        return float("nan"), float("nan")
    m, intercept = np.polyfit(np.log10(t[keep]), np.log10(rate[keep]), 1)
    return float(10 ** (intercept + m * np.log10(time))), float(m)


# The paper's Fig. 11 as its text states it: ~3e-3 %/min at 105 kJ/mol, 5 times less at 140.
PAPER_FIG11 = ((105e3, 3e-3), (140e3, 0.6e-3))  # J/mol, %/min at 10 minutes


def fig11(runs, args):
    """One line per packing (sample.seed), each with its own time-rescaling line and ratio."""
    by_seed = {}
    for run in runs:
        contact = tomllib.loads((run.folder / "config.toml").read_text())["contact"]
        rate, m = rate_at(run, args.time, args.stage)
        seed = sample_seed(run)
        by_seed.setdefault(seed, []).append((contact["activation_energy"], rate, m, contact["temperature"], run.name))
        print(f"{run.name}: seed {seed}, dF = {contact['activation_energy'] / 1e3:.4g} kJ/mol: rate {rate:.4g} /s "
              f"({rate * PER_S_TO_PERCENT_PER_MIN:.4g} %/min) at {args.time:g} s, m = {m:.3f}")
    several = len(by_seed) > 1
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for seed, points in sorted(by_seed.items(), key=lambda item: (item[0] is None, item[0])):
        points.sort()
        energy = np.array([p[0] for p in points])
        rate = np.array([p[1] for p in points])
        name = f"seed {seed}" if several else ""
        line, = ax.semilogy(energy / 1e3, rate * PER_S_TO_PERCENT_PER_MIN, "o-",
                            label=f"creepdem, {name}" if several else "creepdem")
        finite = np.isfinite(rate)
        if np.count_nonzero(finite) >= 2:
            m = np.nanmean([p[2] for p in points])
            temperature = points[0][3]
            predicted = rate[finite][0] * np.exp(-(1 + m) * (energy - energy[finite][0]) / (GAS_CONSTANT * temperature))
            ax.semilogy(energy / 1e3, predicted * PER_S_TO_PERCENT_PER_MIN, "--", color=line.get_color(),
                        label=f"time rescaling{', ' + name if several else ''}, -(1+m)/RT with m = {m:.2f}")
            print(f"{name + ': ' if several else ''}measured over predicted, highest dF: {rate[-1] / predicted[-1]:.3g}")
        if len(points) >= 2:
            print(f"{name + ': ' if several else ''}rate ratio, lowest over highest dF: {rate[0] / rate[-1]:.3g} "
                  "(the paper: 5 from 105 to 140 kJ/mol)")
    paper_energy = np.array([PAPER_FIG11[0][0], PAPER_FIG11[1][0]])
    ax.semilogy(paper_energy / 1e3, [PAPER_FIG11[0][1], PAPER_FIG11[1][1]], "s:", color="k",
                label="Kwok & Bolton (2010), q/qmax = 0.29")
    ax.set_xlabel("activation energy dF, kJ/mol")
    ax.set_ylabel(f"axial strain rate at {args.time:g} s of creep, %/min")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    return fig


def stress_ratio(run, stage_name, qmax):
    """q/qmax at the start of the creep stage; qmax from --qmax or the run's triaxial stage
    (stage.peak_deviator_stress in its config.toml)."""
    if qmax is None:
        stages = tomllib.loads((run.folder / "config.toml").read_text()).get("stage", [])
        qmax = next((s["peak_deviator_stress"] for s in stages if "peak_deviator_stress" in s), None)
    if qmax is None:
        raise SystemExit(f"{run.folder}: no stage.peak_deviator_stress in config.toml; give --qmax")
    rows = run.rows(run.stage_index(stage_name))
    return float(run.series["q_Pa"][rows][0]) / qmax


PAPER_FIG10_POINT = (0.29, 3e-3)  # q/qmax, %/min at 10 minutes (105 kJ/mol)


def sample_seed(run):
    """The run's sample.seed (its config.toml), or None for a packing read from a file."""
    sample = tomllib.loads((run.folder / "config.toml").read_text()).get("sample", {})
    return sample.get("seed") if sample.get("source", "generate") == "generate" else None


def fig10(runs, args):
    """One line per packing (sample.seed): runs of several seeds show the scatter between
    samples that look the same."""
    by_seed = {}
    for run in runs:
        ratio = stress_ratio(run, args.stage, args.qmax)
        rate, m = rate_at(run, args.time, args.stage)
        seed = sample_seed(run)
        by_seed.setdefault(seed, []).append((ratio, rate, m))
        print(f"{run.name}: seed {seed}, q/qmax = {ratio:.3f}: rate {rate:.4g} /s "
              f"({rate * PER_S_TO_PERCENT_PER_MIN:.4g} %/min) at {args.time:g} s, m = {m:.3f}")
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6, 7), sharex=True)
    several = len(by_seed) > 1
    for seed, points in sorted(by_seed.items(), key=lambda item: (item[0] is None, item[0])):
        points.sort()
        ratio = np.array([p[0] for p in points])
        label = f"creepdem, seed {seed}" if several else "creepdem"
        line, = top.semilogy(ratio, [p[1] * PER_S_TO_PERCENT_PER_MIN for p in points], "o-", label=label)
        bottom.plot(ratio, [p[2] for p in points], "o-", color=line.get_color(), label=label if several else None)
    top.semilogy(*PAPER_FIG10_POINT, "s", color="k", label="Kwok & Bolton (2010), q/qmax = 0.29")
    top.set_ylabel(f"axial strain rate at {args.time:g} s, %/min")
    top.legend(fontsize=8)
    top.grid(alpha=0.3, which="both")
    bottom.axhspan(-1.0, -0.8, color="0.9", label="the paper: -1 to -0.8")
    bottom.set_xlabel("q/qmax")
    bottom.set_ylabel("creep slope m")
    bottom.legend(fontsize=8)
    bottom.grid(alpha=0.3)
    return fig


def relaxation(runs, args):
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6, 7), sharex=True)
    for run in runs:
        law = tomllib.loads((run.folder / "config.toml").read_text())["contact"]["friction_law"]
        stage = run.stage_index(args.stage)
        rows = run.series["stage"] == stage
        t = run.physical_time()[rows]
        t = t - t[0]
        q = run.series["q_Pa"][rows]
        times, rates = run.relaxation_rates(stage, first_window=1e-3, per_decade=5)
        keep = rates > 0
        early, late = keep & (times <= 1e-2), keep & (times >= 1e-2)
        slopes = [creep_slope(times[k], rates[k]) if np.count_nonzero(k) >= 2 else float("nan") for k in (early, late)]
        print(f"{run.name}: {law}: q {q[0]:.4g} to {q[-1]:.4g} Pa ({1 - q[-1] / q[0]:.3%} fallen) over {t[-1]:.4g} s; "
              f"slope of the rate {slopes[0]:.3f} before 10 ms, {slopes[1]:.3f} after")
        line, = top.semilogx(t[1:], q[1:] / q[0], label=f"{run.name}: {law}")
        bottom.loglog(times[keep], rates[keep], "o-", ms=3, color=line.get_color())
    top.set_ylabel("q / q at the start")
    top.grid(alpha=0.3, which="both")
    top.legend(fontsize=8)
    bottom.set_xlabel("physical time since the stage began, s")
    bottom.set_ylabel("rate of fall of q, Pa/s")
    bottom.grid(alpha=0.3, which="both")
    return fig


FIGURES = {"fig5": fig5, "fig6": fig6, "fig7": fig7, "fig8": fig8, "fig10": fig10, "fig11": fig11,
           "relaxation": relaxation, "triaxial": triaxial, "simple-shear": simple_shear}


def peak(runs):
    """qmax, the strain there and the largest dilatancy rate of each run's triaxial stage."""
    for run in runs:
        loading = run.series["stage"] == run.stage_index("triaxial")
        q = run.series["q_Pa"][loading]
        e1 = run.series["axial_strain"][loading]
        ev = run.series["volumetric_strain"][loading]
        k = int(np.argmax(q))
        # Dilatancy rate over steps of at least 0.1 % axial strain, to see through the noise.
        marks = np.searchsorted(e1, np.arange(e1[0], e1[-1], 1e-3)) if np.all(np.diff(e1) >= 0) else np.arange(len(e1))
        rate = -np.diff(ev[marks]) / np.maximum(np.diff(e1[marks]), 1e-12)
        print(f"{run.name}: qmax = {q[k]:.6g} Pa (q/p0 = {run.series['q_over_p0'][loading][k]:.4g}) "
              f"at e1 = {100 * e1[k]:.3g} %; largest -dev/de1 = {rate.max() if rate.size else float('nan'):.3g}")


def creep_slope(time, rate):
    """Least-squares slope m of log(rate) against log(time): rate ~ t^m (the paper's Fig. 7)."""
    keep = (time > 0) & (rate > 0)
    if np.count_nonzero(keep) < 2:
        return float("nan")
    return float(np.polyfit(np.log10(time[keep]), np.log10(rate[keep]), 1)[0])


def creep(runs, stage_name):
    """Per creep stage: strains, first and last windowed rates, and the slope m of log rate vs log time."""
    for run in runs:
        for row in run.stages:
            if row["name"] != stage_name:
                continue
            index = int(row["stage"])
            windows = run.rates["stage"] == index
            # Physical time and rate (the same as simulated outside accelerated stages).
            t = run.rates.get("physical_time_in_stage_s", run.rates["time_in_stage_s"])[windows]
            rate = run.rates.get("physical_axial_strain_rate_per_s", run.rates["axial_strain_rate_per_s"])[windows]
            rows = run.rows(index)
            e1 = run.series["axial_strain"][rows]
            if t.size == 0 or e1.size == 0:
                print(f"{run.name}: stage {index} '{row['name']}': no creep-rate windows")
                continue
            last_decade = t >= t[-1] / 10
            print(f"{run.name}: stage {index} '{row['name']}': {float(row['duration_s']):.4g} s, e1 {100 * e1[0]:.4g} % to "
                  f"{100 * e1[-1]:.4g} %; rate {rate[0]:.3g} /s at {t[0]:.3g} s, {rate[-1]:.3g} /s at {t[-1]:.3g} s; "
                  f"m = {creep_slope(t, rate):.3f} over all windows, {creep_slope(t[last_decade], rate[last_decade]):.3f} "
                  f"over the last decade")


def decelerating_slope(time, rate, failed):
    """m over the windows from 10 ms on, up to the minimum rate where the stage failed."""
    keep = (time >= 1e-2) & (rate > 0)
    time, rate = time[keep], rate[keep]
    if failed and time.size:
        end = int(np.argmin(rate)) + 1
        time, rate = time[:end], rate[:end]
    return creep_slope(time, rate)


def series(runs, stage_name, qmax, triaxial):
    """Per run of a creep series: q/qmax, creep strain at the end, m over the decelerating part,
    how and when the stage ended, the axial strain and dilatancy rate -dev/de1 there, and (with
    a triaxial run) how far the creep path's ev lies from the triaxial test's at the same e1."""
    reference = None
    if triaxial:
        tri = Run(triaxial)
        rows = tri.series["stage"] == tri.stage_index("triaxial")
        reference = (tri.series["axial_strain"][rows], tri.series["volumetric_strain"][rows])
    print("run,q_over_qmax,end,physical_duration_s,creep_strain,m,axial_strain_at_end,dilatancy_rate_at_end,"
          "ev_minus_triaxial_at_end,steps,onset_time_s,axial_strain_at_onset,dilatancy_rate_at_onset")
    for run in runs:
        index = run.stage_index(stage_name)
        row = run.stages[index]
        rows = run.rows(index)
        e1 = run.series["axial_strain"][rows]
        ev = run.series["volumetric_strain"][rows]
        windows = run.rates["stage"] == index
        t = run.rates["physical_time_in_stage_s"][windows]
        rate = run.rates["physical_axial_strain_rate_per_s"][windows]
        failed = row["end"] == "creep_failure"
        # The dilatancy rate over the last fifth of the creep strain.
        tail = e1 >= e1[0] + 0.8 * (e1[-1] - e1[0])
        de1 = e1[tail][-1] - e1[tail][0]
        dilatancy = -(ev[tail][-1] - ev[tail][0]) / de1 if de1 > 0 else float("nan")
        off = float("nan")
        if reference is not None and reference[0][0] <= e1[-1] <= reference[0][-1]:
            off = ev[-1] - float(np.interp(e1[-1], *reference))
        onset = tertiary_onset(run, rows, t, rate) if failed else (float("nan"),) * 3
        print(f"{run.name},{stress_ratio(run, stage_name, qmax):.4f},{row['end']},{float(row['physical_duration_s']):.6g},"
              f"{e1[-1] - e1[0]:.6g},{decelerating_slope(t, rate, failed):.4f},{e1[-1]:.6g},{dilatancy:.4g},{off:.4g},"
              f"{row['steps']},{onset[0]:.6g},{onset[1]:.6g},{onset[2]:.4g}")


def tertiary_onset(run, rows, t, rate):
    """Where a failed creep stage's rate was lowest (the end of decelerating creep, the onset of
    failure): its physical time, the axial strain there and the dilatancy rate -dev/de1 over
    the rows around it (a tenth of the stage's strain)."""
    lowest = int(np.argmin(rate))
    onset_time = float(t[lowest])
    elapsed = run.series["physical_time_s"][rows] - run.series["physical_time_s"][rows][0]
    e1 = run.series["axial_strain"][rows]
    ev = run.series["volumetric_strain"][rows]
    strain = float(np.interp(onset_time, elapsed, e1))
    near = np.abs(e1 - strain) <= 0.05 * (e1[-1] - e1[0])
    de1 = e1[near][-1] - e1[near][0]
    dilatancy = -(ev[near][-1] - ev[near][0]) / de1 if de1 > 0 else float("nan")
    return onset_time, strain, dilatancy


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("figure", choices=sorted(FIGURES) + ["peak", "creep", "series"])
    parser.add_argument("--triaxial", help="series: a triaxial run of the same sample, for the creep paths' ev")
    parser.add_argument("runs", nargs="+", help="run folders written by creepdem run --out")
    parser.add_argument("--out", help="PNG file to write (figures)")
    parser.add_argument("--qmax", type=float, default=None, help="fig6, fig10: peak deviator stress qmax, Pa")
    parser.add_argument("--stage", default="creep",
                        help="creep, fig10, fig11: name of the creep stage (default: creep); relaxation: of the "
                             "relaxation stage")
    parser.add_argument("--time", type=float, default=600.0,
                        help="fig10, fig11: physical time after the creep stage began, s (default 600: 10 minutes)")
    args = parser.parse_args(argv)
    if args.figure == "peak":
        peak([Run(folder) for folder in args.runs])
        return
    if args.figure == "creep":
        creep([Run(folder) for folder in args.runs], args.stage)
        return
    if args.figure == "series":
        series([Run(folder) for folder in args.runs], args.stage, args.qmax, args.triaxial)
        return
    if not args.out:
        parser.error(f"{args.figure} needs --out FILE.png")
    if args.figure == "fig6" and not args.qmax:
        parser.error("fig6 needs --qmax (the peak q of a monotonic triaxial test, Pa)")
    runs = [Run(folder) for folder in args.runs]
    fig = FIGURES[args.figure](runs, args)
    fig.tight_layout()
    partial = Path(args.out).with_suffix(".part.png")
    fig.savefig(partial, dpi=150)
    partial.replace(args.out)  # whole or absent
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
