#!/usr/bin/python3
"""Writes walls.in for LAMMPS: the six planes of the box of a creepdem final_state.csv, each a
`fix wall/gran granular` of the law given as the second argument."""
import sys

source, walls_file, law = sys.argv[1:4]
with open(source) as f:
    box = next([float(v) for v in line.split()[2:8]] for line in f if line.startswith("# box"))
with open(walls_file, "w") as out:
    for axis, name in enumerate("xyz"):
        lower, upper = box[2 * axis: 2 * axis + 2]
        out.write(f"fix wall_{name}0 all wall/gran granular {law} {name}plane {lower!r} NULL\n")
        out.write(f"fix wall_{name}1 all wall/gran granular {law} {name}plane NULL {upper!r}\n")
