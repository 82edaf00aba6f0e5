#!/usr/bin/env python3
"""Fluidized bed: pressure at the probe and its spectrum, bed height, voidage and orientations.

Usage: plot_bed.py OUT.png LABEL=RUN_DIR [LABEL=RUN_DIR ...] [--until T]

Reads history.csv, statistics.h5 and summary.json of `shapeflow bed` runs and draws, one colour per
run: (a) the gas pressure at the probe (45 mm above the distributor) over time; (b) its power
spectral density over the statistics' window (Welch's method, 4 s segments or the window if it is
shorter), with the dominant frequency marked (and the bubbles' peak below 4.5 Hz named: the
dominant one can be the distributor's line); (c) the bed height over time; (d) the time-averaged
voidage over height; (e) the distribution of |cos| of the elongated particles' axes to the
vertical (1 everywhere for random orientations); (f) the mean |cos z| over time. Prints, per run,
the mean and spread of the probe's pressure, the pressure drop over the weight, the dominant
frequency (and that of each half of the window, to show how far a short record's peak wanders)
and the mean bed height. `--until T` ends every run's time series at T seconds, so that
runs of different lengths compare over the same window (the voidage and orientation averages are
each run's own, over its statistics' window).
"""
import json
import pathlib
import sys

import h5py
import matplotlib
import numpy as np
from scipy import signal

import bed_runs  # this folder's: what the plot scripts share

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(run, until=float("inf")):
    run = pathlib.Path(run)
    history = np.genfromtxt(run / "history.csv", delimiter=",", names=True)
    history = history[history["time"] <= until]
    summary = json.loads((run / "summary.json").read_text())
    with h5py.File(run / "statistics.h5", "r") as f:
        profile = f["voidage_profile"][:]
        orientation = f["orientation"][:]
    return history, summary, profile, orientation


def spectrum(t, p, start):
    window = t >= start
    t, p = t[window], p[window]
    if len(t) < 16:
        return None, None, float("nan")
    rate = 1.0 / np.median(np.diff(t))
    segment = min(len(p), int(4.0 * rate))
    f, psd = signal.welch(p - p.mean(), fs=rate, nperseg=segment)
    useful = f > bed_runs.USEFUL[0]  # below: the window's length, not the bubbles
    dominant = f[useful][np.argmax(psd[useful])] if useful.any() else float("nan")
    return f, psd, dominant


def bubbles_peak(f, psd):
    """The highest peak below bed_runs.SPLIT: the dominant frequency may be the distributor's
    line instead (investigations.md, "Three placements")."""
    band = (f > bed_runs.USEFUL[0]) & (f < bed_runs.SPLIT)
    return f[band][np.argmax(psd[band])] if band.any() else float("nan")


def halves_dominant(t, p, start):
    """The dominant frequency of each half of the window: a periodogram of a few seconds of a
    bubbling bed has one peak per realisation, and the halves show how far it wanders."""
    window = t >= start
    t, p = t[window], p[window]
    middle = t[0] + 0.5 * (t[-1] - t[0])
    if middle - t[0] < 1.0:  # a peak needs a few periods of 0.3 to 0.4 s
        return [float("nan")] * 2
    return [spectrum(t[part], p[part], t[part][0])[2] for part in (t < middle, t >= middle)]


def main():
    args = bed_runs.parse(sys.argv[1:], __doc__, window=False)
    out, runs, until = args.out, args.runs, args.until
    fig, ax = plt.subplots(2, 3, figsize=(15, 8))
    for label, run in runs:
        h, s, profile, orientation = load(run, until)
        start = s["statistics"]["from"]
        t = h["time"]
        (line,) = ax[0, 0].plot(t, h["probe_pressure"], lw=0.6, label=label)
        colour = line.get_color()
        f, psd, dominant = spectrum(t, h["probe_pressure"], start)
        bubbles = float("nan")
        if f is not None:
            bubbles = bubbles_peak(f, psd)
            ax[0, 1].semilogy(f, psd, color=colour,
                              label=f"{label}: {dominant:.2f} Hz (bubbles {bubbles:.2f} Hz)")
            ax[0, 1].axvline(dominant, color=colour, ls=":", lw=0.8)
        ax[0, 2].plot(t, 1e3 * h["bed_height"], color=colour, lw=0.8, label=label)
        ax[1, 0].plot(profile[:, 1], 1e3 * profile[:, 0], color=colour, label=label)
        if s["orientation"]["elongated_per_sample"] > 0:
            ax[1, 1].step(orientation[:, 0], orientation[:, 1], where="mid", color=colour,
                          label=label)
            ax[1, 2].plot(t, h["mean_abs_cos_z"], color=colour, lw=0.8, label=label)
        window = t >= start
        drop = h["pressure_drop"][window].mean() / s["weight_per_area"]
        first, second = halves_dominant(t, h["probe_pressure"], start)
        halves = (f"in each half of the window {first:.2f} and {second:.2f} Hz"
                  if np.isfinite(first) else "the halves too short for a peak of their own")
        lying = (f"mean |cos z| {s['orientation']['mean_abs_cos_z']:.3f}, "
                 if s["orientation"]["elongated_per_sample"] > 0 else "")
        print(f"{label}: {start:.2f} to {t[-1]:.2f} s, probe "
              f"{h['probe_pressure'][window].mean():.1f} +- {h['probe_pressure'][window].std():.1f}"
              f" Pa, pressure drop {drop:.3f} of the weight, dominant frequency "
              f"{dominant:.2f} Hz (resolution {1 / min(4.0, t[-1] - start):.2f} Hz; {halves}; "
              f"the bubbles' band's peak, below {bed_runs.SPLIT} Hz: {bubbles:.2f} Hz), "
              f"bed height {1e3 * h['bed_height'][window].mean():.1f} mm, {lying}"
              f"{s['simulated_seconds_per_wall_hour']:.3g} simulated s per hour")
    probe = 1e3 * load(runs[0][1])[1]["probe_height"]
    ax[0, 0].set(xlabel="t [s]", ylabel="pressure at the probe [Pa]",
                 title=f"(a) gas pressure {probe:.0f} mm above the distributor")
    ax[0, 1].set(xlabel="f [Hz]", ylabel="PSD [Pa$^2$/Hz]", xlim=(0, 10),
                 title="(b) its power spectrum (statistics' window)")
    ax[0, 2].set(xlabel="t [s]", ylabel="bed height [mm]", title="(c) bed height")
    ax[1, 0].set(xlabel="voidage (time and cross-section average)", ylabel="height [mm]",
                 title="(d) voidage profile", xlim=(0.3, 1.02))
    ax[1, 1].axhline(1, color="grey", ls="--", lw=0.8, label="random")
    ax[1, 1].set(xlabel="|cos| of the axis to the vertical", ylabel="probability density",
                 title="(e) orientation (0: lying, 1: upright)", xlim=(0, 1))
    ax[1, 2].axhline(0.5, color="grey", ls="--", lw=0.8, label="random")
    ax[1, 2].set(xlabel="t [s]", ylabel="mean |cos z|", title="(f) orientation over time",
                 ylim=(0, 1))
    for a in ax.flat:
        if a.get_legend_handles_labels()[0]:
            a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
