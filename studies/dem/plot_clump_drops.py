#!/usr/bin/env python3
"""The 100 drops of a multi-sphere spheroid on a plane (tests/dem/test_clump_impacts.cpp).

Usage:
  SHAPEFLOW_CLUMP_DROPS_CSV=build/clump_drops.csv build/bin/test_dem_regression \\
      --gtest_filter='ClumpImpacts.*'
  plot_clump_drops.py build/clump_drops.csv OUT.png
"""
import csv
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = list(csv.DictReader(open(sys.argv[1])))
tilt = np.array([float(r["tilt_deg"]) for r in rows])
e = np.array([float(r["restitution"]) for r in rows])
spin = np.array([float(r["spin"]) for r in rows])
energy = np.array([float(r["energy_ratio"]) for r in rows])

fig, axes = plt.subplots(1, 3, figsize=(12, 3.8), constrained_layout=True)
axes[0].hist(e, bins=15, color="tab:blue", edgecolor="k")
axes[0].axvline(0.8, color="k", ls="--", label="sub-sphere input e = 0.8")
axes[0].set_xlabel("centre-of-mass restitution v_out / v_in")
axes[0].set_ylabel("drops")
axes[0].legend(fontsize="small")
sc = axes[1].scatter(tilt, e, c=spin, cmap="viridis", s=18)
fig.colorbar(sc, ax=axes[1], label="rebound spin omega d_eq / (2 v_in)")
axes[1].set_xlabel("axis tilt from vertical at impact [deg]")
axes[1].set_ylabel("restitution")
axes[2].scatter(tilt, energy, s=18, color="tab:red")
axes[2].axhline(1.0, color="k", ls="--", label="no energy gain")
axes[2].set_xlabel("axis tilt from vertical at impact [deg]")
axes[2].set_ylabel("(kinetic + rotational) after / before")
axes[2].set_ylim(0, 1.05)
axes[2].legend(fontsize="small")
fig.suptitle(f"{len(rows)} drops of a spheroid AR 2.5 (8 spheres) at 0.5 m/s: e mean {e.mean():.3f}, "
             f"min {e.min():.3f}, max {e.max():.3f}; largest energy ratio {energy.max():.3f}")
fig.savefig(sys.argv[2], dpi=120)
print(f"restitution mean {e.mean():.3f} sd {e.std():.3f} min {e.min():.3f} max {e.max():.3f}; "
      f"spin mean {spin.mean():.3f} max {spin.max():.3f}; energy ratio max {energy.max():.3f}")
print(f"wrote {sys.argv[2]}")
