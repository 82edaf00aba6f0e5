#!/usr/bin/env python3
"""The observed order of a grid study from `shapeflow ibm` runs that differ only in d/h.

    grid_convergence.py [--quantity CD[,CL,CT]] [--reference C] [--correction F] [--figure FILE]
                        RUN_DIR RUN_DIR RUN_DIR [...]

reads each run's summary.json (d_eq_over_h and the coefficient, C_D unless --quantity says
otherwise) and from the three finest grids prints the observed order p, the Richardson
extrapolation and Roache's (1994) grid convergence index GCI = 1.25 |C3 - C2| / (r^p - 1) / |C3|
as the error band of the finest grid (C3 finest, r its refinement ratio over C2). The ratios need
not be equal: p then solves the fixed point of Celik et al. (2008, J. Fluids Eng. 130, 078001,
eqs. 3a-3c), p = (ln|(C1 - C2) / (C2 - C3)| + q(p)) / ln r32 with
q(p) = ln((r32^p - 1) / (r21^p - 1)), r21 = n2 / n1, r32 = n3 / n2 (Celik's sign s is 1: differences
of opposite sign, or a p <= 0 from differences that grow, give no order); with equal ratios q = 0
and p = ln|(C1 - C2) / (C2 - C3)| / ln r.
With --figure it draws the coefficient against h/d with the extrapolated curve C_inf + K h^p and
the reference. --correction multiplies every value by a factor measured apart (the blockage of
the runs' box against an unbounded one, docs/validation.md); the order does not depend on it.
"""
import argparse
import json
import math
import pathlib
import sys


def read(run, quantity):
    summary = json.loads((pathlib.Path(run) / "summary.json").read_text())
    return summary["d_eq_over_h"], summary[quantity]


def observed_order(c1, c2, c3, r21, r32):
    """Celik et al. (2008) eqs. 3a-3c, coarse to fine; None when the differences change sign or
    do not shrink (no order then)."""
    e21, e32 = c1 - c2, c2 - c3
    if e21 * e32 <= 0:
        return None
    p = math.log(abs(e21 / e32)) / math.log(r32)  # the equal-ratio order as the first guess
    for _ in range(200):
        if p <= 0:
            return None
        q = math.log((r32**p - 1) / (r21**p - 1))  # s = 1: the differences have one sign
        p_next = (math.log(abs(e21 / e32)) + q) / math.log(r32)
        if abs(p_next - p) < 1e-12:
            break
        p = p_next
    return p if p > 0 else None


def study(name, points, reference, reference_label):
    """Prints one coefficient's study; returns (p, extrapolated), both None without an order."""
    (n1, c1), (n2, c2), (n3, c3) = points[-3:]
    r21, r32 = n2 / n1, n3 / n2  # coarse to fine
    print(f"d/h      {name}")
    for n, c in points:
        line = f"{n:5g}  {c:.5f}"
        if reference:
            line += f"  {100 * (c / reference - 1):+.2f}% against {reference_label}"
        print(line)
    # Monotone convergence defines an order; differences of opposite sign do not (the finest
    # grids then agree to their difference, whatever its cause).
    p = observed_order(c1, c2, c3, r21, r32)
    if p is None:
        print(f"the differences change sign or grow ({c2 - c1:+.5f}, then {c3 - c2:+.5f}): no "
              f"observed order; d/h = {n2:g} and {n3:g} agree within "
              f"{100 * abs(c3 / c2 - 1):.3f}%")
        return None, None
    extrapolated = c3 + (c3 - c2) / (r32**p - 1)
    gci = 1.25 * abs(c3 - c2) / (r32**p - 1) / abs(c3)
    ratios = f"{r32:g}" if abs(r21 - r32) < 1e-9 * r32 else f"{r21:g}, then {r32:g}"
    print(f"observed order p = {p:.2f} (refinement ratios {ratios})")
    print(f"Richardson extrapolation {name} = {extrapolated:.5f}; GCI of d/h = {n3:g}: "
          f"{100 * gci:.2f}%; d/h = {n3:g} is {100 * (c3 / extrapolated - 1):+.2f}% from it")
    if reference:
        print(f"extrapolated against {reference_label}: "
              f"{100 * (extrapolated / reference - 1):+.2f}%")
    return p, extrapolated


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--quantity", default="CD",
                        help="the coefficients of summary.json to study, comma-separated "
                             "(CD, CL, CT, CR; default CD): one panel each")
    parser.add_argument("--reference", type=float,
                        help="a reference value to compare with (the first quantity's)")
    parser.add_argument("--reference-label", default="reference")
    parser.add_argument("--figure", help="write the plot here (png)")
    parser.add_argument("--correction", type=float, default=1.0,
                        help="multiply every value by this (a blockage correction)")
    args = parser.parse_args()
    names = args.quantity.split(",")
    for name in names:
        if name not in ("CD", "CL", "CT", "CR"):
            sys.exit(f"grid_convergence.py: --quantity {name}: not one of CD, CL, CT, CR")
    if len(args.runs) < 3:
        sys.exit("grid_convergence.py: needs three runs or more")
    studies = []
    for i, name in enumerate(names):
        points = sorted((n, args.correction * c) for n, c in (read(r, name) for r in args.runs))
        reference = args.reference if i == 0 else None
        if i:
            print()
        studies.append((name, points, reference, *study(name, points, reference,
                                                          args.reference_label)))
    if not args.figure:
        return
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    fig, axes = plt.subplots(1, len(studies), figsize=(5 * len(studies), 3.6), squeeze=False)
    for ax, (name, points, reference, p, extrapolated) in zip(axes[0], studies):
        h = np.array([1 / n for n, _ in points])
        values = np.array([c for _, c in points])
        ax.plot(h, values, "o", label="shapeflow ibm")
        if p is not None:
            n3, c3 = points[-1]
            k = (c3 - extrapolated) / (1 / n3) ** p
            curve = np.linspace(0, h.max() * 1.1, 100)
            ax.plot(curve, extrapolated + k * curve**p, "-", lw=1,
                    label=f"C_inf + K h^p, p = {p:.2f}")
            ax.plot([0], [extrapolated], "s", label=f"Richardson: {extrapolated:.4f}")
        if reference:
            ax.axhline(reference, color="k", ls="--", lw=0.8, label=args.reference_label)
        ax.set_xlabel("h / d_eq")
        ax.set_ylabel(name.replace("C", "C_", 1))
        ax.set_xlim(left=0)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.figure, dpi=150)
    print(f"wrote {args.figure}")


if __name__ == "__main__":
    main()
