#!/usr/bin/python3
"""Cost per time step against unknowns (log-log) from `cablenet bench --json FILE`.

usage: scripts/plot_bench.py BENCH.json [-o docs/figures/cost_per_step.png]
                             [--callgrind CALLGRIND.json]

Draws the single tow's CPU and wall time per step against the number of unknowns, with the
least-squares slope over the sizes the bench fitted (its "slope" record: segments_from..to)
in the legend, and the paper wave cases (outputs on) as separate markers. With --callgrind
(the JSON written by scripts/callgrind_slope.sh) the instruction counts per step go on a
second axis with their own slope. Needs only Debian's python3-matplotlib.
"""
import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def fit(xs, ys):
    """Slope and intercept of log(y) = a + b log(x) by least squares."""
    lx = [math.log(x) for x in xs]
    ly = [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    sxx = sum((a - mx) ** 2 for a in lx)
    sxy = sum((a - mx) * (b - my) for a, b in zip(lx, ly))
    slope = sxy / sxx if sxx > 0 else float("nan")
    return slope, my - slope * mx


def fitted_line(ax, xs, ys, style, label, color):
    slope, icpt = fit(xs, ys)
    lo, hi = min(xs), max(xs)
    ax.plot([lo, hi], [math.exp(icpt) * lo ** slope, math.exp(icpt) * hi ** slope], style, color=color,
            label=f"{label}: slope {slope:.2f}")
    return slope


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("bench_json")
    p.add_argument("-o", "--output", default=None, help="PNG to write (default docs/figures/cost_per_step.png)")
    p.add_argument("--callgrind", default=None, help="JSON from scripts/callgrind_slope.sh")
    a = p.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = a.output or os.path.join(root, "docs", "figures", "cost_per_step.png")

    with open(a.bench_json) as f:
        bench = json.load(f)
    single = [c for c in bench.get("single", {}).get("cases", []) if "error" not in c]
    if len(single) < 2:
        sys.exit("plot_bench.py: the file has fewer than two single-tow cases (run cablenet bench --json)")
    slope_rec = bench["single"].get("slope", {})
    lo = slope_rec.get("segments_from", min(c["segments"] for c in single))
    hi = slope_rec.get("segments_to", max(c["segments"] for c in single))
    fitted = [c for c in single if lo <= c["segments"] <= hi]

    fig, ax = plt.subplots(figsize=(7.0, 4.8))
    n = [c["unknowns"] for c in single]
    ax.loglog(n, [c["cpu_us_per_step"] for c in single], "o", color="C0", label="single tow, CPU time")
    ax.loglog(n, [c["us_per_step"] for c in single], "s", mfc="none", color="C1", label="single tow, wall time")
    fn = [c["unknowns"] for c in fitted]
    fitted_line(ax, fn, [c["cpu_us_per_step"] for c in fitted], "-", f"CPU fit {lo}..{hi} segments", "C0")
    fitted_line(ax, fn, [c["us_per_step"] for c in fitted], "--", f"wall fit {lo}..{hi} segments", "C1")
    def paper_cost(c):
        """CPU time per step of the paper case with its output: the instrumented replica's
        steps + output when there, else the whole `cablenet run` (load and steady start too)."""
        if "stepping_cpu_seconds" in c and c.get("steps"):
            return 1e6 * (c["stepping_cpu_seconds"] + c["output"]["cpu_seconds"]) / c["steps"]
        run = c.get("as_run", {})
        return 1e6 * run["cpu_seconds"] / run["steps"] if run.get("steps") else None

    paper = [(c["unknowns"], paper_cost(c)) for c in bench.get("paper", {}).get("cases", []) if "error" not in c]
    paper = [p for p in paper if p[1]]
    if paper:
        ax.loglog([p[0] for p in paper], [p[1] for p in paper], "^", color="C2",
                  label="two-part tow, steps + output, CPU time")
    ref = fn[0], fitted[0]["cpu_us_per_step"]
    ax.loglog([ref[0], fn[-1]], [ref[1], ref[1] * fn[-1] / ref[0]], ":", color="grey", label="slope 1 (linear)")
    ax.set_xlabel("unknowns")
    ax.set_ylabel("cost per time step [us]")
    ax.grid(True, which="both", alpha=0.3)
    handles, labels = ax.get_legend_handles_labels()

    if a.callgrind:
        with open(a.callgrind) as f:
            cg = [c for c in json.load(f)["cases"]]
        ax2 = ax.twinx()
        ax2.set_yscale("log")
        cn = [c["unknowns"] for c in cg]
        ci = [c["instructions_per_step"] for c in cg]
        ax2.loglog(cn, ci, "D", color="C3", mfc="none", label="callgrind instructions (right axis)")
        fitted_line(ax2, cn, ci, "-.", "instructions fit", "C3")
        ax2.set_ylabel("instructions per time step")
        # Same decades per inch on both axes, so that equal slopes look equal: scale the
        # right axis by the instructions per CPU microsecond at the largest common size.
        cpu_at = {c["unknowns"]: c["cpu_us_per_step"] for c in single}
        common = [c for c in cg if c["unknowns"] in cpu_at]
        k = (common[-1]["instructions_per_step"] / cpu_at[common[-1]["unknowns"]] if common
             else ci[-1] / single[-1]["cpu_us_per_step"])
        y0, y1 = ax.get_ylim()
        y0, y1 = min(y0, 0.7 * min(ci) / k), max(y1, 1.4 * max(ci) / k)
        ax.set_ylim(y0, y1)
        ax2.set_ylim(y0 * k, y1 * k)
        h2, l2 = ax2.get_legend_handles_labels()
        handles, labels = handles + h2, labels + l2

    m = bench.get("machine", {})
    ax.set_title(f"cablenet: cost per step, {m.get('cpu', '?')}, {m.get('cores', '?')} cores", fontsize=10)
    ax.legend(handles, labels, fontsize=8, loc="upper left")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
