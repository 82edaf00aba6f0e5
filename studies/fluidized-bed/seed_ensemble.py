#!/usr/bin/env python3
"""The bed over several placements of its particles: what one run's spectrum and means are worth.

Usage: seed_ensemble.py OUT.png BED:SEED=RUN_DIR [BED:SEED=RUN_DIR ...] [--from T] [--until T]

Each run is one realisation of a bed (the same case with another `dem.seed`). Runs whose labels
share the part before the colon form one ensemble (a label without a colon: its own). Over the
window T_from to T_until the script takes, per run, the means of history.csv (the probe's
pressure, the pressure drop and the shares of the weight, as momentum_balance.py does) and the
periodograms (Hann, one window) of the probe's pressure and of the distributor's share,
normalised by their variance between 0.2 and 10 Hz. A single periodogram has two degrees of
freedom a bin: its peak wanders by a bin or more from one realisation to the next. The ensemble's
mean periodogram has 2 N, and the spread of the members' peaks is the error of a one-run figure.

Prints, per run and per ensemble: the means; the probe's share of its variance below 4.5 Hz
(the bubbles' band), and that band's peak and centroid; the distributor's peak above 4.5 Hz
(its line); and, at the line, the coherence of the probe's pressure with the distributor's load
and the pressure's lag behind the load (1 Hz bins). The ensembles' lines give the mean +-
standard deviation over the members. Draws, one row per ensemble: (a) the probe's pressure of
each member; (b) the probe's spectra, the members thin and their mean thick; (c) the same for
the distributor's share.
"""
import sys

import matplotlib
import numpy as np
from scipy import signal

import bed_runs  # this folder's: what the plot scripts share

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SPLIT, USEFUL = bed_runs.SPLIT, bed_runs.USEFUL
band, normalised_periodogram = bed_runs.band, bed_runs.normalised_periodogram


def figures(f, probe, distributor):
    share, peak, centroid = band(f, probe, USEFUL[0], SPLIT)
    return {"bubbles' share": share, "bubbles' peak [Hz]": peak,
            "bubbles' centroid [Hz]": centroid,
            "distributor's line [Hz]": band(f, distributor, SPLIT, USEFUL[1])[1]}


def coupling_at(t, load, pressure, line):
    """The coherence of the probe's pressure with the distributor's load at the line (Welch, 1 s
    segments: 1 Hz bins), and how far the pressure lags the load there, in degrees."""
    rate = 1.0 / np.median(np.diff(t))
    x, y = load - load.mean(), pressure - pressure.mean()
    f, coherence = signal.coherence(x, y, fs=rate, nperseg=int(rate))
    _, cross = signal.csd(x, y, fs=rate, nperseg=int(rate))
    k = np.argmin(np.abs(f - line))
    return coherence[k], -np.degrees(np.angle(cross[k]))


def one_run(run, start, until):
    h, weight, window = bed_runs.history(run, start, until, least=2.0)
    h = h[window]
    t = h["time"]
    f, probe = normalised_periodogram(t, h["probe_pressure"])
    _, distributor = normalised_periodogram(t, h["carried_by_walls_z"])
    spectral = figures(f, probe, distributor)
    coherence, lag = coupling_at(t, h["carried_by_walls_z"], h["probe_pressure"],
                                 spectral["distributor's line [Hz]"])
    means = {"probe [Pa]": h["probe_pressure"].mean(), "probe's rms [Pa]": h["probe_pressure"].std(),
             "pressure drop": h["pressure_drop"].mean() / weight,
             "the gas": h["carried_by_gas"].mean() / weight,
             "the plates": h["carried_by_walls_y"].mean() / weight,
             "the distributor": h["carried_by_walls_z"].mean() / weight,
             "bed height [mm]": 1e3 * h["bed_height"].mean()}
    return {"t": t, "p": h["probe_pressure"], "f": f, "probe": probe, "distributor": distributor,
            "figures": {**means, **spectral, "the probe's coherence with the line": coherence,
                        "the probe's lag behind the distributor [deg]": lag}}


def ensembles(runs):
    groups = {}
    for label, run in runs:
        bed, _, member = label.partition(":")
        groups.setdefault(bed, []).append((member or bed, run))
    return groups


def on_common_frequencies(members):
    """The members' spectra on the first member's frequencies (windows of unequal length)."""
    f = members[0]["f"]
    return f, [np.interp(f, m["f"], m[key]) for key in ("probe", "distributor") for m in members]


def report(bed, members):
    for name, m in members:
        print(f"{bed}:{name}: " + ", ".join(f"{k} {v:.4g}" for k, v in m["figures"].items()))
    if len(members) < 2:
        return
    table = {k: np.array([m["figures"][k] for _, m in members]) for k in members[0][1]["figures"]}
    print(f"{bed}, {len(members)} members (mean +- standard deviation): " +
          ", ".join(f"{k} {v.mean():.4g} +- {v.std(ddof=1):.2g}" for k, v in table.items()))


def main(argv):
    args = bed_runs.parse(argv[1:], __doc__)
    groups = ensembles(args.runs)
    fig, axes = plt.subplots(len(groups), 3, figsize=(16, 3.8 * len(groups)), squeeze=False,
                             gridspec_kw={"width_ratios": [1.6, 1, 1]})
    for (bed, labelled), (ax_time, ax_probe, ax_distributor) in zip(groups.items(), axes):
        members = [(name, one_run(run, args.start, args.until)) for name, run in labelled]
        report(bed, members)
        runs = [m for _, m in members]
        f, spectra = on_common_frequencies(runs)
        probe_mean = np.mean(spectra[:len(runs)], axis=0)
        distributor_mean = np.mean(spectra[len(runs):], axis=0)
        mean = figures(f, probe_mean, distributor_mean)
        print(f"{bed}, the members' mean spectrum: " +
              ", ".join(f"{k} {v:.4g}" for k, v in mean.items() if k != "bubbles' share"))
        for (name, m), colour in zip(members, (f"C{i}" for i in range(10))):
            ax_time.plot(m["t"], m["p"], color=colour, lw=0.5, label=name)
            ax_probe.semilogy(m["f"], m["probe"], color=colour, lw=0.6, alpha=0.7)
            ax_distributor.semilogy(m["f"], m["distributor"], color=colour, lw=0.6, alpha=0.7)
        for ax, spectrum, peak in ((ax_probe, probe_mean, mean["bubbles' peak [Hz]"]),
                                   (ax_distributor, distributor_mean,
                                    mean["distributor's line [Hz]"])):
            ax.semilogy(f, spectrum, color="k", lw=1.6, label=f"mean of {len(runs)}: {peak:.2f} Hz")
            ax.axvline(SPLIT, color="0.5", ls=":", lw=0.8)
            ax.axvline(peak, color="k", ls="--", lw=0.8)
            ax.legend(fontsize=8)
        ax_time.set(xlabel="t [s]", ylabel="pressure at the probe [Pa]",
                    title=f"{bed}: (a) the probe, placement by placement")
        ax_time.legend(fontsize=8, ncol=len(runs))
        ax_probe.set(xlabel="f [Hz]", ylabel="PSD / variance [1/Hz]",
                     title="(b) the probe's spectra; the bubbles below 4.5 Hz")
        ax_distributor.set(xlabel="f [Hz]", ylabel="PSD / variance [1/Hz]",
                           title="(c) the distributor's share; its line above 4.5 Hz")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main(sys.argv)
