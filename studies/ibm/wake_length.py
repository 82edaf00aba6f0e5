#!/usr/bin/env python3
"""The recirculation length of steady `shapeflow ibm` runs: where the streamwise velocity on the
axis behind the particle turns positive again, measured from the particle's rear, in d_eq.

Usage: wake_length.py [--every] [--figure FILE] RUN_DIR [RUN_DIR ...]

Reads each run's last field snapshot (the velocity at cell centres) and the axis y = z = 0
through the particle, interpolated bilinearly between the four nearest lines of cell centres.
The particle's rear is its surface on that axis (a sphere, or a spheroid at 0 or 90 degrees).
A wake that is attached (no reverse flow within two cells of the rear) has length 0. Prints one
line per run: Re, d/h, L/d, and the last window's C_D. Near the onset of separation, where the
first recirculation region is shorter than the forcing's spread of the surface, the length alone
says little, so the line also gives the axial velocity 0.03 d and 0.09 d behind the rear and the
least one within half a diameter of it (in U; negative: reverse flow). With --every, a line per
snapshot, to show that these have settled. Post-processing of a written field only: the solver's
coefficients come from summary.json.

Reference (docs/validation.md): Johnson & Patel 1999 (JFM 378), L/d about 0.4 at Re = 50 and
0.88 at Re = 100; separation from Re about 20 to 24 (references.md).
"""
import argparse
import json
import pathlib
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
        time = float(f.attrs.get("time", np.nan))
    case = tomllib.loads(text.decode() if isinstance(text, bytes) else text)
    xc, yc, zc = (0.5 * (a[1:] + a[:-1]) for a in (x, y, z))

    def bracket(c):  # the two centres around 0 and the weight of the upper one
        j = int(np.searchsorted(c, 0.0))
        return j - 1, j, (0.0 - c[j - 1]) / (c[j] - c[j - 1])

    j0, j1, wy = bracket(yc)
    k0, k1, wz = bracket(zc)
    line = ((1 - wz) * ((1 - wy) * u[k0, j0] + wy * u[k0, j1]) +
            wz * ((1 - wy) * u[k1, j0] + wy * u[k1, j1]))
    return case, xc, line, time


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


def behind(xc, ux, rear, distance):  # linear between the two centres around rear + distance
    return float(np.interp(rear + distance, xc, ux))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", metavar="RUN_DIR")
    parser.add_argument("--every", action="store_true", help="a line per snapshot, not the last")
    parser.add_argument("--figure", metavar="FILE",
                        help="draw each run's last axial velocity against the distance behind the rear")
    args = parser.parse_args()
    print(f"{'run':40s} {'t':>7s} {'Re':>7s} {'d/h':>5s} {'L/d':>7s} {'u(0.03d)':>9s} "
          f"{'u(0.09d)':>9s} {'min u':>9s} {'C_D':>8s}")
    profiles = []
    for run in map(pathlib.Path, args.runs):
        snapshots = sorted(run.glob("fields_*.h5"))
        if not snapshots:
            raise SystemExit(f"wake_length.py: {run} holds no fields_*.h5")
        summary_file = run / "summary.json"
        summary = json.loads(summary_file.read_text()) if summary_file.exists() else None
        for snapshot in snapshots if args.every else snapshots[-1:]:
            case, xc, ux, time = axis_velocity(snapshot)
            d = case["particle"]["shape"].get("d_eq", 1.0)
            rear = rear_distance(case)
            length = recirculation_length(xc, ux, rear) / d
            near = (xc > rear) & (xc < rear + 0.5 * d)
            re = case["flow"]["reynolds"]
            dh = case["grid"]["cells_per_diameter"]
            drag = f"{summary['CD']:8.4f}" if summary and snapshot == snapshots[-1] else f"{'':8s}"
            print(f"{str(run):40s} {time:7.2f} {re:7g} {dh:5g} {length:7.3f} "
                  f"{behind(xc, ux, rear, 0.03 * d):+9.5f} {behind(xc, ux, rear, 0.09 * d):+9.5f} "
                  f"{ux[near].min():+9.5f} {drag}")
        profiles.append((re, dh, time, (xc - rear) / d, ux))
    if args.figure:
        draw(profiles, args.figure)


def draw(profiles, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    reynolds = sorted({p[0] for p in profiles})
    finest = max(p[1] for p in profiles)
    for ax, reach, top in ((axes[0], 0.3, None), (axes[1], 0.15, 0.006)):
        for re, dh, time, s, ux in profiles:  # a colour per Re, solid lines on the finest grid
            keep = (s > 0) & (s < reach)
            ax.plot(s[keep], ux[keep], "o-" if dh == finest else "s--", ms=3, lw=1,
                    color=plt.cm.viridis(reynolds.index(re) / max(1, len(reynolds) - 1) * 0.85),
                    label=f"Re {re:g}, d/h {dh:g} (t = {time:.1f})")
        ax.axhline(0, color="k", lw=0.6)
        ax.axvspan(0, 1.5 / finest, color="0.9", zorder=0,
                   label="the kernel's reach on the finest grid (1.5 h)")
        if top:
            ax.set_ylim(-top / 3, top)
        ax.set_xlabel("distance behind the rear on the axis, (x - x_rear) / d")
        ax.set_ylabel("axial velocity u / U")
    axes[0].set_title("The sphere's near wake on its axis")
    axes[1].set_title("close to the rear: u < 0 is reverse flow")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
