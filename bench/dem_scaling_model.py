#!/usr/bin/env python3
"""The DEM's parallel efficiency at scale, from the costs bench/dem_scaling.sh measured here.

Reads build/bench/dem_scaling/{strong-1,strong-2x,weak-1,weak-2}/summary.json and derives
  c_p  seconds per particle-step on one rank (settled bed: every particle in contact; and the
       dilute, settling lattice),
  c_g  seconds per ghost-step: the 2-rank step time less half the 1-rank work and the time in
       messages, over the ghosts per rank,
  t_x  seconds per step in messages on this machine's shared memory, and its bytes per ghost.
For a cluster the messages are modelled as 6 staged exchanges per step of latency alpha and
bandwidth beta, plus the rebuild vote (an allreduce, alpha log2 P); alpha = 2 us and beta =
10 GB/s (an InfiniBand HDR-class network) are assumptions, not measurements.

A rank holding n particles in a cube of side s has ghosts in a shell a halo h thick:
  g = n ((1 + 2h/s)^3 - 1),  s = (n / number_density)^(1/3),
  T = n c_p + g c_g + 6 (alpha + g bytes_per_ghost / 6 / beta) + alpha log2 P,
  efficiency = n c_p / T.
Usage: bench/dem_scaling_model.py [BUILD_DIR]
"""
import json
import math
import sys
from pathlib import Path

build = Path(sys.argv[1] if len(sys.argv) > 1 else "build")
work = build / "bench" / "dem_scaling"


def summary(name):
    return json.load(open(work / name / "summary.json"))


def costs(one, two):
    s1, s2 = summary(one), summary(two)
    steps = s1["steps"]
    n1 = s1["particles"]
    c_p = s1["load_balance"]["step_time"][0] / (steps * n1)
    b = s2["load_balance"]
    step2 = max(b["step_time"]) / steps
    comm = sum(b["communication_time"]) / len(b["communication_time"]) / steps
    ghosts = sum(b["ghosts"]) / len(b["ghosts"])
    local = sum(b["particles"]) / len(b["particles"])
    c_g = max(step2 - local * c_p - comm, 0.0) / ghosts
    bytes_per_ghost = sum(b["bytes_sent"]) / len(b["bytes_sent"]) / steps / ghosts
    return c_p, c_g, comm, bytes_per_ghost


d = 4e-3  # sphere diameter of the benchmark
density = 0.6 * 6 / (math.pi * d**3)  # particles per m^3 at a packing of 0.6
halo = d + 0.25 * d / 2  # twice the radius plus the default skin (a quarter of the radius)
alpha, beta = 2e-6, 10e9

print(f"{'case':10s} {'c_p [s]':>10s} {'c_g [s]':>10s} {'c_g/c_p':>8s} "
      f"{'messages here [s/step]':>23s} {'bytes/ghost':>11s}")
measured = {}
for label, one, two in (("settled", "strong-1", "strong-2x"), ("dilute", "weak-1", "weak-2")):
    c_p, c_g, comm, bpg = costs(one, two)
    measured[label] = (c_p, c_g, bpg)
    print(f"{label:10s} {c_p:10.3g} {c_g:10.3g} {c_g / c_p:8.2f} {comm:23.3g} {bpg:11.0f}")

print(f"\nexpected efficiency (alpha = {alpha * 1e6:.0f} us, beta = {beta / 1e9:.0f} GB/s):")
print(f"{'case':10s} {'particles':>10s} {'ranks':>6s} {'per rank':>9s} {'ghosts':>8s} "
      f"{'compute':>10s} {'ghosts':>8s} {'messages':>9s} {'efficiency':>10s}")
for label, (c_p, c_g, bpg) in measured.items():
    for total in (1e7, 1e8):
        for ranks in (64, 1024):
            n = total / ranks
            side = (n / density) ** (1 / 3)
            g = n * ((1 + 2 * halo / side) ** 3 - 1)
            compute = n * c_p
            ghost_time = g * c_g
            messages = 6 * alpha + g * bpg / beta + alpha * math.log2(ranks)
            efficiency = compute / (compute + ghost_time + messages)
            print(f"{label:10s} {total:10.0e} {ranks:6d} {n:9.0f} {g:8.0f} {compute:10.3g} "
                  f"{ghost_time / compute:8.1%} {messages / compute:9.1%} {efficiency:10.2f}")
