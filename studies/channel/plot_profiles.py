#!/usr/bin/env python3
"""Mean velocity and rms fluctuations of `shapeflow channel` runs against Moser, Kim & Mansour
(1999) at Re_tau = 180, in wall units: U+ against y+ (log axis) and u'+, v'+, w'+, -u'v'+.

    python3 studies/channel/plot_profiles.py RUN_DIR [RUN_DIR ...] [-o channel_profiles.png]

Prints the comparison the issue asks for: the largest relative difference of U+ (from y+ = 1 to
the centre, on MKM's points) and the peak of u'+ against MKM's 2.66 at y+ = 15.
"""
import argparse
import json
import os

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
MKM = os.path.join(HERE, "reference", "mkm-chan180")  # verbatim copies, see SOURCES.md there


def mkm(name):
    return np.loadtxt(os.path.join(MKM, name), comments="#")


def read_profiles(run):
    data = np.genfromtxt(os.path.join(run, "profiles.csv"), delimiter=",", names=True)
    half = data["y"] <= 0.5 * (data["y"][0] + data["y"][-1]) + 1e-12
    # Fold the upper half onto the lower: the same y+ from the other wall.
    order = np.argsort(data["y_plus"])
    return data, half, order


def compare(run):
    data, _, _ = read_profiles(run)
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    means = mkm("chan180.means")
    yp, up = means[:, 1], means[:, 2]
    # Our profile, both halves averaged at equal y+, interpolated at MKM's points.
    n = len(data)
    lower = data[: n // 2]
    upper = data[n - 1 : n - 1 - n // 2 : -1]
    y_plus = 0.5 * (lower["y_plus"] + upper["y_plus"])
    u_plus = 0.5 * (lower["u_plus"] + upper["u_plus"])
    u_rms = 0.5 * (lower["u_rms_plus"] + upper["u_rms_plus"])
    inside = (yp >= 1) & (yp <= y_plus[-1])
    ours = np.interp(yp[inside], y_plus, u_plus)
    worst = np.max(np.abs(ours / up[inside] - 1))
    where = yp[inside][np.argmax(np.abs(ours / up[inside] - 1))]
    peak = np.argmax(u_rms)
    print(f"{run}: Re_tau {summary['Re_tau']:.1f}, {summary['statistics']['samples']} samples; "
          f"U+ within {100 * worst:.1f}% of MKM (worst at y+ = {where:.1f}); centre U+ "
          f"{u_plus[-1]:.2f} (MKM 18.30); u'+ peak {u_rms[peak]:.2f} at y+ = {y_plus[peak]:.1f} "
          f"(MKM 2.66 at 15, {100 * (u_rms[peak] / 2.66 - 1):+.1f}%)")
    return y_plus, u_plus, lower, upper


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("-o", "--output", default="channel_profiles.png")
    args = parser.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    means, stress = mkm("chan180.means"), mkm("chan180.reystress")
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    a.semilogx(means[1:, 1], means[1:, 2], "k-", lw=2, label="MKM 1999 DNS")
    y = np.logspace(-0.3, 2.3, 50)
    a.semilogx(y[y < 12], y[y < 12], "k:", lw=0.8)
    a.semilogx(y[y > 20], np.log(y[y > 20]) / 0.41 + 5.2, "k--", lw=0.8, label="log law")
    b.plot(stress[:, 1], np.sqrt(stress[:, 2]), "k-", lw=2, label="MKM u'+")
    b.plot(stress[:, 1], np.sqrt(stress[:, 3]), "k--", lw=1.5, label="v'+")
    b.plot(stress[:, 1], np.sqrt(stress[:, 4]), "k-.", lw=1.5, label="w'+")
    b.plot(stress[:, 1], -stress[:, 5], "k:", lw=1.5, label="-u'v'+")
    for k, run in enumerate(args.runs):
        y_plus, u_plus, lower, upper = compare(run)
        colour = f"C{k}"
        name = os.path.basename(os.path.normpath(run))
        a.semilogx(y_plus, u_plus, "o", ms=3.5, color=colour, label=name)
        for col, mark in (("u_rms_plus", "o"), ("v_rms_plus", "s"), ("w_rms_plus", "^"),
                          ("uv_plus", "x")):
            sign = -1 if col == "uv_plus" else 1  # the shear stress changes sign at the centre
            b.plot(0.5 * (lower["y_plus"] + upper["y_plus"]), 0.5 * (lower[col] + sign * upper[col]),
                   mark, ms=3.5, color=colour, label=name if col == "u_rms_plus" else None)
    a.set(xlabel="y+", ylabel="U+", xlim=(0.5, 200), ylim=(0, 22))
    b.set(xlabel="y+", ylabel="rms+", xlim=(0, 180), ylim=(0, 3.2))
    a.legend(fontsize=8)
    b.legend(fontsize=8)
    a.grid(alpha=0.3)
    b.grid(alpha=0.3)
    fig.suptitle("Channel at Re_tau = 180: shapeflow against Moser, Kim & Mansour (1999)")
    fig.tight_layout()
    fig.savefig(args.output, dpi=130)
    print("wrote", args.output)


if __name__ == "__main__":
    main()
