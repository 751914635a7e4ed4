#!/usr/bin/python3
"""A self-contained HTML report of one creepdem run folder, or of a sweep's folder: the scenario, how each stage
ended, stress-strain, volume change and stresses against time, the creep rates on log axes
with their slope m, the force chains of the last ParaView snapshot (if the run wrote any)
and the run's log. Figures are embedded as PNG, so the one file can be mailed or archived.

  /usr/bin/python3 python/report.py RUN [--out RUN/report.html]

A sweep's folder (with sweep.csv) gets the table of its runs and their creep curves overlaid:
strain rate and creep strain against physical time since creep began.
"""
import argparse
import base64
import csv
import html
import io
import sys
import tomllib
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from creepdem_results import Run, read_vtp  # noqa: E402
from plot_kwok2010 import creep_slope  # noqa: E402

STYLE = """
body { font-family: sans-serif; max-width: 70em; margin: 2em auto; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; font-size: 90%; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.6em; text-align: right; }
th { background: #eee; } td.text { text-align: left; }
pre { background: #f6f6f6; padding: 0.8em; overflow-x: auto; font-size: 85%; }
img { max-width: 100%; }
"""


def png(fig):
    """The figure as an <img> whose data are in the page."""
    buffer = io.BytesIO()
    fig.tight_layout()
    fig.savefig(buffer, format="png", dpi=110)
    plt.close(fig)
    return f'<img alt="figure" src="data:image/png;base64,{base64.b64encode(buffer.getvalue()).decode()}">'


def stage_spans(run):
    """(index, name, row mask) of each stage with rows."""
    return [(int(s["stage"]), s["name"], run.rows(int(s["stage"]))) for s in run.stages]


def stress_strain_figure(run):
    fig, (q_axis, v_axis) = plt.subplots(1, 2, figsize=(10, 4))
    for index, name, rows in stage_spans(run):
        e1 = 100 * run.series["axial_strain"][rows]
        q_axis.plot(e1, run.series["q_Pa"][rows] / 1e6, label=f"{index} {name}")
        v_axis.plot(e1, 100 * run.series["volumetric_strain"][rows], label=f"{index} {name}")
    q_axis.set_ylabel("deviator stress q, MPa")
    v_axis.set_ylabel("volumetric strain, % (contraction positive)")
    for ax in (q_axis, v_axis):
        ax.set_xlabel("axial strain, %")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    return fig


def stresses_in_time_figure(run):
    fig, ax = plt.subplots(figsize=(10, 3.5))
    t = run.physical_time()
    for column, label in [("wall_stress_xx_Pa", "sigma_xx"), ("wall_stress_yy_Pa", "sigma_yy"),
                          ("wall_stress_zz_Pa", "sigma_zz (axial)"), ("p_Pa", "p"), ("q_Pa", "q")]:
        ax.plot(t, run.series[column] / 1e6, label=label)
    for k in range(1, len(run.stages)):
        ax.axvline(run.physical_stage_start_time(k), color="grey", lw=0.6, ls=":")
    ax.set_xlabel("physical time, s")
    ax.set_ylabel("stress, MPa")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=5)
    return fig


def is_creep_stage(stage_row, settings):
    """A creep stage holds the axial or shear stress it began with, or is named creep."""
    held = settings.get("hold_axial_stress") or settings.get("hold_shear_stress")
    return bool(held) or "creep" in stage_row["name"]


def creep_stages(run, stage_settings):
    """(index, name, time in stage, rate) of the creep stages (holding the axial or shear
    stress they began with, or named creep) with at least two rising-strain log-time rate
    windows: of the axial strain, or of the shear strain where the stage reads its creep from it
    (stage.creep_strain = "shear"; its name then says so)."""
    out = []
    for s, settings in zip(run.stages, stage_settings):
        if not is_creep_stage(s, settings):
            continue
        windows = run.rates["stage"] == int(s["stage"])
        strain = "shear" if settings.get("creep_strain") == "shear" else "axial"
        # Physical time and rate (the same as simulated outside accelerated stages).
        t = run.rates.get("physical_time_in_stage_s", run.rates["time_in_stage_s"])[windows]
        rate = run.rates.get(f"physical_{strain}_strain_rate_per_s", run.rates[f"{strain}_strain_rate_per_s"])[windows]
        keep = (t > 0) & (rate > 0)
        if np.count_nonzero(keep) >= 2:
            name = s["name"] if strain == "axial" else f"{s['name']} (shear strain)"
            out.append((int(s["stage"]), name, t[keep], rate[keep]))
    return out


def is_relaxation_stage(settings):
    """A relaxation stage holds the platens still (stage.axial_control = "fixed") while a
    deviator stress remains to relax."""
    return settings.get("axial_control") == "fixed"


