"""The documentation site and the HTML run report, looked at in headless Chromium: every page
loads with no console error, exception or failed load, and every image is displayed."""
import os
import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]

try:
    import browser
except ImportError as error:  # python3-websocket missing
    browser = None
    missing_module = str(error)

needs_browser = pytest.mark.skipif(
    browser is None or browser.CHROMIUM is None,
    reason="headless Chromium is not available: apt-get install chromium python3-websocket "
           "(scripts/install-deps does), then these pages are checked in it")


def cli():
    path = pathlib.Path(os.environ.get("CREEPDEM_CLI", ROOT / "build" / "creepdem"))
    if not path.exists():
        pytest.skip(f"no creepdem executable at {path}: build first, or set CREEPDEM_CLI")
    return path


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    if shutil.which("mkdocs") is None:
        pytest.skip("mkdocs is not installed: apt-get install mkdocs (scripts/install-deps does)")
    folder = tmp_path_factory.mktemp("site")
    built = subprocess.run(["mkdocs", "build", "--strict", "--quiet", "--config-file", str(ROOT / "mkdocs.yml"),
                            "--site-dir", str(folder)], capture_output=True, text=True)
    assert built.returncode == 0, f"mkdocs build --strict failed:\n{built.stdout}\n{built.stderr}"
    return folder


def test_the_site_builds_with_every_page(site):
    pages = {p.name for p in site.glob("*.html")}
    for page in ("index", "guide", "keys", "physics", "engine", "results", "performance", "engineering-notes"):
        assert f"{page}.html" in pages, f"{page}.html missing from the built site: {sorted(pages)}"
    assert (site / "figures" / "creep_series_40s_fig7.png").exists()


@needs_browser
def test_every_site_page_displays_in_chromium(site):
    pages = sorted(p.name for p in site.glob("*.html"))
    with browser.served(site) as base:
        seen = browser.open_pages([f"{base}/{page}" for page in pages])
    faults = [f"{url}: {fault}" for url, (found, _) in seen.items() for fault in found]
    assert not faults, "\n".join(faults)
    images = {url.rsplit("/", 1)[1]: count for url, (_, count) in seen.items()}
    assert images["index.html"] >= 1 and images["results.html"] >= 3, images


@needs_browser
def test_the_run_report_displays_in_chromium(tmp_path):
    scenario = tmp_path / "scenario.toml"
    scenario.write_text((ROOT / "examples" / "small_generate.toml").read_text().replace(
        "[output]\n", "[output]\nsnapshot_every_steps = 1000\n"))
    run = tmp_path / "run"
    subprocess.run([str(cli()), "run", str(scenario), "--out", str(run)], check=True, capture_output=True)
    subprocess.run([sys.executable, str(ROOT / "python" / "report.py"), str(run)], check=True, capture_output=True)
    with browser.served(run) as base:
        (faults, images), = browser.open_pages([f"{base}/report.html"]).values()
    assert not faults, "\n".join(faults)
    assert images >= 3, f"the report shows {images} figures"


@needs_browser
def test_the_browser_check_sees_what_goes_wrong(tmp_path):
    # The check itself on a page made to fail: a check that cannot fail proves nothing.
    (tmp_path / "bad.html").write_text(
        '<!DOCTYPE html><html><head><link rel="icon" href="data:,"></head><body>'
        '<img src="missing.png"><script>console.error("drawn wrong"); undefined_function();</script></body></html>')
    with browser.served(tmp_path) as base:
        (faults, images), = browser.open_pages([f"{base}/bad.html"]).values()
    text = "\n".join(faults)
    assert images == 1
    assert "console error: drawn wrong" in text and "undefined_function" in text
    assert "image not displayed" in text and "404" in text, text
