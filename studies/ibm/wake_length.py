#!/usr/bin/env python3
"""The recirculation length of steady `shapeflow ibm` runs: where the streamwise velocity on the
axis behind the particle turns positive again, measured from the particle's rear, in d_eq.

Usage: wake_length.py RUN_DIR [RUN_DIR ...]

Reads each run's last field snapshot (the velocity at cell centres) and the axis y = z = 0
through the particle, interpolated bilinearly between the four nearest lines of cell centres.
The particle's rear is its surface on that axis (a sphere, or a spheroid at 0 or 90 degrees).
A wake that is attached (no reverse flow within two cells of the rear) has length 0. Prints one
line per run: Re, d/h, L/d, and the last window's C_D. Post-processing of a written field only:
the solver's coefficients come from summary.json.

Reference (docs/validation.md): Johnson & Patel 1999 (JFM 378), L/d about 0.4 at Re = 50 and
0.88 at Re = 100; separation from Re about 20 to 24 (references.md).
"""
import json
import pathlib
import sys
import tomllib

import h5py
import numpy as np


def rear_distance(case):
    shape = case["particle"]["shape"]
    d = shape.get("d_eq", 1.0)
    ratio = shape.get("aspect_ratio", 1.0)
    along = 0.5 * d * ratio ** (2.0 / 3.0)
    phi = case["particle"].get("angle_of_attack", 0.0)
    if shape.get("kind") == "sphere" or ratio == 1.0:
        return 0.5 * d
    if phi == 0.0:
        return along
    if phi == 90.0:
        return along / ratio
    raise SystemExit("wake_length.py: the rear is defined for spheres and spheroids at 0 or 90 degrees")


def axis_velocity(path):
    with h5py.File(path, "r") as f:
        x, y, z = (np.asarray(f[k]) for k in ("x", "y", "z"))
        u = np.asarray(f["velocity"])[..., 0]  # [z][y][x]
        text = f.attrs["case"]
    case = tomllib.loads(text.decode() if isinstance(text, bytes) else text)
    xc, yc, zc = (0.5 * (a[1:] + a[:-1]) for a in (x, y, z))

    def bracket(c):  # the two centres around 0 and the weight of the upper one
        j = int(np.searchsorted(c, 0.0))
        return j - 1, j, (0.0 - c[j - 1]) / (c[j] - c[j - 1])

    j0, j1, wy = bracket(yc)
    k0, k1, wz = bracket(zc)
    line = ((1 - wz) * ((1 - wy) * u[k0, j0] + wy * u[k0, j1]) +
            wz * ((1 - wy) * u[k1, j0] + wy * u[k1, j1]))
    return case, xc, line


def recirculation_length(xc, ux, rear):
    h = np.min(np.diff(xc))
    behind = np.nonzero(xc > rear)[0]
    near = [i for i in behind if xc[i] < rear + 2 * h and ux[i] < 0]
    if not near:
        return 0.0
    i = near[0]
    while i + 1 < len(xc) and ux[i + 1] < 0:
        i += 1
    if i + 1 == len(xc):
        raise SystemExit("wake_length.py: the reverse flow reaches the outflow")
    x0 = xc[i] - ux[i] * (xc[i + 1] - xc[i]) / (ux[i + 1] - ux[i])  # the zero crossing
    return x0 - rear


def main(runs):
    print(f"{'run':40s} {'Re':>7s} {'d/h':>5s} {'L/d':>7s} {'C_D':>8s}")
    for run in map(pathlib.Path, runs):
        snapshot = sorted(run.glob("fields_*.h5"))[-1]
        summary = json.loads((run / "summary.json").read_text())
        case, xc, ux = axis_velocity(snapshot)
        d = case["particle"]["shape"].get("d_eq", 1.0)
        length = recirculation_length(xc, ux, rear_distance(case)) / d
        print(f"{str(run):40s} {summary['Re']:7g} {summary['d_eq_over_h']:5g} {length:7.3f} "
              f"{summary['CD']:8.4f}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