def relaxation_stages(run, stage_settings):
    """(index, name, time in stage, rate of fall of q) of the relaxation stages whose deviator
    stress falls over at least two log-time windows (Run.relaxation_rates, from the first row's
    time step onwards)."""
    out = []
    for s, settings in zip(run.stages, stage_settings):
        if not is_relaxation_stage(settings):
            continue
        index = int(s["stage"])
        rows = run.series["stage"] == index
        if np.count_nonzero(rows) < 3:
            continue
        t = run.physical_time()[rows]
        first_window = max(t[1] - t[0], 1e-12)  # the first row's spacing: the shortest window the rows resolve
        times, rates = run.relaxation_rates(index, first_window=first_window, per_decade=5)
        keep = rates > 0
        if np.count_nonzero(keep) >= 2:
            out.append((index, s["name"], times[keep], rates[keep]))
    return out


def rate_figure(stages, rate_label, slope_label):
    """Each stage's (time, rate) on log axes, labelled with its log-log slope."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for index, name, t, rate in stages:
        ax.loglog(t, rate, ".-", ms=3, label=f"{index} {name}: {slope_label} {creep_slope(t, rate):.3f}")
    ax.set_xlabel("physical time since the stage began, s")
    ax.set_ylabel(rate_label)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return fig


def force_chain_figure(spheres_file, contacts_file, time):
    """The contacts whose both spheres' centres lie within a mean diameter of the middle plane
    of y (two layers of spheres), drawn on the x-z plane, line width and colour from the
    normal force."""
    spheres, contacts = read_vtp(spheres_file), read_vtp(contacts_file)
    centres = spheres["Points/"]
    ends = contacts["Lines/connectivity"].reshape(-1, 2)
    force = contacts["CellData/normal_force_N"]
    y = centres[:, 1]
    middle, half_slab = 0.5 * (y.min() + y.max()), spheres["PointData/diameter_m"].mean()
    in_slab = (np.abs(y[ends[:, 0]] - middle) < half_slab) & (np.abs(y[ends[:, 1]] - middle) < half_slab)
    segments = centres[ends[in_slab]][:, :, [0, 2]] * 1e3
    shown = force[in_slab]
    fig, ax = plt.subplots(figsize=(5, 8))
    if shown.size:
        mean = force.mean()
        lines = LineCollection(segments, linewidths=0.3 + 1.5 * shown / mean, array=shown, cmap="viridis")
        ax.add_collection(lines)
        fig.colorbar(lines, ax=ax, label="normal force, N")
    ax.set_aspect("equal")
    ax.autoscale()
    ax.set_xlabel("x, mm")
    ax.set_ylabel("z, mm (axial)")
    ax.set_title(f"force chains at t = {time:.4g} s, y within a diameter of the middle", fontsize=9)
    return fig


def table(header, rows, text_columns=()):
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(
        f'<td class="text">{html.escape(str(v))}</td>' if k in text_columns else f"<td>{html.escape(str(v))}</td>"
        for k, v in enumerate(row)) + "</tr>" for row in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def number(text):
    return f"{float(text):.6g}"


def report(folder):
    run = Run(folder)
    config = tomllib.loads((run.folder / "config.toml").read_text())
    parts = [f"<h1>creepdem run: {html.escape(run.name)}</h1>"]
    final = run.folder / "final_state.csv"
    if final.exists():
        parts.append(f"<p>{html.escape(final.open().readline().lstrip('# ').strip())}; "
                     f"friction law {html.escape(str(config['contact']['friction_law']))}.</p>")
    parts.append("<h2>Stages</h2>")
    parts.append(table(["stage", "name", "end", "start, s", "duration, s", "steps", "p, Pa", "q, Pa", "axial strain",
                        "volumetric strain", "porosity"],
                       [[s["stage"], s["name"], s["end"], number(s["start_time_s"]), number(s["duration_s"]), s["steps"],
                         number(s["p_Pa"]), number(s["q_Pa"]), number(s["axial_strain"]),
                         number(s["volumetric_strain"]), number(s["porosity"])] for s in run.stages],
                       text_columns=(1, 2)))
    parts.append("<h2>Stress and strain</h2>" + png(stress_strain_figure(run)) + png(stresses_in_time_figure(run)))
    creeping = creep_stages(run, config.get("stage", []))
    if creeping:
        parts.append("<h2>Creep</h2><p>Axial strain rate (shear strain rate where a stage reads its creep "
                     "from the shear strain) over windows evenly spaced in log time (creep_rates.csv); m is "
                     "the least-squares slope of log rate on log time.</p>")
        parts.append(png(rate_figure(creeping, "strain rate, 1/s", "m =")))
    relaxing = relaxation_stages(run, config.get("stage", []))
    if relaxing:
        parts.append("<h2>Relaxation</h2><p>The rate of fall of the deviator stress with the platens held, over "
                     "windows evenly spaced in log time (from timeseries.csv, linear between rows); the slope is "
                     "that of log rate on log time.</p>")
        parts.append(png(rate_figure(relaxing, "rate of fall of the deviator stress q, Pa/s", "slope")))
    snapshots = run.snapshots()
    if snapshots:
        time, files = snapshots[-1]
        parts.append(f"<h2>Force chains</h2><p>From the last of {len(snapshots)} ParaView snapshots "
                     "(snapshots.pvd opens them all in ParaView).</p>")
        parts.append(png(force_chain_figure(files["spheres"], files["contacts"], time)))
    parts.append("<h2>Scenario (config.toml)</h2>")
    for section, keys in config.items():
        if isinstance(keys, dict):
            parts.append(f"<h3>[{html.escape(section)}]</h3>" +
                         table(["key", "value"], [[k, v] for k, v in keys.items()], text_columns=(0, 1)))
    stages = config.get("stage", [])
    if stages:
        parts.append(table(["stage", "settings"], [[k, ", ".join(f"{a} = {b}" for a, b in s.items())]
                                                   for k, s in enumerate(stages)], text_columns=(1,)))
    log = run.folder / "run.log"
    if log.exists():
        parts.append("<h2>run.log</h2><pre>" + html.escape(log.read_text()) + "</pre>")
    return (f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><link rel=\"icon\" href=\"data:,\"><title>creepdem: {html.escape(run.name)}</title>"
            f"<style>{STYLE}</style></head><body>\n" + "\n".join(parts) + "\n</body></html>\n")


def creep_start(run, stage_settings):
    """Index of the first creep stage (holding its axial stress, or named creep), or None."""
    for s, settings in zip(run.stages, stage_settings):
        if is_creep_stage(s, settings):
            return int(s["stage"])
    return None


def sweep_creep_figure(runs):
    """Each run's windowed strain rate and creep strain from the start of its first creep stage."""
    fig, (rate_axis, strain_axis) = plt.subplots(1, 2, figsize=(11, 4.5))
    for label, run, first in runs:
        start = run.physical_stage_start_time(first)
        t, rate = run.physical_rates()
        keep = (run.rates["stage"] >= first) & (rate > 0) & (t > start)
        rate_axis.loglog(t[keep] - start, rate[keep], ".-", ms=2, label=label)
        rows = run.series["stage"] >= first
        ts = run.physical_time()[rows] - start
        e1 = run.series["axial_strain"][rows]
        strain_axis.semilogx(ts[ts > 0], 100 * (e1[ts > 0] - e1[0]), label=label)
    rate_axis.set_ylabel("axial strain rate, 1/s")
    strain_axis.set_ylabel("creep strain, %")
    for ax in (rate_axis, strain_axis):
        ax.set_xlabel("physical time since creep began, s")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    return fig


