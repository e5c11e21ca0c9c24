#!/usr/bin/python3
"""Compares the heave of nodes between two runs of the same case at different time steps
(docs/performance.md, "Seismic spread": a bird's heave at dt 1 s against dt 0.25 s).

    scripts/compare_heave.py COARSE_DIR FINE_DIR [--nodes bird_6_0,bird_8_0,bird_0_0]
                             [--from 600] [--to 3600] [--depth 8] [--frequency W]

For each node, from COARSE_DIR/nodes/<id>.csv and FINE_DIR/nodes/<id>.csv, over the window
--from <= t <= --to (default: the spread's straight hour after the heave's 60 s ramp and the
first streamer waves have passed):
  amplitude  the heave at the excitation frequency w of the run (summary.json
             "wave_excitation_frequency [rad/s]": a schedule's heave, a wave path's encounter
             frequency; --frequency W gives it, e.g. the encounter frequency of a swell in the
             water, w + k V for a head sea): sqrt(a^2 + b^2) of the least-squares fit
             z = a cos wt + b sin wt + c + d t;
  excursion  max |z - depth|: how far the node leaves its commanded depth.
Prints both for both runs and the coarse run's relative difference from the fine one.
"""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np


def depth_history(run_dir, node, t_from, t_to):
    with open(os.path.join(run_dir, "nodes", node + ".csv"), newline="") as f:
        rows = [(float(r["t [s]"]), float(r["z [m]"])) for r in csv.DictReader(f)]
    return [(t, z) for t, z in rows if t_from <= t <= t_to]


def wave_amplitude(history, w):
    """Least squares z = a cos wt + b sin wt + c + d (t - tm): returns sqrt(a^2 + b^2)."""
    t, z = np.array(history).T
    basis = np.column_stack([np.cos(w * t), np.sin(w * t), np.ones_like(t), t - t.mean()])
    a, b, _, _ = np.linalg.lstsq(basis, z, rcond=None)[0]
    return math.hypot(a, b)


def excitation_frequency(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        return json.load(f).get("wave_excitation_frequency [rad/s]")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("coarse")
    p.add_argument("fine")
    p.add_argument("--nodes", default="bird_6_0,bird_8_0,bird_0_0")
    p.add_argument("--from", dest="t_from", type=float, default=600.0, help="start of the window [s]")
    p.add_argument("--to", dest="t_to", type=float, default=3600.0, help="end of the window [s]")
    p.add_argument("--depth", type=float, default=8.0, help="the commanded depth [m]")
    p.add_argument("--frequency", type=float, help="the excitation frequency [rad/s] (default: summary.json's)")
    a = p.parse_args()
    w = a.frequency if a.frequency else excitation_frequency(a.coarse)
    if w is None or (not a.frequency and w != excitation_frequency(a.fine)):
        print("compare_heave.py: the runs need the same wave excitation frequency in summary.json "
              "(a schedule with \"heave\", or a wave path), or --frequency", file=sys.stderr)
        return 2
    print(f"# excitation {w:.6g} rad/s, window {a.t_from:g}-{a.t_to:g} s")
    print(f"{'node':>12} {'measure':>10} {'coarse [m]':>12} {'fine [m]':>12} {'difference':>10}")
    worst = 0.0
    for node in a.nodes.split(","):
        hc, hf = (depth_history(d, node, a.t_from, a.t_to) for d in (a.coarse, a.fine))
        if len(hc) < 8 or len(hf) < 8:
            print(f"compare_heave.py: {node}: fewer than 8 levels in the window", file=sys.stderr)
            return 2
        for name, c, f in (("amplitude", wave_amplitude(hc, w), wave_amplitude(hf, w)),
                           ("excursion", max(abs(z - a.depth) for _, z in hc),
                            max(abs(z - a.depth) for _, z in hf))):
            rel = (c - f) / f if f else float("nan")
            if name == "amplitude":
                worst = max(worst, abs(rel))
            print(f"{node:>12} {name:>10} {c:12.5g} {f:12.5g} {100 * rel:+9.2f}%")
    print(f"# largest relative difference of the amplitudes: {100 * worst:.2f}%")
    return 0


if __name__ == "__main__":
    sys.exit(main())
