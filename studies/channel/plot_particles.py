#!/usr/bin/env python3
"""Particle statistics of `shapeflow channel` runs against y+ (Marchioli et al. 2008's plots):
concentration over its mean, mean stream-wise particle velocity U+, rms u'+ and, for elongated
particles, the mean |direction cosine| of the symmetry axis with the stream (x) and the wall
normal (y).

    python3 studies/channel/plot_particles.py RUN_DIR [RUN_DIR ...] [-o particles.png]

Prints, per run, the concentration in the bin nearest the wall and the ratio to the St+ = 1 run's
when there is one (the benchmark's trend: it grows with St up to St+ of about 25).
"""
import argparse
import json
import os

import numpy as np


def load(run):
    data = np.genfromtxt(os.path.join(run, "particles.csv"), delimiter=",", names=True)
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    return data, summary


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("-o", "--output", default="particles.png")
    args = parser.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 4, figsize=(16, 4))
    for k, run in enumerate(args.runs):
        if not os.path.exists(os.path.join(run, "particles.csv")):
            print(f"{run}: no particles.csv, skipped")
            continue
        d, s = load(run)
        name = os.path.basename(os.path.normpath(run))
        yp = d["y_plus"]
        axes[0].loglog(yp, np.maximum(d["concentration"], 1e-3), "o-", ms=3, label=name)
        axes[1].semilogx(yp, d["u_plus"], "o-", ms=3, label=name)
        axes[2].plot(yp, d["u_rms_plus"], "o-", ms=3, label=name)
        if np.any(np.abs(d["cos_x"] - d["cos_y"]) > 1e-9) or "fibre" in name:
            axes[3].semilogx(yp, d["cos_x"], "o-", ms=3, label=name + " |cos x|")
            axes[3].semilogx(yp, d["cos_y"], "s--", ms=3, label=name + " |cos y|")
        if "hard_collisions" in s["particles"]:
            print(f"{name}: {s['particles']['hard_collisions']:.0f} collisions between particles")
        print(f"{name}: {s['particles']['count']} particles, {s['statistics']['samples']} samples, "
              f"t = {s['time']:.3g} s; C/C0 = {d['concentration'][0]:.3g} at y+ = {yp[0]:.2f}, "
              f"{d['concentration'][1]:.3g} at {yp[1]:.2f}")
    axes[0].set(xlabel="y+", ylabel="C / C0", title="concentration")
    axes[1].set(xlabel="y+", ylabel="U_p+", title="mean stream-wise velocity")
    axes[2].set(xlabel="y+", ylabel="u_p'+", title="rms stream-wise velocity", xlim=(0, 150))
    axes[3].set(xlabel="y+", ylabel="mean |direction cosine|", title="orientation", ylim=(0, 1))
    axes[3].axhline(0.5, color="k", lw=0.6, ls=":")
    for a in axes:
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    modes = sorted({load(r)[1]["particles"]["coupling"] for r in args.runs
                    if os.path.exists(os.path.join(r, "particles.csv"))})
    fig.suptitle("Particles in the channel of Marchioli et al. 2008 (Re_tau = 150, "
                 + ", ".join(modes) + ")")
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print("wrote", args.output)


if __name__ == "__main__":
    main()
