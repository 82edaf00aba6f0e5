#!/usr/bin/env python3
"""The shapes of a fluidized bed's voids: rounded bubbles or flat slabs, measured.

Usage: void_shapes.py OUT.png LABEL=RUN_DIR [LABEL=RUN_DIR ...] [--from T] [--until T]

Reads the particle snapshots (particles_*.h5) of `shapeflow bed` runs between T_from and T_until
and, for each, maps the depth-averaged solid fraction on a common grid of 1.5 mm in x and z
(each particle's volume at its centre, smoothed by a Gaussian of 1.5 mm: the same map whatever
the run's gas grid, so that runs of different resolutions compare). The bed is the part above 3 mm
from the distributor and below its top, taken as 5 mm below the height that holds 95% of the
centres. Two measures of the voids' shape:

- The anisotropy of the structure, free of thresholds: the autocorrelation of the solid
  fraction's fluctuation over the bed, averaged over the snapshots, and the lags Lx and Lz at
  which it falls to one half along x and along z. Flat slabs across the width make Lx/Lz large;
  round bubbles make it about 1.
- The voids: connected regions of solid fraction below 0.3 (gas fraction above 0.7, midway
  between the bed's solid fraction of about 0.55 and none; a lower threshold breaks the
  particle-laden slabs into small pieces that look round) of at least 25 mm^2 wholly inside the
  bed (the ones that reach its top are erupting). Per void: its width W (horizontal extent),
  height H (vertical extent) and area.

Prints, per run: the snapshots, Lx, Lz and Lx/Lz, the voids per snapshot, their mean equivalent
diameter, the area-weighted median W/H (of all voids, and of those whose centroid lies in the
lower and in the upper half of the bed) and the share of the void area in slabs (W/H above 3, a
definition of this script). Draws the solid fraction of each run's last snapshot with its voids
outlined, and the area-weighted distribution of W/H of every run.
"""
import sys

import h5py
import matplotlib
import numpy as np
from scipy import ndimage

import bed_runs  # this folder's: what the plot scripts share
from plot_snapshot import read_case  # this folder's: the case text a snapshot carries

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BIN = 1.5e-3  # the map's spacing, about one bead
SMOOTHING = 1.5e-3  # the Gaussian's standard deviation
VOID_SOLID_FRACTION = 0.3
SMALLEST_VOID = 25e-6  # m^2: smaller gaps are the packing's, not bubbles
FLOOR = 3e-3
SLAB = 3.0


def snapshots(run, start, until):
    frames = []
    for path in sorted(run.glob("particles_[0-9]*.h5")):
        with h5py.File(path, "r") as f:
            t = float(f.attrs["time"])
        if start <= t <= until:
            frames.append((t, path))
    if not frames:
        sys.exit(f"{run}: no particle snapshots between {start} and {until} s")
    return sorted(frames)


def solid_fraction(path, case):
    """The depth-averaged solid fraction on the common grid, and the bed's top."""
    with h5py.File(path, "r") as f:
        x, kind = f["position"][:], f["type"][:].astype(int).ravel()
    width, depth, _ = case["bed"]["size"]
    volumes = np.array([np.pi / 6 * t["shape"]["d_eq"] ** 3 for t in case["types"].values()])
    top = np.percentile(x[:, 2], 95) - 5e-3
    nx, nz = int(round(width / BIN)), int(np.ceil((top + 0.02) / BIN))
    mass, _, _ = np.histogram2d(x[:, 0], x[:, 2], bins=(nx, nz),
                                range=((0, width), (0, nz * BIN)), weights=volumes[kind])
    fraction = mass / (BIN * BIN * depth)
    # Reflect at the side walls and the distributor: no particle lies beyond them.
    fraction = ndimage.gaussian_filter(fraction, SMOOTHING / BIN, mode="reflect")
    return fraction, top


def voids(fraction, top):
    """(W, H, area, centroid height over the bed's top, mask) of each void inside the bed."""
    z = (np.arange(fraction.shape[1]) + 0.5) * BIN
    inside = (z > FLOOR) & (z < top)
    labels, _ = ndimage.label(fraction < VOID_SOLID_FRACTION)
    found = []
    for k, where in enumerate(ndimage.find_objects(labels), start=1):
        mask = labels[where] == k
        rows = np.arange(where[1].start, where[1].stop)
        if not inside[rows].all():  # it reaches the surface or the distributor
            continue
        area = mask.sum() * BIN * BIN
        if area < SMALLEST_VOID:
            continue
        w = (mask.any(axis=1).sum()) * BIN
        h = (mask.any(axis=0).sum()) * BIN
        full = np.zeros_like(fraction, dtype=bool)
        full[where] = mask
        centroid = ((np.nonzero(mask)[1] + where[1].start + 0.5) * BIN).mean()
        found.append((w, h, area, centroid / top, full))
    return found


