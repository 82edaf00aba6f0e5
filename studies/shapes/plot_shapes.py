#!/usr/bin/env python3
"""Pictures of each shape's IBM markers and multi-sphere filling, from the markers.h5 and
spheres.h5 that `shapeflow shape` writes. Usage: plot_shapes.py OUTPUT.png RUN_DIR [RUN_DIR ...]"""
import pathlib
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

output = pathlib.Path(sys.argv[1])
runs = [pathlib.Path(p) for p in sys.argv[2:]]
fig = plt.figure(figsize=(4.0 * len(runs), 8.0), constrained_layout=True)
u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 24), np.linspace(0, np.pi, 12))
for column, run in enumerate(runs):
    with h5py.File(run / "markers.h5") as f:
        x = f["/position"][:] * 1e3  # mm
    with h5py.File(run / "spheres.h5") as f:
        centres, radii = f["/position"][:] * 1e3, f["/radius"][:] * 1e3
    extent = np.abs(x).max()
    top = fig.add_subplot(2, len(runs), column + 1, projection="3d")
    top.scatter(x[:, 0], x[:, 1], x[:, 2], s=1.5, c=x[:, 2], cmap="viridis")
    top.set_title(f"{run.name}: {len(x)} markers", fontsize=10)
    bottom = fig.add_subplot(2, len(runs), len(runs) + column + 1, projection="3d")
    for c, r in zip(centres, radii):
        bottom.plot_surface(c[0] + r * np.cos(u) * np.sin(v), c[1] + r * np.sin(u) * np.sin(v),
                            c[2] + r * np.cos(v), color="tab:orange", alpha=0.35, linewidth=0)
    bottom.set_title(f"{len(radii)} spheres", fontsize=10)
    for ax in (top, bottom):
        ax.set_xlim(-extent, extent)
        ax.set_ylim(-extent, extent)
        ax.set_zlim(-extent, extent)
        ax.set_box_aspect((1, 1, 1))
        ax.set_xlabel("x [mm]", fontsize=8)
        ax.set_zlabel("z [mm]", fontsize=8)
        ax.tick_params(labelsize=6)
fig.savefig(output, dpi=110)
print(f"wrote {output}")
