#!/usr/bin/python3
"""Writes packing.data (LIGGGHTS granular) and walls.in from a creepdem final_state.csv; the
walls' contact model is the fourth argument (default hooke/stiffness, the linear springs)."""
import sys

source, data_file, walls_file = sys.argv[1:4]
wall_model = sys.argv[4] if len(sys.argv) > 4 else "hooke/stiffness"
spheres, box = [], None
with open(source) as f:
    for line in f:
        if line.startswith("# box"):
            box = [float(v) for v in line.split()[2:8]]
        elif line[0].isdigit() or line[0] in "-.":
            x, y, z, r = (float(v) for v in line.split(",")[:4])
            spheres.append((x, y, z, r))
pad = 0.002  # the simulation box encloses the walls with room to spare
with open(data_file, "w") as out:
    out.write(f"creepdem packing for LIGGGHTS\n\n{len(spheres)} atoms\n1 atom types\n\n")
    for axis, name in enumerate("xyz"):
        out.write(f"{box[2 * axis] - pad} {box[2 * axis + 1] + pad} {name}lo {name}hi\n")
    out.write("\nAtoms\n\n")
    for k, (x, y, z, r) in enumerate(spheres, 1):
        out.write(f"{k} 1 {2 * r!r} 2650 {x!r} {y!r} {z!r}\n")
with open(walls_file, "w") as out:
    for axis, name in enumerate("xyz"):
        for side, value in enumerate(box[2 * axis: 2 * axis + 2]):
            out.write(f"fix wall_{name}{side} all wall/gran model {wall_model} tangential history "
                      f"primitive type 1 {name}plane {value!r}\n")
