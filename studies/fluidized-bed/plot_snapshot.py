#!/usr/bin/env python3
"""The paper's Figure 6: a snapshot of the bed's particles coloured by their speed.

Usage: plot_snapshot.py OUT.png RUN_DIR [RUN_DIR ...] [TIME]

Draws the particles of the snapshot nearest TIME (default: the last) of a `shapeflow bed` run in
a front view (x against z), each spheroid as the outline of its projection onto the x-z plane
(a sphere as a circle), coloured by its speed, the nearest to the viewer on top; several runs
side by side, each titled by its folder's name. Snapshots written before the resolved case text
listed each table once (2026-12-16) declare a particle type twice, which TOML readers refuse:
their types are then read from the run's newest snapshot that parses.
"""
import pathlib
import sys
import tomllib

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402


def semi_axes(shape):
    radius = 0.5 * shape["d_eq"]
    if shape["kind"] == "sphere":
        return radius, radius
    ar = shape["aspect_ratio"]
    b = radius / ar ** (1 / 3)
    return ar * b, b


def read_case(path):
    with h5py.File(path, "r") as f:
        case = f.attrs["case"]
    return tomllib.loads(case.decode() if isinstance(case, bytes) else str(case))


def snapshot(run, wanted):
    """The snapshot nearest `wanted` (None: the last) and the case it was written with."""
    files = sorted(run.glob("particles_[0-9]*.h5"))
    if not files:
        sys.exit(f"{run}: no particle snapshots")
    frames = []
    for path in files:
        with h5py.File(path, "r") as f:
            frames.append((float(f.attrs["time"]), path))
    frames.sort()
    t, path = min(frames, key=lambda fr: abs(fr[0] - (frames[-1][0] if wanted is None
                                                       else wanted)))
    try:
        case = read_case(path)
    except tomllib.TOMLDecodeError:
        for _, newer in reversed(frames):
            try:
                case = read_case(newer)
                print(f"{path.name}: its case text does not parse; types from {newer.name}")
                break
            except tomllib.TOMLDecodeError:
                continue
        else:
            sys.exit(f"{run}: no snapshot's case text parses")
    return t, path, case


def draw(fig, ax, run, wanted, label):
    t, path, case = snapshot(run, wanted)
    with h5py.File(path, "r") as f:
        x, v, axis, kind = f["position"][:], f["velocity"][:], f["axis_z"][:], f["type"][:]
    names = list(case["types"])
    width, _, height = case["bed"]["size"]
    speed = np.linalg.norm(v, axis=1)
    order = np.argsort(-x[:, 1])  # the far side first
    widths, heights, angles = np.zeros(len(x)), np.zeros(len(x)), np.zeros(len(x))
    for k, name in enumerate(names):
        a, b = semi_axes(case["types"][name]["shape"])
        mine = kind.astype(int).ravel() == k
        # A spheroid's projection onto x-z: an ellipse of semi-axes b and
        # sqrt(b^2 + (a^2 - b^2) sin^2 psi) along its projected axis, psi its tilt out of y.
        n = axis[mine]
        in_plane = np.hypot(n[:, 0], n[:, 2])
        widths[mine] = 2 * np.sqrt(b * b + (a * a - b * b) * in_plane**2)
        heights[mine] = 2 * b
        angles[mine] = np.degrees(np.arctan2(n[:, 2], n[:, 0]))
    top = np.percentile(x[:, 2], 99.5) + 0.02
    art = EllipseCollection(widths[order], heights[order], angles[order], units="xy",
                            offsets=x[order][:, [0, 2]], offset_transform=ax.transData,
                            cmap="viridis", edgecolors="k", linewidths=0.05)
    art.set_array(speed[order])
    art.set_clim(0, np.percentile(speed, 99))
    ax.add_collection(art)
    ax.set(xlim=(0, width), ylim=(0, min(top, height)), aspect="equal", xlabel="x [m]",
           ylabel="z [m]", title=f"{label}t = {t:.2f} s, {len(x)} particles")
    fig.colorbar(art, ax=ax, label="speed [m/s]", shrink=0.8)
    print(f"{run / path.name}: t = {t:.3f} s, mean speed {speed.mean():.3f} m/s, "
          f"largest {speed.max():.3f} m/s")
    return min(top, height) / width


def main():
    args = sys.argv[1:]
    wanted = None
    if len(args) > 2:
        try:
            wanted = float(args[-1])
            args = args[:-1]
        except ValueError:
            pass
    if len(args) < 2:
        sys.exit(__doc__)
    out, runs = pathlib.Path(args[0]), [pathlib.Path(a) for a in args[1:]]
    fig, axes = plt.subplots(1, len(runs), squeeze=False)
    tall = max(draw(fig, ax, run, wanted, f"{run.name}\n" if len(runs) > 1 else "")
               for ax, run in zip(axes[0], runs))
    fig.set_size_inches(4.5 * len(runs), min(12.0, 0.8 + 3.5 * tall))
    fig.tight_layout()
    fig.savefig(out, dpi=200)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
