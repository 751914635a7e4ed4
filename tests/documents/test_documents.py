"""The documents speak of the product: sizes, links, licence, and no words of project bookkeeping.

The wording rule is kept as CRC-32s of lower-case words and phrases, so that this file does not
itself contain what it forbids. Add a phrase with zlib.crc32(phrase.encode()).
"""
import pathlib
import re
import subprocess
import zlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]

# Single words that never describe the product (as a word: any case, any position).
FORBIDDEN_WORDS = {3494172116, 2590022931}
# Phrases of two to four words.
FORBIDDEN_PHRASES = {1341373463, 1425295686, 1122340654, 982830619, 3348768587}
# A word that must not be followed by a number or '#': a work item's number.
NUMBERED_WORDS = {313336638, 3665657731}

CHECKED = ("README.md", "CHANGELOG.md", "LICENSE", "CMakeLists.txt", "docs/", "src/", "apps/", "python/",
           "scripts/", "examples/", "bench/", "tests/", "cmake/", ".ci/", "mkdocs.yml", "packaging/")
TEXT_SUFFIXES = {"", ".md", ".txt", ".cpp", ".hpp", ".h", ".py", ".toml", ".cmake", ".yml", ".yaml", ".sh",
                 ".csv", ".in", ".css", ".js", ".html"}


def tracked_text_files():
    listed = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=ROOT, capture_output=True, check=True).stdout
    for name in listed.decode().split("\0"):
        if not name or not name.startswith(CHECKED) or pathlib.Path(name).suffix not in TEXT_SUFFIXES:
            continue
        path = ROOT / name
        if not path.is_file() or path.stat().st_size > 2_000_000:
            continue
        try:
            yield name, path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue


def wording_faults(text, words=FORBIDDEN_WORDS, phrases=FORBIDDEN_PHRASES, numbered=NUMBERED_WORDS):
    """(line, phrase-hash) of every forbidden word, phrase or numbered item in text."""
    faults = []
    for number, line in enumerate(text.lower().splitlines(), start=1):
        tokens = re.findall(r"[a-z]+|[0-9]+|#", line)
        for i, token in enumerate(tokens):
            if zlib.crc32(token.encode()) in words:
                faults.append((number, token))
            if zlib.crc32(token.encode()) in numbered and i + 1 < len(tokens) and \
                    (tokens[i + 1].isdigit() or tokens[i + 1] == "#"):
                faults.append((number, f"{token} {tokens[i + 1]}"))
            for length in (2, 3, 4):
                phrase = " ".join(tokens[i:i + length])
                if i + length <= len(tokens) and zlib.crc32(phrase.encode()) in phrases:
                    faults.append((number, phrase))
    return faults


def test_the_wording_check_finds_what_it_is_given():
    # The matcher itself, on stand-in words: a check that cannot fail proves nothing.
    words = {zlib.crc32(b"granular")}
    phrases = {zlib.crc32(b"rate process")}
    numbered = {zlib.crc32(b"stage")}
    text = "A granular soil.\nThe Rate  Process law.\nstage 3 and stage #4, but stage two.\n"
    found = wording_faults(text, words, phrases, numbered)
    assert found == [(1, "granular"), (2, "rate process"), (3, "stage 3"), (3, "stage #")]


def test_the_repository_speaks_of_the_product_only():
    faults = []
    for name, text in tracked_text_files():
        faults += [f"{name}:{line}: '{what}'" for line, what in wording_faults(text)]
    assert not faults, "words about how the work was organised, not about the product:\n" + "\n".join(faults)


def test_the_checked_files_are_found():
    names = [name for name, _ in tracked_text_files()]
    assert "README.md" in names and "docs/physics.md" in names
    assert any(name.startswith("src/") and name.endswith(".cpp") for name in names)


@pytest.mark.parametrize("name, limit", [("README.md", 12_000), ("docs/performance.md", 15_000)])
def test_documents_stay_short(name, limit):
    assert (ROOT / name).stat().st_size < limit, f"{name} has grown past {limit} bytes: move detail to docs/"


def test_changelog_keeps_a_changelog():
    text = (ROOT / "CHANGELOG.md").read_text()
    assert "## [Unreleased]" in text
    releases = re.findall(r"^## \[(\d+\.\d+\.\d+)\] - (\d{4}-\d{2}-\d{2})$", text, flags=re.M)
    assert releases and releases[-1][0] == "0.1.0", releases
    first = text[text.index("## [0.1.0]"):]
    assert len(first.encode()) < 10_000, "the 0.1.0 entry is the product as released: keep it short"
    version = re.search(r"project\(creepdem VERSION (\d+\.\d+\.\d+)", (ROOT / "CMakeLists.txt").read_text())
    # The build names the newest release (and its commit) until the next is cut.
    assert version and version.group(1) == releases[0][0], (version and version.group(1), releases[0])
    dates = [date for _, date in releases]
    assert dates == sorted(dates, reverse=True), "releases newest first"


def test_licence_is_present_and_named():
    assert (ROOT / "LICENSE").read_text().startswith("MIT License")
    assert "MIT" in (ROOT / "README.md").read_text()


def markdown_files():
    return sorted([ROOT / "README.md", ROOT / "CHANGELOG.md"] + list((ROOT / "docs").glob("*.md")))


@pytest.mark.parametrize("path", markdown_files(), ids=lambda p: str(p.relative_to(ROOT)))
def test_relative_links_and_images_resolve(path):
    text = path.read_text()
    missing = []
    for target in re.findall(r"\]\(([^)\s]+)\)", text):
        if re.match(r"[a-z]+:", target) or target.startswith("#"):
            continue
        file = target.split("#")[0]
        if file and not (path.parent / file).exists():
            missing.append(target)
    assert not missing, f"{path.name} links to files that do not exist: {missing}"


def test_key_reference_is_the_registry():
    import os
    cli = os.environ.get("CREEPDEM_CLI", str(ROOT / "build" / "creepdem"))
    if not pathlib.Path(cli).exists():
        pytest.skip(f"no creepdem executable at {cli}: build first, or set CREEPDEM_CLI")
    generated = subprocess.run([cli, "--help-keys-markdown"], capture_output=True, text=True, check=True).stdout
    assert (ROOT / "docs" / "keys.md").read_text() == generated, \
        "docs/keys.md differs from the key registry: run creepdem --help-keys-markdown > docs/keys.md"
