#!/usr/bin/env python3
"""The observed order of a grid study from `shapeflow ibm` runs that differ only in d/h.

    grid_convergence.py [--reference CD] [--correction F] [--figure FILE] RUN_DIR RUN_DIR RUN_DIR [...]

reads each run's summary.json (d_eq_over_h and CD), and from the three finest grids, refined by a
common ratio r, prints the observed order p = log(|C1 - C2| / |C2 - C3|) / log(r) and the
Richardson extrapolation C3 + (C3 - C2) / (r^p - 1), with the grid convergence index of Roache
(1994), GCI = 1.25 |C3 - C2| / (r^p - 1) / |C3|, as the error band of the finest grid. With
--figure it draws C_D against h/d with the extrapolated curve C_inf + K h^p and the reference.
--correction multiplies every C_D by a factor measured apart (the blockage of the runs' box against
an unbounded one, docs/validation.md); the order does not depend on it.
"""
import argparse
import json
import math
import pathlib
import sys


def read(run):
    summary = json.loads((pathlib.Path(run) / "summary.json").read_text())
    return summary["d_eq_over_h"], summary["CD"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--reference", type=float, help="a reference C_D to compare with")
    parser.add_argument("--reference-label", default="reference")
    parser.add_argument("--figure", help="write the plot here (png)")
    parser.add_argument("--correction", type=float, default=1.0,
                        help="multiply every C_D by this (a blockage correction)")
    args = parser.parse_args()
    points = sorted((n, args.correction * c) for n, c in map(read, args.runs))  # coarse to fine
    if len(points) < 3:
        sys.exit("grid_convergence.py: needs three runs or more")
    (n1, c1), (n2, c2), (n3, c3) = points[-3:]
    r, r_next = n2 / n1, n3 / n2
    if abs(r - r_next) > 1e-9 * r:
        sys.exit(f"grid_convergence.py: the refinement ratios differ ({r:g}, {r_next:g})")
    print("d/h      C_D")
    for n, c in points:
        line = f"{n:5g}  {c:.5f}"
        if args.reference:
            line += f"  {100 * (c / args.reference - 1):+.2f}% against {args.reference_label}"
        print(line)
    # Monotone convergence defines an order; differences of opposite sign do not (the finest
    # grids then agree to their difference, whatever its cause).
    monotone = (c1 - c2) * (c2 - c3) > 0
    if monotone:
        p = math.log(abs(c1 - c2) / abs(c2 - c3)) / math.log(r)
        extrapolated = c3 + (c3 - c2) / (r**p - 1)
        gci = 1.25 * abs(c3 - c2) / (r**p - 1) / abs(c3)
        print(f"observed order p = {p:.2f} (refinement ratio {r:g})")
        print(f"Richardson extrapolation C_D = {extrapolated:.5f}; "
              f"GCI of d/h = {n3:g}: {100 * gci:.2f}%")
        if args.reference:
            print(f"extrapolated against {args.reference_label}: "
                  f"{100 * (extrapolated / args.reference - 1):+.2f}%")
    else:
        print(f"the differences change sign ({c2 - c1:+.5f}, then {c3 - c2:+.5f}): no observed "
              f"order; d/h = {n2:g} and {n3:g} agree within {100 * abs(c3 / c2 - 1):.3f}%")
    if not args.figure:
        return
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    h = np.array([1 / n for n, _ in points])
    cd = np.array([c for _, c in points])
    fig, ax = plt.subplots(figsize=(5, 3.6))
    ax.plot(h, cd, "o", label="shapeflow ibm")
    if monotone:
        k = (c3 - extrapolated) / (1 / n3) ** p
        curve = np.linspace(0, h.max() * 1.1, 100)
        ax.plot(curve, extrapolated + k * curve**p, "-", lw=1,
                label=f"C_inf + K h^p, p = {p:.2f}")
        ax.plot([0], [extrapolated], "s", label=f"Richardson: {extrapolated:.4f}")
    if args.reference:
        ax.axhline(args.reference, color="k", ls="--", lw=0.8, label=args.reference_label)
    ax.set_xlabel("h / d")
    ax.set_ylabel("C_D")
    ax.set_xlim(left=0)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.figure, dpi=150)
    print(f"wrote {args.figure}")


if __name__ == "__main__":
    main()
