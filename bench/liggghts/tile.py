#!/usr/bin/python3
"""Tiles a creepdem sphere file n x n x n: usage tile.py SOURCE N TARGET.

The copies sit side by side in one box n times as long on each axis, the same local packing
at n^3 times the size (the seams, where spheres had touched the walls, overlap slightly)."""
import sys

source, tiles, target = sys.argv[1], int(sys.argv[2]), sys.argv[3]
box, header, spheres = None, None, []
with open(source) as f:
    for line in f:
        if line.startswith("# box"):
            box = [float(v) for v in line.split()[2:8]]
        elif line.startswith("x_m"):
            header = line
        elif line[0].isdigit() or line[0] in "-.":
            spheres.append(line.rstrip("\n").split(","))
if box is None or header is None:
    sys.exit(f"tile.py: {source} has no '# box' line or no column header")
length = [box[2 * axis + 1] - box[2 * axis] for axis in range(3)]
with open(target, "w") as out:
    out.write(f"# creepdem sphere file: {len(spheres) * tiles ** 3} spheres, SI units\n")
    upper = [box[2 * axis] + tiles * length[axis] for axis in range(3)]
    out.write("# box " + " ".join(f"{box[2 * axis]!r} {upper[axis]!r}" for axis in range(3)) + "\n")
    out.write(header)
    for a in range(tiles):
        for b in range(tiles):
            for c in range(tiles):
                shift = (a * length[0], b * length[1], c * length[2])
                for row in spheres:
                    moved = [repr(float(row[axis]) + shift[axis]) for axis in range(3)]
                    out.write(",".join(moved + row[3:]) + "\n")
