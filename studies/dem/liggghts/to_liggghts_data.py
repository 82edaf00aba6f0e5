#!/usr/bin/env python3
"""Writes a LIGGGHTS data file and a shapeflow placement CSV from a shapeflow checkpoint, so that
both codes start from the same particles. Usage: to_liggghts_data.py CHECKPOINT.h5 BOX_X BOX_Y BOX_Z
RADIUS DENSITY OUT.data OUT.csv"""
import sys

import h5py
import numpy as np

checkpoint, lx, ly, lz, radius, density, data_path, csv_path = sys.argv[1:]
lx, ly, lz, radius, density = map(float, (lx, ly, lz, radius, density))
with h5py.File(checkpoint) as f:
    x = f["/particles/position"][:]
    v = f["/particles/velocity"][:]
n = len(x)
with open(data_path, "w") as out:
    out.write(f"shapeflow bed of {n} spheres\n\n{n} atoms\n1 atom types\n\n")
    out.write(f"0 {lx} xlo xhi\n0 {ly} ylo yhi\n0 {lz} zlo zhi\n\nAtoms\n\n")
    for i, p in enumerate(x):  # id type diameter density x y z
        out.write(f"{i + 1} 1 {2 * radius} {density} {p[0]:.17g} {p[1]:.17g} {p[2]:.17g}\n")
    out.write("\nVelocities\n\n")
    for i, u in enumerate(v):  # id vx vy vz wx wy wz
        out.write(f"{i + 1} {u[0]:.17g} {u[1]:.17g} {u[2]:.17g} 0 0 0\n")
np.savetxt(csv_path, np.hstack([x, v]), delimiter=",", header="x,y,z,vx,vy,vz", comments="")
print(f"wrote {data_path} and {csv_path}: {n} particles")
