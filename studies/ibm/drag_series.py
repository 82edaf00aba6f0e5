#!/usr/bin/env python3
"""C_D of a series of `shapeflow ibm` runs against a reference correlation, with the tolerance.

Usage: drag_series.py OUT.png RUN_DIR [RUN_DIR ...] [--reference SOURCE] [--tolerance PERCENT]

Reads each run's summary.json (Re, d/h, C_D, converged), prints a table of C_D against the
reference and draws C_D against Re with the reference curve above, and the relative difference
with the +-tolerance band below. The reference (default clift-grace-weber, issue 4's 3%) is
evaluated by `shapeflow correlation eval`, the C++ code the coupled solver runs; this script only
reads and draws.
"""
import argparse
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "correlations"))
from correlation_eval import evaluate  # noqa: E402


def drag(source, re):
    return np.array([r["CD"] for r in evaluate(source, re, [0.0])])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--reference", default="clift-grace-weber")
    parser.add_argument("--tolerance", type=float, default=3.0)
    args = parser.parse_args()

    points = []
    for run in args.runs:
        summary = json.loads((pathlib.Path(run) / "summary.json").read_text())
        points.append((summary["Re"], summary["d_eq_over_h"], summary["CD"], summary["converged"],
                       run))
    points.sort()
    re = np.array([p[0] for p in points])
    cd = np.array([p[2] for p in points])
    reference = drag(args.reference, re)
    difference = 100 * (cd / reference - 1)

    print(f"{'Re':>8} {'d/h':>5} {'C_D':>9} {args.reference:>18} {'difference':>11}  run")
    for (r, dh, c, converged, run), ref, diff in zip(points, reference, difference):
        flag = "" if converged else "  (not converged)"
        print(f"{r:8g} {dh:5g} {c:9.4f} {ref:18.4f} {diff:+10.2f}%  {run}{flag}")

    curve_re = np.logspace(np.log10(re.min() / 1.5), np.log10(re.max() * 1.5), 80)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6, 6), sharex=True,
                                      gridspec_kw={"height_ratios": [3, 1]})
    top.loglog(curve_re, drag(args.reference, curve_re), "--", color="k", label=args.reference)
    top.loglog(re, cd, "o", color="C0", label="shapeflow DNS")
    top.set_ylabel("C_D")
    top.legend()
    bottom.axhspan(-args.tolerance, args.tolerance, color="C2", alpha=0.15,
                   label=f"+-{args.tolerance:g}%")
    bottom.axhline(0, color="k", lw=0.5)
    bottom.semilogx(re, difference, "o-", color="C0")
    bottom.set_ylabel("DNS / reference - 1 (%)")
    bottom.set_xlabel("Re")
    bottom.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
