#!/usr/bin/env python3
"""Filling error against the number of spheres, one line per shape, from the summary.json files
that studies/shapes/run.sh writes. Usage: plot_filling_error.py FILLING_DIR OUTPUT.png"""
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

root = pathlib.Path(sys.argv[1])
output = pathlib.Path(sys.argv[2])
figures = [
    ("symmetric_difference", "|union xor body| / V"),
    ("volume_error", "|V_union - V| / V"),
    ("inertia_error", "max |I_union - I| / I"),
    ("max_distance_over_d_eq", "max surface distance / d_eq"),
]
fig, axes = plt.subplots(1, len(figures), figsize=(4.2 * len(figures), 3.8), constrained_layout=True)
rows = []
for shape_dir in sorted(p for p in root.iterdir() if p.is_dir()):
    points = []
    for run in shape_dir.iterdir():
        summary = run / "summary.json"
        if summary.exists():
            points.append(json.loads(summary.read_text())["filling"])
    points.sort(key=lambda f: f["spheres"])
    n = [p["spheres"] for p in points]
    for ax, (key, label) in zip(axes, figures):
        ax.loglog(n, [max(abs(p[key]), 1e-5) for p in points], "o-", label=shape_dir.name)
        ax.set_xlabel("spheres N")
        ax.set_title(label, fontsize=10)
    rows += [(shape_dir.name, p) for p in points]
for ax in axes:
    ax.grid(True, which="both", alpha=0.3)
axes[0].legend(fontsize=8)
fig.savefig(output, dpi=120)

print(f"{'shape':<18}{'N':>4}{'vol err %':>11}{'sym diff %':>12}{'inertia %':>11}{'max/d_eq':>10}{'rms/d_eq':>10}")
for name, p in rows:
    print(f"{name:<18}{p['spheres']:>4}{100 * p['volume_error']:>11.3f}{100 * p['symmetric_difference']:>12.2f}"
          f"{100 * p['inertia_error']:>11.2f}{p['max_distance_over_d_eq']:>10.4f}{p['rms_distance_over_d_eq']:>10.4f}")
print(f"wrote {output}")
