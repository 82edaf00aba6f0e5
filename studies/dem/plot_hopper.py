#!/usr/bin/env python3
"""Hopper discharge: discharged mass against time, flow rate, and the particles' orientations.

Usage: plot_hopper.py OUT.png LABEL=RUN_DIR [LABEL=RUN_DIR ...]

Reads the particle snapshots of `shapeflow dem studies/dem/hopper.toml` runs, counts the particles
below the slot (z < 0.1 m), fits the flow rate over the steady part of the discharge (20% to 80% of
the particles out) and draws, for each run, a side view at mid-discharge with every spheroid's
projected outline coloured by the angle between its axis and the vertical.
"""
import math
import pathlib
import sys
import tomllib

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402

SLOT_Z = 0.1


def snapshots(run):
    for path in sorted(run.glob("particles_[0-9]*.h5")):
        with h5py.File(path, "r") as f:
            case = f.attrs["case"]
            case = case.decode() if isinstance(case, bytes) else str(case)
            yield float(f.attrs["time"]), f["position"][:], f["axis_z"][:], case


def semi_axes(case_text):
    shape = next(iter(tomllib.loads(case_text)["types"].values()))["shape"]
    radius = 0.5 * shape["d_eq"]
    if shape["kind"] == "sphere":
        return radius, radius
    ar = shape["aspect_ratio"]
    b = radius / ar ** (1 / 3)
    return ar * b, b


def analyse(label, run):
    times, out, frames = [], [], []
    density = None
    for t, x, axis, case in snapshots(run):
        if density is None:
            c = tomllib.loads(case)
            grains = next(iter(c["types"].values()))
            density = grains["density"]
            a, b = semi_axes(case)
        times.append(t)
        out.append(np.count_nonzero(x[:, 2] < SLOT_Z))
        frames.append((t, x, axis))
    times, out = np.array(times), np.array(out)
    n = len(frames[0][1])
    mass = density * 4 / 3 * math.pi * a * b * b
    steady = (out > 0.2 * n) & (out < 0.8 * n)
    rate = np.polyfit(times[steady], out[steady], 1)[0] if steady.sum() >= 3 else float("nan")
    mid = frames[int(np.argmin(np.abs(out - 0.5 * n)))]
    opening = frames[max(int(np.argmax(out > 0)) - 1, 0)]  # the settled fill, just before
    print(f"{label}: {n} particles, flow rate {rate:.0f} particles/s = {rate * mass * 1e3:.1f} g/s "
          f"(fitted from {steady.sum()} snapshots, 20% to 80% discharged)")
    return dict(label=label, t=times, out=out / n, rate=rate, mass_rate=rate * mass, mid=mid,
                opening=opening, a=a, b=b)


def tilt_in_hopper(frame):
    """Angles between the axes and the vertical of the particles still above the slot."""
    _, x, axis = frame
    above = x[:, 2] > SLOT_Z
    return np.degrees(np.arccos(np.clip(np.abs(axis[above, 2]), 0, 1)))


def draw_side_view(ax, r):
    t, x, axis = r["mid"]
    a, b = r["a"], r["b"]
    ey = np.clip(np.abs(axis[:, 1]), 0, 1)
    major = np.sqrt(b * b + (a * a - b * b) * (1 - ey * ey))
    angle = np.degrees(np.arctan2(axis[:, 2], axis[:, 0]))
    tilt = np.degrees(np.arccos(np.clip(np.abs(axis[:, 2]), 0, 1)))
    coll = EllipseCollection(2 * major * 1e3, 2 * b * np.ones(len(x)) * 1e3, angle, units="xy",
                             offsets=x[:, [0, 2]] * 1e3, offset_transform=ax.transData,
                             cmap="viridis", edgecolors="k", linewidths=0.2)
    if a != b:
        coll.set_array(tilt)
        coll.set_clim(0, 90)
    else:  # spheres: no axis to colour by
        coll.set_facecolor("lightgrey")
    ax.add_collection(coll)
    for side in (-1, 1):  # the plates
        ax.plot([50 + side * 50, 50 + side * 15], [135, 100], "k-", lw=1.5)
    ax.set_xlim(0, 100)
    ax.set_ylim(0, 160)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_title(f"{r['label']}, t = {t:.2f} s")
    return coll


def main():
    png = pathlib.Path(sys.argv[1])
    runs = [analyse(label, pathlib.Path(run))
            for label, run in (arg.split("=", 1) for arg in sys.argv[2:])]
    fig = plt.figure(figsize=(4.2 * (len(runs) + 1.4), 7.0), constrained_layout=True)
    grid = fig.add_gridspec(2, len(runs) + 1, width_ratios=[1.4] + [1] * len(runs))
    ax = fig.add_subplot(grid[0, 0])
    start = min(r["t"][np.argmax(r["out"] > 0)] for r in runs) - 0.05
    for r in runs:
        ax.plot(r["t"], r["out"], label=f"{r['label']}: {r['mass_rate'] * 1e3:.0f} g/s")
    ax.set_xlim(start, None)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("fraction discharged")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right")
    hist = fig.add_subplot(grid[1, 0])
    bins = np.linspace(0, 90, 10)
    for r in runs:
        if r["a"] == r["b"]:
            continue
        for frame, style in ((r["opening"], "--"), (r["mid"], "-")):
            tilt = tilt_in_hopper(frame)
            # Random orientations give a density proportional to sin(tilt).
            hist.hist(tilt, bins=bins, density=True, histtype="step", ls=style,
                      label=f"{r['label']}, t = {frame[0]:.2f} s (in the hopper)")
    grid_tilt = np.linspace(0, 90, 91)
    hist.plot(grid_tilt, np.sin(np.radians(grid_tilt)) * math.pi / 180, "k:", label="random")
    hist.set_xlabel("axis tilt from vertical [deg]")
    hist.set_ylabel("probability density [1/deg]")
    hist.legend(fontsize="small")
    coll = None
    for k, r in enumerate(runs):
        side = fig.add_subplot(grid[:, k + 1])
        coll = draw_side_view(side, r)
        if k == 0:
            side.set_ylabel("z [mm]")
    if coll is not None and runs[-1]["a"] != runs[-1]["b"]:
        fig.colorbar(coll, ax=side, label="axis tilt from vertical [deg]", shrink=0.6)
    fig.savefig(png, dpi=100)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