def correlation_sums(fraction, top):
    """The fluctuation's autocorrelation over the bed, unnormalised, and its overlap counts."""
    z = (np.arange(fraction.shape[1]) + 0.5) * BIN
    bed = fraction[:, (z > FLOOR) & (z < top)]
    fluctuation = bed - bed.mean()
    shape = [2 * n for n in bed.shape]  # zero-padded: no wrap-around
    spectrum = np.fft.rfft2(fluctuation, shape)
    ones = np.fft.rfft2(np.ones_like(bed), shape)
    correlation = np.fft.irfft2(spectrum * np.conj(spectrum), shape)
    overlap = np.fft.irfft2(ones * np.conj(ones), shape)
    return correlation[: bed.shape[0], : bed.shape[1]], overlap[: bed.shape[0], : bed.shape[1]]


def half_lag(correlation):
    """The lag at which a correlation that starts at 1 first falls to 1/2, interpolated."""
    below = np.nonzero(correlation < 0.5)[0]
    if not len(below):
        return float("inf")  # correlated over every lag the bed holds
    k = below[0]
    return BIN * (k - 1 + (correlation[k - 1] - 0.5) / (correlation[k - 1] - correlation[k]))


def weighted_median(values, weights):
    order = np.argsort(values)
    cumulative = np.cumsum(weights[order])
    return values[order][np.searchsorted(cumulative, 0.5 * cumulative[-1])]


def main():
    args = bed_runs.parse(sys.argv[1:], __doc__)
    out, runs, start, until = args.out, args.runs, args.start, args.until
    fig, axes = plt.subplots(1, len(runs) + 1, figsize=(3.2 * len(runs) + 4.5, 5.5),
                             squeeze=False)
    bins = np.linspace(0, 8, 33)
    print(f"{'run':<16} {'snapshots':>9} {'Lx [mm]':>7} {'Lz [mm]':>7} {'Lx/Lz':>5} "
          f"{'voids/snapshot':>14} {'d_eq [mm]':>9} {'median W/H':>10} {'lower':>5} {'upper':>5} "
          f"{'slab share':>10}")
    for (label, run), ax in zip(runs, axes[0]):
        frames = snapshots(run, start, until)
        case = read_case(frames[-1][1])
        ratios, areas, heights, correlations = [], [], [], []
        for t, path in frames:
            fraction, top = solid_fraction(path, case)
            correlations.append(correlation_sums(fraction, top))
            found = voids(fraction, top)  # the last frame's are drawn
            for w, h, area, height, _ in found:
                ratios.append(w / h)
                areas.append(area)
                heights.append(height)
        ratios, areas, heights = np.array(ratios), np.array(areas), np.array(heights)
        if len(ratios):
            median = weighted_median(ratios, areas)
            low, high = heights < 0.5, heights >= 0.5
            lower = weighted_median(ratios[low], areas[low]) if low.any() else float("nan")
            upper = weighted_median(ratios[high], areas[high]) if high.any() else float("nan")
            slabs = areas[ratios > SLAB].sum() / areas.sum()
            diameter = 1e3 * np.sqrt(4 * areas / np.pi).mean()
        else:
            median = slabs = diameter = lower = upper = float("nan")
        reach = min(c.shape[1] for c, _ in correlations)  # the lags every snapshot's bed has
        mean = (sum(c[:, :reach] for c, _ in correlations) /
                sum(n[:, :reach] for _, n in correlations))
        mean /= mean[0, 0]
        lx, lz = half_lag(mean[:, 0]), half_lag(mean[0, :])
        print(f"{label:<16} {len(frames):>9} {1e3 * lx:>7.1f} {1e3 * lz:>7.1f} {lx / lz:>5.2f} "
              f"{len(ratios) / len(frames):>14.2f} "
              f"{diameter:>9.1f} {median:>10.2f} {lower:>5.2f} {upper:>5.2f} {slabs:>10.2f}")
        axes[0, -1].hist(np.clip(ratios, 0, bins[-1]), bins=bins, weights=areas / areas.sum()
                         if len(areas) else None, histtype="step", lw=1.2,
                         label=f"{label}: Lx/Lz {lx / lz:.2f}, median W/H {median:.2f}, "
                         f"slabs {slabs:.0%}")
        extent = (0, 1e3 * fraction.shape[0] * BIN, 0, 1e3 * fraction.shape[1] * BIN)
        ax.imshow(fraction.T, origin="lower", extent=extent, cmap="Greys", vmin=0, vmax=0.6)
        for *_, mask in found:
            ax.contour(mask.T.astype(float), levels=[0.5], extent=extent, colors="tab:red",
                       linewidths=0.8)
        ax.axhline(1e3 * top, color="tab:blue", lw=0.6, ls=":")
        ax.set(title=f"{label}\nt = {t:.2f} s", xlabel="x [mm]", ylabel="z [mm]", aspect="equal")
    axes[0, -1].axvline(SLAB, color="k", lw=0.6, ls=":")
    axes[0, -1].set(xlabel="void width / height", ylabel="share of the void area",
                    title=f"voids from {start:g} s")
    axes[0, -1].legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.12))
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
