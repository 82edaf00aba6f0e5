#!/usr/bin/env python3
"""Energies of a `shapeflow dem` run against time. Usage: plot_energies.py RUN_DIR"""
import csv
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

run = pathlib.Path(sys.argv[1])
rows = list(csv.DictReader(open(run / "energies.csv")))
t = [float(r["time"]) for r in rows]
fig, ax = plt.subplots(figsize=(6.4, 4.0), constrained_layout=True)
for key in ("translational", "rotational", "elastic"):
    ax.semilogy(t, [max(float(r[key]), 1e-14) for r in rows], label=key)
potential = [float(r["potential"]) for r in rows]
ax.semilogy(t, [max(p - min(potential), 1e-14) for p in potential], label="potential - its minimum")
ax.set_xlabel("t [s]")
ax.set_ylabel("energy [J]")
ax.set_ylim(1e-12, None)
ax.grid(True, which="both", alpha=0.3)
ax.legend()
fig.savefig(run / "energies.png", dpi=120)
print(f"wrote {run / 'energies.png'}")