def sweep_report(folder):
    folder = Path(folder)
    with open(folder / "sweep.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    header = list(rows[0].keys()) if rows else []
    swept = header[2:header.index("status")] if "status" in header else []
    parts = [f"<h1>creepdem sweep: {html.escape(folder.name)}</h1>",
             f"<p>{len(rows)} runs; swept: {html.escape(', '.join(swept))}.</p>", "<h2>Runs</h2>",
             table(header, [[r[h] for h in header] for r in rows], text_columns=(1, header.index("status"))
                   if "status" in header else (1,))]
    curves = []
    for r in rows:
        if r.get("status") != "finished":
            continue
        run = Run(folder / r["folder"])
        settings = tomllib.loads((run.folder / "config.toml").read_text()).get("stage", [])
        first = creep_start(run, settings)
        if first is not None:
            curves.append((f"{r['folder']}: " + ", ".join(f"{k} = {r[k]}" for k in swept), run, first))
    if curves:
        parts.append("<h2>Creep</h2>" + png(sweep_creep_figure(curves)))
    return (f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><link rel=\"icon\" href=\"data:,\"><title>creepdem sweep: {html.escape(folder.name)}"
            f"</title><style>{STYLE}</style></head><body>\n" + "\n".join(parts) + "\n</body></html>\n")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run", help="a run folder (creepdem run --out) or a sweep's folder (creepdem sweep --out)")
    parser.add_argument("--out", help="HTML file to write (default: RUN/report.html)")
    args = parser.parse_args(argv)
    out = Path(args.out) if args.out else Path(args.run) / "report.html"
    text = sweep_report(args.run) if (Path(args.run) / "sweep.csv").exists() else report(args.run)
    partial = out.with_suffix(".part.html")
    partial.write_text(text)
    partial.replace(out)  # whole or absent
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
