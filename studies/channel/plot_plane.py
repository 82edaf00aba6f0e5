#!/usr/bin/env python3
"""The paper's Figure 5: the stream-wise velocity in the wall-parallel plane at y+ (8 by default)
with the particles near it drawn along their symmetry axes, from the last field and particle
snapshots of a `shapeflow channel` run.

    python3 studies/channel/plot_plane.py RUN_DIR [--y-plus 8] [--band 3] [-o figure5.png]
"""
import argparse
import glob
import json
import os

import h5py
import numpy as np


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run")
    parser.add_argument("--y-plus", type=float, default=8.0)
    parser.add_argument("--band", type=float, default=3.0, help="particles within y+ +- band")
    parser.add_argument("-o", "--output", default="figure5.png")
    args = parser.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with open(os.path.join(args.run, "summary.json")) as f:
        summary = json.load(f)
    nu, u_tau = summary["viscosity"], summary["friction_velocity"]
    fields = sorted(glob.glob(os.path.join(args.run, "fields_[0-9]*.h5")))[-1]
    with h5py.File(fields, "r") as h5:
        x, y, z = h5["/x"][:], h5["/y"][:], h5["/z"][:]
        u = h5["/velocity"][..., 0]  # (z, y, x) at the cell centres
    xc = x if len(x) == u.shape[2] else 0.5 * (x[1:] + x[:-1])
    yc = y if len(y) == u.shape[1] else 0.5 * (y[1:] + y[:-1])
    zc = z if len(z) == u.shape[0] else 0.5 * (z[1:] + z[:-1])
    j = int(np.argmin(np.abs(yc * u_tau / nu - args.y_plus)))
    fig, ax = plt.subplots(figsize=(12, 5.2))
    image = ax.pcolormesh(xc * u_tau / nu, zc * u_tau / nu, u[:, j, :] / u_tau, shading="auto",
                          cmap="RdBu_r")
    fig.colorbar(image, ax=ax, label="u+")
    snapshots = sorted(glob.glob(os.path.join(args.run, "particles_[0-9]*.h5")))
    shown = 0
    if snapshots:
        with h5py.File(snapshots[-1], "r") as h5:
            p = h5["/position"][:]
            axis = h5["/axis_z"][:] if "/axis_z" in h5 else np.tile([1.0, 0, 0], (len(p), 1))
        wall = np.minimum(p[:, 1] - y[0], y[-1] - p[:, 1]) * u_tau / nu
        near = np.abs(wall - args.y_plus) < args.band
        length = 12.0  # glyph half-length in wall units
        spheres = all(c in ("clift-grace-weber", "schiller-naumann")
                      for c in summary.get("particles", {}).get("correlations", []))
        if spheres:  # no axis to draw
            ax.plot(p[near, 0] * u_tau / nu, p[near, 2] * u_tau / nu, "k.", ms=4)
        for q, a in zip(p[near] if not spheres else [], axis[near]):
            xs = q[0] * u_tau / nu + np.array([-1, 1]) * length * a[0]
            zs = q[2] * u_tau / nu + np.array([-1, 1]) * length * a[2]
            ax.plot(xs, zs, "k-", lw=1.2)
        shown = int(near.sum())
    ax.set(xlabel="x+", ylabel="z+", aspect="equal",
           title=f"u+ at y+ = {yc[j] * u_tau / nu:.1f}, {shown} particles within y+ "
                 f"{args.y_plus:g} +- {args.band:g}, axes drawn {2 * length:g} wall units long "
                 f"(t = {summary['time']:.3g} s)")
    fig.tight_layout()
    fig.savefig(args.output, dpi=130)
    print("wrote", args.output)


if __name__ == "__main__":
    main()
