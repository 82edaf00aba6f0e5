#!/usr/bin/env python3
"""The wake of a `shapeflow ibm` run: streamwise velocity and vorticity in the plane of the stream
and the particle's axis (y = 0), from the run's last field snapshot.

Usage: plot_wake.py RUN_DIR OUT.png

The particle is drawn as its outline in that plane (a sphere or a spheroid of the case's d_eq and
aspect ratio at its angle of attack); the u = 0 contour marks the recirculation region.
"""
import json
import math
import pathlib
import sys
import tomllib

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Ellipse  # noqa: E402


def outline(case):
    shape = case["particle"]["shape"]
    d = shape.get("d_eq", 1.0)
    ratio = shape.get("aspect_ratio", 1.0)
    along = 0.5 * d * ratio ** (2.0 / 3.0)  # the semi-axis along the symmetry axis
    across = along / ratio
    phi = case["particle"].get("angle_of_attack", 0.0)
    # The axis lies in the x-z plane at phi from the stream (+x): in the (x, z) view the
    # ellipse's width is along the axis, tilted by phi.
    return Ellipse((0, 0), 2 * along, 2 * across, angle=phi, fill=True, fc="0.3", ec="k", lw=0.8)


def main(run, out):
    run = pathlib.Path(run)
    snapshot = sorted(run.glob("fields_*.h5"))[-1]
    summary = json.loads((run / "summary.json").read_text())
    with h5py.File(snapshot, "r") as f:
        x, y, z = (np.asarray(f[k]) for k in ("x", "y", "z"))
        u = np.asarray(f["velocity"])  # [z][y][x][3]
        w = np.asarray(f["vorticity"])
        time = f.attrs["time"]
        text = f.attrs["case"]
        case = tomllib.loads(text.decode() if isinstance(text, bytes) else text)
    xc, yc, zc = (0.5 * (a[1:] + a[:-1]) for a in (x, y, z))
    j = int(np.argmin(np.abs(yc)))  # the plane y = 0
    ux = u[:, j, :, 0]
    wy = w[:, j, :, 1]
    lateral = summary["grid"]["domain_d_eq"]["lateral"]
    view = (xc > -2.5) & (xc < min(8.0, xc[-1]))
    band = np.abs(zc) < min(2.5, lateral)
    X, Z = np.meshgrid(xc[view], zc[band])
    fig, axes = plt.subplots(2, 1, figsize=(8, 6.2), sharex=True, constrained_layout=True)
    panels = [(ux, "streamwise velocity u / U", "RdBu_r", None),
              (wy, "vorticity $\\omega_y$ d / U", "PuOr", 4.0)]
    for ax, (field, title, cmap, limit) in zip(axes, panels):
        data = field[np.ix_(band, view)]
        if limit is None:
            im = ax.pcolormesh(X, Z, data, cmap=cmap, vmin=-0.4, vmax=1.4, shading="auto")
            ax.contour(X, Z, data, levels=[0.0], colors="k", linewidths=0.8)
        else:
            im = ax.pcolormesh(X, Z, data, cmap=cmap, vmin=-limit, vmax=limit, shading="auto")
        ax.add_patch(outline(case))
        ax.set_aspect("equal")
        ax.set_ylabel("z / d")
        ax.set_title(title, fontsize=10)
        fig.colorbar(im, ax=ax, shrink=0.85)
    axes[-1].set_xlabel("x / d")
    fig.suptitle(
        f"Re = {summary['Re']:g}, phi = {summary['phi']:g} deg, d/h = {summary['d_eq_over_h']:g}, "
        f"t = {time:.1f} d/U: C_D = {summary['CD']:.3f}, C_L = {summary['CL']:.3f}, "
        f"C_T = {summary['CT']:.3f}", fontsize=10)
    fig.savefig(out, dpi=130)
    print(f"wrote {out}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
