#!/usr/bin/python3
"""Draws the steady shape (t = 0 in shapes.csv) of every cable of a results folder, in side
view (x-z) and plan view (x-y), depth downwards, as one PNG.

    /usr/bin/python3 scripts/plot_steady_shape.py RESULTS_DIR OUT.png [TITLE]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    results, out = sys.argv[1], sys.argv[2]
    title = sys.argv[3] if len(sys.argv) > 3 else results
    cables = {}
    with open(f"{results}/shapes.csv", newline="") as f:
        for row in csv.DictReader(f):
            if float(row["t [s]"]) != 0.0:
                continue
            c = cables.setdefault(row["cable"], ([], [], []))
            if int(row["mesh_node"]) < len(c[0]):
                continue  # a second snapshot at t = 0 (the steady state written twice)
            c[0].append(float(row["x [m]"]))
            c[1].append(float(row["y [m]"]))
            c[2].append(float(row["z [m]"]))
    fig, (side, plan) = plt.subplots(1, 2, figsize=(11, 4.5))
    for name, (x, y, z) in cables.items():
        side.plot(x, z, label=name)
        plan.plot(x, y, label=name)
        for ax, v in ((side, z), (plan, y)):
            ax.plot([x[0], x[-1]], [v[0], v[-1]], "k.", markersize=6)
    side.invert_yaxis()
    side.set_xlabel("x [m]")
    side.set_ylabel("depth z [m] (down)")
    side.set_title("side view")
    plan.set_xlabel("x [m]")
    plan.set_ylabel("y [m]")
    plan.set_title("plan view")
    plan.set_aspect("equal", adjustable="datalim")
    side.set_aspect("equal", adjustable="datalim")
    for ax in (side, plan):
        ax.grid(True, alpha=0.3)
    plan.legend(fontsize=8)
    fig.suptitle(f"{title}: steady shape")
    fig.tight_layout()
    fig.savefig(out, dpi=100)


if __name__ == "__main__":
    main()
