#!/usr/bin/env python3
"""The distributor's pulses: how the bed's lowest layer lands on the plate and lifts off.

Usage: distributor_pulses.py OUT.png LABEL=RUN_DIR [LABEL=RUN_DIR ...] [--from T] [--until T]
                             [--zoom T0 T1]

Reads history.csv of `shapeflow bed` runs and draws, one row per run: (a) the pressure at the
probe, the bed height and the distributor's share of the weight (its support of the particles,
coupling/bed_momentum_balance.hpp) from T0 to T1 (default: the last second); (b) the power
spectra of the three over T_from to T_until (one periodogram of the window, Hann), each
normalised by its variance between 0.2 and 10 Hz. Prints, per run and signal, the share of that
variance below and above 4.5 Hz and the frequency of each band's peak: a bubbling bed's pressure
holds the bubbles' band, and a layer that lands on the plate and lifts off again at a regular
rate puts its own line into the distributor's load, and into the pressure and height it moves.
"""
import sys

import matplotlib

import bed_runs  # this folder's: what the plot scripts share

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SIGNALS = [("probe_pressure", "pressure at the probe [Pa]", 1.0),
           ("bed_height", "bed height [mm]", 1e3),
           ("carried_by_walls_z", "the distributor's share of the weight", None)]
SPLIT = bed_runs.SPLIT


def main(argv):
    args = bed_runs.parse(argv[1:], __doc__, zoom=True)
    out, runs, start, until, zoom = args.out, args.runs, args.start, args.until, args.zoom
    fig, axes = plt.subplots(len(runs), 2, figsize=(13, 3.6 * len(runs)), squeeze=False,
                             gridspec_kw={"width_ratios": [2, 1]})
    for (label, run), (ax_time, ax_psd) in zip(runs, axes):
        h, weight, window = bed_runs.history(run, start, until, least=1.0)
        t = h["time"]
        shown = (t >= zoom[0]) & (t <= zoom[1]) if zoom else t >= t[-1] - 1.0
        twin = ax_time.twinx()
        third = ax_time.twinx()
        third.spines["right"].set_position(("axes", 1.09))
        for (name, axis_label, scale), ax, colour in zip(SIGNALS, (ax_time, twin, third),
                                                         ("C0", "C1", "C2")):
            y = h[name] * (scale if scale else 1.0 / weight)
            ax.plot(t[shown], y[shown], color=colour, lw=0.8)
            ax.set_ylabel(axis_label, color=colour)
            f, psd = bed_runs.normalised_periodogram(t[window], y[window])
            bands = [bed_runs.band(f, psd, *limits)[:2]
                     for limits in ((bed_runs.USEFUL[0], SPLIT), (SPLIT, bed_runs.USEFUL[1]))]
            ax_psd.semilogy(f, psd, color=colour, lw=1, label=axis_label)
            print(f"{label}, {axis_label}: over {t[window][0]:.2f} to {t[window][-1]:.2f} s, "
                  f"below {SPLIT} Hz {bands[0][0]:.2f} of the variance (peak {bands[0][1]:.2f} Hz),"
                  f" above {bands[1][0]:.2f} (peak {bands[1][1]:.2f} Hz)")
        ax_time.set(xlabel="t [s]", title=f"{label}: (a) probe, height and distributor")
        ax_psd.axvline(SPLIT, color="0.5", ls=":", lw=0.8)
        ax_psd.set(xlabel="f [Hz]", ylabel="PSD / variance [1/Hz]",
                   title=f"(b) spectra over {t[window][0]:.1f} to {t[window][-1]:.1f} s")
        ax_psd.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv)
