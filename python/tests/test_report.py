"""The HTML report of a small run: one page whose figures are in it, its stages table is the
run's stages.csv, its creep slope is the one computed from creep_rates.csv, and the force
chains appear only where the run wrote snapshots."""
import base64
import os
import re
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
import report  # noqa: E402
from creepdem_results import Run  # noqa: E402
from plot_kwok2010 import creep_slope  # noqa: E402

CLI = os.environ.get("CREEPDEM_CLI", str(ROOT / "build" / "creepdem"))


def small_run(folder, snapshots):
    text = (ROOT / "examples" / "kwok2010" / "small" / "creep_low_rate_process.toml").read_text()
    if snapshots:
        text = text.replace("every_steps = 200", "every_steps = 200\nsnapshot_every_steps = 5000")
    (folder / "scenario.toml").write_text(text)
    subprocess.run([CLI, "run", str(folder / "scenario.toml"), "--out", str(folder / "out")], check=True,
                   capture_output=True)
    return folder / "out"


@pytest.fixture(scope="module")
def with_snapshots(tmp_path_factory):
    return small_run(tmp_path_factory.mktemp("report"), snapshots=True)


class Page(HTMLParser):
    """The page's images, headings and table rows."""

    def __init__(self):
        super().__init__()
        self.images, self.headings, self.rows, self._in = [], [], [], None

    def handle_starttag(self, tag, attrs):
        if tag == "img":
            self.images.append(dict(attrs)["src"])
        if tag in ("h2", "td"):
            self._in = tag
        if tag == "tr":
            self.rows.append([])

    def handle_endtag(self, tag):
        self._in = None

    def handle_data(self, data):
        if self._in == "h2":
            self.headings.append(data)
        elif self._in == "td":
            self.rows[-1].append(data)


def page_of(run_folder, tmp_path):
    out = tmp_path / "report.html"
    report.main([str(run_folder), "--out", str(out)])
    page = Page()
    page.feed(out.read_text())
    return page, out.read_text()


def test_report_holds_its_figures_and_the_stages(with_snapshots, tmp_path):
    page, _ = page_of(with_snapshots, tmp_path)
    assert page.headings[:4] == ["Stages", "Stress and strain", "Creep", "Force chains"]
    assert len(page.images) == 4
    for src in page.images:
        data = base64.b64decode(src.removeprefix("data:image/png;base64,"))
        assert data.startswith(b"\x89PNG") and len(data) > 10_000  # a real picture
    run = Run(with_snapshots)
    names = [s["name"] for s in run.stages]
    table = [r for r in page.rows if len(r) == 11]
    assert [r[1] for r in table] == names
    assert [r[2] for r in table] == [s["end"] for s in run.stages]
    assert [int(r[5]) for r in table] == [int(s["steps"]) for s in run.stages]


def test_creep_slope_is_that_of_the_rates(with_snapshots, tmp_path):
    _, text = page_of(with_snapshots, tmp_path)
    run = Run(with_snapshots)
    creep = run.stage_index("creep")
    windows = run.rates["stage"] == creep
    t, rate = run.rates["time_in_stage_s"][windows], run.rates["axial_strain_rate_per_s"][windows]
    expected = creep_slope(t, rate)
    assert -1.5 < expected < -0.1  # primary creep: the rate falls with time
    # The legend's m (in the figure, an image) comes from the windows the report picks: the
    # creep stage alone, every window with a positive rate.
    stages = report.creep_stages(run, report.tomllib.loads((with_snapshots / "config.toml").read_text())["stage"])
    assert [s[0] for s in stages] == [creep]
    keep = (t > 0) & (rate > 0)
    assert np.array_equal(stages[0][2], t[keep]) and np.array_equal(stages[0][3], rate[keep])
    assert creep_slope(stages[0][2], stages[0][3]) == expected
    assert "<h2>run.log</h2>" in text


def test_no_force_chains_without_snapshots(tmp_path):
    page, _ = page_of(small_run(tmp_path, snapshots=False), tmp_path)
    assert "Force chains" not in page.headings
    assert len(page.images) == 3


def test_sweep_report_tables_every_run_and_overlays_their_creep(tmp_path):
    scenario = ROOT / "examples" / "kwok2010" / "small" / "creep_low_rate_process.toml"
    (tmp_path / "sweep.toml").write_text(f'scenario = "{scenario}"\n[values]\n"stage.creep.temperature" = [293.0, 333.0]\n')
    subprocess.run([CLI, "sweep", str(tmp_path / "sweep.toml"), "--out", str(tmp_path / "sweep")], check=True,
                   capture_output=True)
    page, text = page_of(tmp_path / "sweep", tmp_path)
    assert "creepdem sweep: sweep" in text
    assert page.headings == ["Runs", "Creep"]
    runs = [r for r in page.rows if r and r[1].startswith("run_")]
    assert [r[1] for r in runs] == ["run_000", "run_001"]
    assert [r[2] for r in runs] == ["293", "333"] and all(r[3] == "finished" for r in runs)
    assert len(page.images) == 1


def test_a_relaxation_stage_gets_its_rates_of_fall(relaxation_run, tmp_path):
    run = Run(relaxation_run)
    stages = report.relaxation_stages(run, report.tomllib.loads((relaxation_run / "config.toml").read_text())["stage"])
    assert [s[0] for s in stages] == [run.stage_index("relaxation")]  # the shearing stage is not one
    _, _, t, rate = stages[0]
    assert (rate > 0).all() and len(t) >= 5
    assert rate[-1] < rate[0]  # relaxation slows
    page, _ = page_of(relaxation_run, tmp_path)
    assert "Relaxation" in page.headings



def test_creep_in_simple_shear_is_read_from_the_shear_strain(tmp_path):
    # The small periodic cell sheared a little, then held at its shear stress for 10 ms with its
    # creep read from the shear strain: the report's creep rates are the shear strain's.
    text = (ROOT / "examples" / "periodic" / "small_periodic.toml").read_text()
    text = text[:text.index('[[stage]]\nname = "triaxial"')] + (
        '[[stage]]\nname = "simple shear"\naxial_control = "stress"\naxial_stress = 2e5\n'
        'lateral_control = "fixed"\nshear_control = "rate"\nshear_rate = 1.0\nmax_duration = 0.005\n'
        '[[stage]]\nname = "creep"\naxial_control = "stress"\naxial_stress = 2e5\nlateral_control = "fixed"\n'
        'shear_control = "stress"\nhold_shear_stress = true\ncreep_strain = "shear"\nmax_duration = 0.01\n')
    (tmp_path / "shear.toml").write_text(text)
    out = tmp_path / "out"
    subprocess.run([CLI, "run", str(tmp_path / "shear.toml"), "--out", str(out)], check=True, capture_output=True)
    run = Run(out)
    stages = report.creep_stages(run, report.tomllib.loads((out / "config.toml").read_text())["stage"])
    assert [(s[0], s[1]) for s in stages] == [(2, "creep (shear strain)")]
    windows = run.rates["stage"] == 2
    rate = run.rates["shear_strain_rate_per_s"][windows]
    assert np.array_equal(stages[0][3], rate[rate > 0])
    assert not np.array_equal(rate, run.rates["axial_strain_rate_per_s"][windows])
