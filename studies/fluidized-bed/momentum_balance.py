#!/usr/bin/env python3
"""Who carries a fluidized bed: the gas, the distributor, the side walls or the front and back plates.

Usage: momentum_balance.py OUT.png LABEL=RUN_DIR [LABEL=RUN_DIR ...] [--from T] [--until T]

Reads history.csv of `shapeflow bed` runs: the particles' vertical momentum balance per area of
the distributor between history lines (coupling/bed_momentum_balance.hpp),

    particle_acceleration = carried_by_gas + carried_by_walls_x + _y + _z - weight,

with the weight less buoyancy from summary.json. Prints, per run, the means over T_from to T_until
as shares of the weight: the walls normal to x (the side walls' friction), to y (the front and
back plates' friction) and to z (the distributor's support), the gas, the particles'
acceleration, and the pressure drop the run measures at the distributor (runs up to commit
751ae7f: at its lowest cells' centres). Draws the shares over time, as means over 0.1 s.
"""
import csv
import json
import sys

import matplotlib
import numpy as np

import bed_runs  # this folder's: what the plot scripts share

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLUMNS = ["carried_by_walls_x", "carried_by_walls_y", "carried_by_walls_z", "carried_by_gas",
           "particle_acceleration", "pressure_drop"]
NAMES = {"carried_by_walls_x": "side walls", "carried_by_walls_y": "front and back plates",
         "carried_by_walls_z": "distributor", "carried_by_gas": "gas",
         "particle_acceleration": "acceleration", "pressure_drop": "pressure drop"}
SMOOTHING = 0.1  # s


def read_run(run):
    with open(run / "history.csv") as f:
        # A run restarted from before the balance existed has lines without it: skipped.
        rows = [r for r in csv.DictReader(f) if r.get("carried_by_gas") not in (None, "")]
    if not rows:
        sys.exit(f"{run}: history.csv has no momentum balance (a run from before it)")
    history = {k: np.array([float(r[k]) for r in rows]) for k in ["time"] + COLUMNS}
    weight = json.loads((run / "summary.json").read_text())["weight_per_area"]
    return history, weight


def running_mean(t, y, width):
    dt = np.median(np.diff(t))
    n = max(1, int(round(width / dt)))
    kernel = np.ones(n) / n
    return np.convolve(y, kernel, mode="valid"), np.convolve(t, kernel, mode="valid")


def main(argv):
    args = bed_runs.parse(argv[1:], __doc__)
    out, runs, start, until = args.out, args.runs, args.start, args.until
    header = f"{'run':<34}" + "".join(f"{NAMES[c][:12]:>14}" for c in COLUMNS) + f"{'sum':>10}"
    print(f"shares of the weight over {start:g} to {until:g} s (sum: gas + walls - acceleration)")
    print(header)
    fig, axes = plt.subplots(1, len(runs), figsize=(5 * len(runs), 4.2), sharey=True,
                             squeeze=False)
    for (label, run), ax in zip(runs, axes[0]):
        h, weight = read_run(run)
        window = (h["time"] >= start) & (h["time"] <= until)
        if not window.any():
            sys.exit(f"{run}: no history lines between {start} and {until} s")
        means = {c: h[c][window].mean() / weight for c in COLUMNS}
        closure = (means["carried_by_gas"] + means["carried_by_walls_x"]
                   + means["carried_by_walls_y"] + means["carried_by_walls_z"]
                   - means["particle_acceleration"])
        print(f"{label:<34}" + "".join(f"{means[c]:>14.4f}" for c in COLUMNS)
              + f"{closure:>10.4f}")
        for c in COLUMNS:
            if c == "particle_acceleration":
                continue
            y, t = running_mean(h["time"], h[c] / weight, SMOOTHING)
            ax.plot(t, y, lw=1, label=NAMES[c], ls="--" if c == "pressure_drop" else "-")
        ax.axvspan(start, min(until, h["time"][-1]), color="0.92", zorder=0)
        ax.axhline(0, color="0.5", lw=0.5)
        ax.axhline(1, color="0.5", lw=0.5)
        ax.set_title(label)
        ax.set_xlabel("t (s)")
    axes[0][0].set_ylabel(f"share of the weight (means over {SMOOTHING:g} s)")
    axes[0][-1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv)
