"""The figure script on a real (small) run: every figure is written and has content."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
import plot_kwok2010  # noqa: E402
from creepdem_results import Run  # noqa: E402

CLI = os.environ.get("CREEPDEM_CLI", str(ROOT / "build" / "creepdem"))


@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "creep_low"
    scenario = ROOT / "examples" / "kwok2010" / "small" / "creep_low_rate_process.toml"
    subprocess.run([CLI, "run", str(scenario), "--out", str(out)], check=True, capture_output=True)
    return out


def test_run_reader_finds_stages_and_columns(small_run):
    run = Run(small_run)
    assert [s["name"] for s in run.stages] == ["isotropic", "triaxial", "creep"]
    assert run.stage_index("creep") == 2
    assert len(run.series["time_s"]) == len(run.series["q_over_p0"]) > 10
    # Creep-rate windows exist for the creep stage and decay (primary creep).
    creep = run.rates["stage"] == 2
    rates = run.rates["axial_strain_rate_per_s"][creep]
    assert rates[-1] < 0.1 * rates[0]


@pytest.mark.parametrize("figure", ["fig5", "fig6", "fig7", "fig8", "triaxial"])
def test_figures_are_written(small_run, tmp_path, figure):
    out = tmp_path / f"{figure}.png"
    extra = ["--qmax", "1.6e6"] if figure == "fig6" else []
    plot_kwok2010.main([figure, str(small_run), "--out", str(out)] + extra)
    assert out.stat().st_size > 10_000  # a real picture, not an empty canvas
    assert not out.with_suffix(".part.png").exists()


def test_simple_shear_figure(small_run, tmp_path):
    # A periodic cell sheared by its tilt for a few milliseconds: the figure is drawn from it...
    text = (ROOT / "examples" / "periodic" / "small_periodic.toml").read_text()
    text = text[:text.index("[[stage]]\nname = \"triaxial\"")] + (
        '[[stage]]\nname = "simple shear"\naxial_control = "stress"\naxial_stress = 2e5\n'
        'lateral_control = "fixed"\nshear_control = "rate"\nshear_rate = 1.0\nmax_duration = 0.005\n')
    scenario = tmp_path / "shear.toml"
    scenario.write_text(text)
    run = tmp_path / "shear"
    subprocess.run([CLI, "run", str(scenario), "--out", str(run)], check=True, capture_output=True)
    out = tmp_path / "simple_shear.png"
    plot_kwok2010.main(["simple-shear", str(run), "--out", str(out)])
    assert out.stat().st_size > 10_000
    assert Run(run).series["shear_strain"][-1] == pytest.approx(0.005, rel=1e-2)
    # ... and a walled run, which has no shear strain, is refused with the reason.
    with pytest.raises(SystemExit, match="no shear_strain column"):
        plot_kwok2010.main(["simple-shear", str(small_run), "--out", str(tmp_path / "none.png")])


def test_triaxial_figure_names_each_runs_boundary(small_run):
    label = plot_kwok2010.boundary_label(Run(small_run))
    assert "walls" in label and "spheres" in label


def test_peak_reports_qmax(small_run, capsys):
    plot_kwok2010.main(["peak", str(small_run)])
    out = capsys.readouterr().out
    assert "qmax = " in out and "largest -dev/de1" in out


def test_creep_slope_recovers_a_power_law():
    # rate = 3e-3 t^-0.8 exactly: the log-log fit returns m = -0.8 to round-off.
    t = np.logspace(-4, 0, 30)
    assert plot_kwok2010.creep_slope(t, 3e-3 * t ** -0.8) == pytest.approx(-0.8, abs=1e-12)


def test_creep_reports_a_decelerating_slope(small_run, capsys):
    plot_kwok2010.main(["creep", str(small_run)])
    out = capsys.readouterr().out
    assert "stage 2 'creep'" in out
    m = float(out.split("m = ")[1].split()[0])
    assert m < -0.3  # primary creep decelerates (the paper: -0.8 to -1)


@pytest.fixture(scope="module")
def two_energies(tmp_path_factory):
    """The small low-stress creep test at dF = 105 and 140 kJ/mol (a sweep of two runs)."""
    folder = tmp_path_factory.mktemp("fig11")
    scenario = ROOT / "examples" / "kwok2010" / "small" / "creep_low_rate_process.toml"
    (folder / "sweep.toml").write_text(f'scenario = "{scenario}"\n[values]\n"contact.activation_energy" = [105e3, 140e3]\n')
    subprocess.run([CLI, "sweep", str(folder / "sweep.toml"), "--out", str(folder / "runs")], check=True,
                   capture_output=True)
    return [folder / "runs" / "run_000", folder / "runs" / "run_001"]


def test_fig11_rate_at_a_time_against_activation_energy(two_energies, tmp_path, capsys):
    out = tmp_path / "fig11.png"
    plot_kwok2010.main(["fig11", *map(str, two_energies), "--time", "0.01", "--out", str(out)])
    assert out.stat().st_size > 10_000
    printed = capsys.readouterr().out
    rates = [float(line.split("rate ")[1].split(" /s")[0]) for line in printed.splitlines() if " /s (" in line]
    slopes = [float(line.split("m = ")[1]) for line in printed.splitlines() if " /s (" in line]
    assert len(rates) == 2 and all(np.isfinite(rates))
    assert rates[1] < rates[0]  # the higher activation energy creeps more slowly (Fig. 12)
    assert all(m < 0 for m in slopes)  # primary creep at both: the rate falls with time
    assert all("seed 7, dF" in line for line in printed.splitlines() if " /s (" in line)  # one packing: one line
    # The rate read at 10 ms is the fitted line's: within the spread of the windows around it.
    run = Run(two_energies[0])
    t, rate = run.physical_rates()
    creep = run.rates["stage"] == 2
    t, rate = t[creep] - run.physical_stage_start_time(2), rate[creep]
    near = np.abs(np.log10(t / 0.01)) < 0.15
    assert rate[near].min() / 1.5 < rates[0] < 1.5 * rate[near].max()


def test_fig10_rate_and_slope_against_stress_ratio(small_run, tmp_path, capsys):
    # The small low-stress creep test stops at q = 0.3 MPa: with --qmax 1.5e6 its q/qmax is 0.2.
    out = tmp_path / "fig10.png"
    plot_kwok2010.main(["fig10", str(small_run), "--time", "0.01", "--qmax", "1.5e6", "--out", str(out)])
    assert out.stat().st_size > 10_000
    line = [l for l in capsys.readouterr().out.splitlines() if "q/qmax" in l][0]
    assert abs(float(line.split("q/qmax = ")[1].split(":")[0]) - 0.3e6 / 1.5e6) < 0.005  # q within 0.5 % of the stop
    assert float(line.split("rate ")[1].split(" /s")[0]) > 0
    assert float(line.split("m = ")[1]) < 0  # primary creep
    assert "seed 7," in line  # the packing, from the run's config.toml


def test_series_table_reads_each_creep_stage(small_run, capsys):
    plot_kwok2010.main(["series", str(small_run), "--qmax", "1.5e6", "--triaxial", str(small_run)])
    header, row = capsys.readouterr().out.strip().splitlines()
    values = dict(zip(header.split(","), row.split(",")))
    assert abs(float(values["q_over_qmax"]) - 0.2) < 0.005
    assert values["end"] == "duration_elapsed"
    run = Run(small_run)
    creep = run.series["axial_strain"][run.rows(2)]
    assert abs(float(values["creep_strain"]) - (creep[-1] - creep[0])) < 1e-9
    assert float(values["m"]) < 0


def test_tertiary_onset_is_where_the_rate_is_lowest():
    """A creep curve e1 = 0.01 + 1e-3 ((t - 1)^3 + t) (rate 3(t-1)^2 + 1, lowest at t = 1) with
    ev = -0.5 (e1 - 0.01): the onset at t = 1, e1 = 0.011, dilatancy rate 0.5."""
    class Fake:
        pass
    t = np.linspace(0.0, 2.0, 2001)
    e1 = 0.01 + 1e-3 * ((t - 1.0) ** 3 + t)
    fake = Fake()
    fake.series = {"physical_time_s": t + 5.0, "axial_strain": e1, "volumetric_strain": -0.5 * (e1 - 0.01)}
    rows = np.ones_like(t, dtype=bool)
    windows = np.linspace(0.05, 1.95, 39)
    rate = 1e-3 * (3.0 * (windows - 1.0) ** 2 + 1.0)
    onset_time, strain, dilatancy = plot_kwok2010.tertiary_onset(fake, rows, windows, rate)
    assert onset_time == pytest.approx(1.0)
    assert strain == pytest.approx(0.011, rel=1e-6)
    assert dilatancy == pytest.approx(0.5, rel=1e-9)


def test_relaxation_figure_reads_the_fall_of_q(relaxation_run, tmp_path, capsys):
    out = tmp_path / "relaxation.png"
    plot_kwok2010.main(["relaxation", str(relaxation_run), "--stage", "relaxation", "--out", str(out)])
    assert out.stat().st_size > 10_000
    line = [l for l in capsys.readouterr().out.splitlines() if "fallen" in l][0]
    assert "rate_process" in line
    run = Run(relaxation_run)
    q = run.series["q_Pa"][run.series["stage"] == run.stage_index("relaxation")]
    assert f"({1 - q[-1] / q[0]:.3%} fallen)" in line  # the fall of q over the stage, from timeseries.csv
    assert 0 < 1 - q[-1] / q[0] < 1
    assert float(line.split("slope of the rate ")[1].split(" before")[0]) < 0  # relaxation slows
