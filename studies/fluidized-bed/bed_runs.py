"""What the bed's plot scripts share: the command line OUT.png LABEL=RUN_DIR ... [--from T]
[--until T], a run's history over a window, and its spectra's bands.

Each script passes its own docstring (the usage printed on a mistake) and the options it takes
beyond those; `runs` comes back as (label, run folder) pairs in the order given.
"""

import argparse
import json
import pathlib
import sys

import numpy as np
from scipy import signal

# The probe's spectrum holds two bands: the bubbles' below SPLIT and the distributor's line
# (its lowest layer landing and lifting off, about 6 to 7 Hz) above it (investigations.md, "The
# distributor's pulses"). Below 0.2 Hz is the window's length, above 10 Hz nothing of the bed's.
SPLIT = 4.5  # Hz
USEFUL = (0.2, 10.0)  # Hz


def run_pair(text):
    label, sep, path = text.partition("=")
    if not sep or not label or not path:
        raise argparse.ArgumentTypeError(f"'{text}' is not LABEL=RUN_DIR")
    return label, pathlib.Path(path)


def parse(argv, doc, window=True, zoom=False):
    parser = argparse.ArgumentParser(usage=argparse.SUPPRESS, description=doc,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.error = lambda message: sys.exit(f"{doc}\nerror: {message}")
    parser.add_argument("out", type=pathlib.Path)
    parser.add_argument("runs", type=run_pair, nargs="+")
    if window:
        parser.add_argument("--from", dest="start", type=float, default=0.0)
    parser.add_argument("--until", type=float, default=float("inf"))
    if zoom:
        parser.add_argument("--zoom", type=float, nargs=2, metavar=("T0", "T1"))
    return parser.parse_intermixed_args(argv)


def history(run, start, until, least):
    """A run's history.csv, its weight per area of the distributor (summary.json) and the mask of
    the lines from `start` to `until`; stops, naming the run, if they span less than `least` s."""
    h = np.genfromtxt(run / "history.csv", delimiter=",", names=True)
    weight = json.loads((run / "summary.json").read_text())["weight_per_area"]
    t = h["time"]
    window = (t >= start) & (t <= until)
    if not window.any() or t[window][-1] - t[window][0] < least:
        sys.exit(f"{run}: less than {least:g} s of history between {start} and {until} s")
    return h, weight, window


def normalised_periodogram(t, y):
    """The periodogram of y (Hann, one window) between the USEFUL limits, normalised by its
    variance there."""
    rate = 1.0 / np.median(np.diff(t))
    f, psd = signal.periodogram(y - y.mean(), fs=rate, window="hann")
    useful = (f > USEFUL[0]) & (f < USEFUL[1])
    return f[useful], psd[useful] / np.trapz(psd[useful], f[useful])


def band(f, psd, low, high):
    """A normalised spectrum's share of the variance from low to high, its peak and centroid."""
    inside = (f >= low) & (f < high)
    share = np.trapz(psd[inside], f[inside])
    peak = f[inside][np.argmax(psd[inside])]
    centroid = np.trapz(f[inside] * psd[inside], f[inside]) / share
    return share, peak, centroid
