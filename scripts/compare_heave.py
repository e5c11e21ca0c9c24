#!/usr/bin/python3
"""Compares the heave of nodes between two runs of the same case at different time steps
(docs/performance.md, "Seismic spread": a bird's heave at dt 1 s against dt 0.25 s).

    scripts/compare_heave.py COARSE_DIR FINE_DIR [--nodes bird_0_10,bird_11_10] [--from 3600]
                             [--depth 8]

For each node, from COARSE_DIR/nodes/<id>.csv and FINE_DIR/nodes/<id>.csv:
  excursion  max |z - depth| over t >= --from (the line change starts at 3600 s in
             topologies/seismic_spread.json): how far the bird leaves its commanded depth;
  amplitude  the summary's nodes.<id>."heave_amplitude [m]" (half the peak-to-peak of z over the
             whole run after a linear trend is removed, docs/outputs.md).
Prints both for both runs and the coarse run's relative difference from the fine one.
"""
import argparse
import csv
import json
import os
import sys


def excursion(run_dir, node, t_from, depth):
    path = os.path.join(run_dir, "nodes", node + ".csv")
    worst, when = 0.0, float("nan")
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            t = float(row["t [s]"])
            if t < t_from:
                continue
            dev = abs(float(row["z [m]"]) - depth)
            if dev > worst:
                worst, when = dev, t
    return worst, when


def amplitude(run_dir, node):
    with open(os.path.join(run_dir, "summary.json")) as f:
        return json.load(f)["nodes"][node]["heave_amplitude [m]"]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("coarse")
    p.add_argument("fine")
    p.add_argument("--nodes", default="bird_0_10,bird_11_10")
    p.add_argument("--from", dest="t_from", type=float, default=3600.0, help="start of the window [s]")
    p.add_argument("--depth", type=float, default=8.0, help="the commanded depth [m]")
    a = p.parse_args()
    print(f"{'node':>12} {'measure':>10} {'coarse [m]':>12} {'fine [m]':>12} {'difference':>10}")
    worst = 0.0
    for node in a.nodes.split(","):
        (ec, tc), (ef, tf) = excursion(a.coarse, node, a.t_from, a.depth), excursion(a.fine, node, a.t_from, a.depth)
        for name, c, f in (("excursion", ec, ef), ("amplitude", amplitude(a.coarse, node), amplitude(a.fine, node))):
            rel = (c - f) / f if f else float("nan")
            worst = max(worst, abs(rel))
            print(f"{node:>12} {name:>10} {c:12.5g} {f:12.5g} {100 * rel:+9.2f}%")
        print(f"{'':>12} {'at t [s]':>10} {tc:12.1f} {tf:12.1f}")
    print(f"# largest relative difference: {100 * worst:.2f}%")
    return 0


if __name__ == "__main__":
    sys.exit(main())
