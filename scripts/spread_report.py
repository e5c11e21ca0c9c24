#!/usr/bin/python3
"""Reports a seismic spread's width and its streamers' positions over a run (docs/seismic-spread.md):
every EVERY seconds, the width between the outer heads and between the outer tail buoys (in plan
view) and each streamer's head and tail position, from the results folder's nodes/*.csv.

    /usr/bin/python3 scripts/spread_report.py RESULTS_DIR [EVERY]    (EVERY default 600 s)

The streamers are found by their nodes' ids, head_<i> and tail_buoy_<i> (scripts/make_seismic_spread.py).
"""
import csv
import math
import os
import re
import sys


def track(results, node):
    with open(os.path.join(results, "nodes", node + ".csv"), newline="") as f:
        return {float(r["t [s]"]): (float(r["x [m]"]), float(r["y [m]"])) for r in csv.DictReader(f)}


def main():
    if len(sys.argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 1
    results, every = sys.argv[1], float(sys.argv[2]) if len(sys.argv) == 3 else 600.0
    try:
        ids = sorted(int(m.group(1)) for f in os.listdir(os.path.join(results, "nodes"))
                     if (m := re.fullmatch(r"head_(\d+)\.csv", f)))
    except OSError as e:
        print(f"{results}: not a results folder ({e})", file=sys.stderr)
        return 2
    if not ids:
        print(f"{results}: no head_<i> nodes: not a spread", file=sys.stderr)
        return 2
    heads = [track(results, f"head_{i}") for i in ids]
    tails = [track(results, f"tail_buoy_{i}") for i in ids]
    print("t [s],head width [m],tail width [m]," +
          ",".join(f"head_{i} x [m],head_{i} y [m],tail_{i} x [m],tail_{i} y [m]" for i in ids))
    next_t = 0.0
    for t in sorted(heads[0]):
        if t + 1e-9 < next_t:
            continue
        next_t = t + every
        hw = math.dist(heads[0][t], heads[-1][t])
        tw = math.dist(tails[0][t], tails[-1][t])
        cells = [f"{t:g}", f"{hw:.1f}", f"{tw:.1f}"]
        for h, tl in zip(heads, tails):
            cells += [f"{h[t][0]:.1f}", f"{h[t][1]:.1f}", f"{tl[t][0]:.1f}", f"{tl[t][1]:.1f}"]
        print(",".join(cells))
    return 0


if __name__ == "__main__":
    sys.exit(main())
