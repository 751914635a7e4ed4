"""The library's folders are layers that point one way: a folder includes only those below it."""
import pathlib
import re

SOURCE = pathlib.Path(__file__).resolve().parents[2] / "src" / "creepdem"

# Bottom to top: each may include itself and what is listed before it.
LAYERS = ["platform", "geometry", "particles", "laws", "walls", "integrate", "contact", "simulation", "measure",
          "analysis", "io", "protocol"]


def includes():
    for path in sorted(SOURCE.rglob("*")):
        if path.suffix in (".hpp", ".cpp"):
            folder = path.relative_to(SOURCE).parts[0]
            for number, line in enumerate(path.read_text().splitlines(), start=1):
                match = re.match(r'\s*#include "creepdem/([a-z_]+)/', line)
                if match:
                    yield path.relative_to(SOURCE), number, folder, match.group(1)


def test_every_folder_is_a_known_layer():
    folders = {p.name for p in SOURCE.iterdir() if p.is_dir()}
    assert folders == set(LAYERS), f"folders not placed in LAYERS (or gone): {folders ^ set(LAYERS)}"


def test_includes_point_down():
    upward = [f"{path}:{number}: {folder} includes {target}" for path, number, folder, target in includes()
              if LAYERS.index(target) > LAYERS.index(folder)]
    assert not upward, "includes that point up a layer:\n" + "\n".join(upward)


def test_the_check_sees_includes():
    found = list(includes())
    assert len(found) > 50 and any(target == "geometry" for *_, target in found)
