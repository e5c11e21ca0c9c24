#!/usr/bin/python3
"""Draws the figures of any cablenet results folder into RESULTS_DIR/figures/ (docs/outputs.md,
"Figures"); `cablenet plot RESULTS_DIR` runs it.

    /usr/bin/python3 scripts/plot_results.py RESULTS_DIR

shapes.png   every cable's steady (t = 0) and snapshot shapes, side view x-z and plan view x-y
plan.png     plan view x-y of the whole network at every snapshot, coloured by time (a spread
             through a line change), to scale
bodies.png   depth z and heave (z - mean z) of every non-prescribed node against time
tensions.png tension at both ends of every cable against time
newton.png   Newton iterations per time step

Beside each PNG a JSON sidecar (same name, .json) holds the data drawn:
{"title": ..., "series": {name: {"x": [...], "y": [...]}}}, so a test can compare them with
the CSVs. A steady-only folder (no time steps) draws only shapes.png; the time figures are not
written and figures/index.json says why. Exit 0 on success, 2 when RESULTS_DIR is not a
results folder.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SHAPE_COLUMNS = ("t [s]", "cable", "mesh_node", "x [m]", "y [m]", "z [m]")
# The node types whose motion is given, not computed (elements/prescribed): no body to plot.
PRESCRIBED_TYPES = {"ship", "anchor"}
# Legends of more series than this cannot be read (and cost more than the plot).
LEGEND_LIMIT = 24


class NotResults(Exception):
    """A file of the folder is missing or lacks a column the format promises (exit 2)."""


def read_csv(path, needed):
    """Columns of a CSV by header name, as floats where they parse (numbers are written with
    enough digits that float(text) is the value the sidecar must repeat)."""
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            rows = list(reader)
            header = reader.fieldnames or []
    except OSError as e:
        raise NotResults(f"{path}: cannot be read ({e.strerror})")
    missing = [c for c in needed if c not in header]
    if missing:
        raise NotResults(f"{path}: no column {', '.join(repr(c) for c in missing)} (docs/outputs.md)")
    columns = {c: [] for c in header}
    for row in rows:
        for key, text in row.items():
            try:
                value = float(text)
            except ValueError:
                value = text
            columns.setdefault(key, []).append(value)
    return columns


def prescribed_nodes(summary):
    """Ids of the ship and anchor nodes, read from the topology file the run recorded. When
    that file has moved, every node is drawn (a prescribed node's depth is still its data)."""
    try:
        with open(summary["input"]["file"]) as f:
            topology = json.load(f)
    except (OSError, ValueError, KeyError):
        return set()
    return {n["id"] for n in topology.get("nodes", []) if n.get("type") in PRESCRIBED_TYPES}


def save(fig, figures, name, title, series):
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(os.path.join(figures, name + ".png"), dpi=100)
    plt.close(fig)
    with open(os.path.join(figures, name + ".json"), "w") as f:
        json.dump({"title": title, "series": series}, f)


def legend(ax, entries):
    """A legend while it can be read; beyond LEGEND_LIMIT entries (a spread's hundreds of cables)
    a note instead."""
    if entries <= LEGEND_LIMIT:
        ax.legend(fontsize="small")
    else:
        ax.text(0.01, 0.99, f"{entries} series: no legend", transform=ax.transAxes, va="top", fontsize="small")


def read_snapshots(results):
    """[(cable, t, count)] in file order and {(cable, t, count): (x, y, z)} from shapes.csv."""
    shapes = read_csv(os.path.join(results, "shapes.csv"), SHAPE_COLUMNS)
    # One snapshot is a (time, cable) run of rows starting at mesh node 0; the steady state may
    # be written twice at t = 0 (steady, then the first step's snapshot), kept apart by index.
    snapshots = {}
    order = []
    current = None
    for i in range(len(shapes["cable"])):
        t, cable = shapes["t [s]"][i], shapes["cable"][i]
        if int(shapes["mesh_node"][i]) == 0:
            current = (cable, t, sum(1 for k in order if k[:2] == (cable, t)))
            order.append(current)
            snapshots[current] = ([], [], [])
        for column, axis in zip(("x [m]", "y [m]", "z [m]"), snapshots[current]):
            axis.append(shapes[column][i])
    return order, snapshots


def plot_shapes(figures, title, order, snapshots):
    fig, (side, plan) = plt.subplots(1, 2, figsize=(12, 5))
    series = {}
    colours = {}
    for cable, t, count in order:
        x, y, z = snapshots[(cable, t, count)]
        name = f"{cable} t={t:g}s" + (f" #{count + 1}" if count else "")
        steady = t == 0.0 and count == 0
        colour = colours.setdefault(cable, f"C{len(colours) % 10}")
        style = dict(color=colour, linewidth=2.0 if steady else 0.8, alpha=1.0 if steady else 0.5)
        side.plot(x, z, label=cable + " (steady)" if steady else None, **style)
        plan.plot(x, y, **style)
        series[name] = {"x": x, "y": y, "z": z}
    side.invert_yaxis()
    side.set_xlabel("x [m]")
    side.set_ylabel("depth z [m] (down)")
    side.set_title("side view (thick: steady, thin: snapshots)")
    plan.set_xlabel("x [m]")
    plan.set_ylabel("y [m]")
    plan.set_title("plan view")
    legend(side, len(colours))
    save(fig, figures, "shapes", title, series)


def plot_plan(figures, title, order, snapshots):
    """Every snapshot of the whole network in plan view, one colour per time, to scale."""
    times = sorted({t for _, t, _ in order})
    colour = plt.get_cmap("viridis")
    fig, ax = plt.subplots(figsize=(10, 8))
    series = {}
    for cable, t, count in order:
        x, y, _ = snapshots[(cable, t, count)]
        steady = t == 0.0 and count == 0
        shade = colour(times.index(t) / max(1, len(times) - 1))
        ax.plot(x, y, color="black" if steady else shade, linewidth=1.2 if steady else 0.6)
        series[f"{cable} t={t:g}s" + (f" #{count + 1}" if count else "")] = {"x": x, "y": y}
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"plan view, {len(times)} snapshots (black: steady; colour: time)")
    if len(times) > 1:
        bar = plt.cm.ScalarMappable(cmap=colour, norm=plt.Normalize(times[0], times[-1]))
        fig.colorbar(bar, ax=ax, label="t [s]")
    save(fig, figures, "plan", title, series)


def plot_bodies(results, figures, title, bodies):
    fig, (depth, heave) = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
    series = {}
    for node in bodies:
        columns = read_csv(os.path.join(results, "nodes", node + ".csv"), ("t [s]", "z [m]"))
        t, z = columns["t [s]"], columns["z [m]"]
        mean = sum(z) / len(z)
        depth.plot(t, z, label=node)
        heave.plot(t, [v - mean for v in z], label=node)
        series[node + " depth"] = {"x": t, "y": z}
        series[node + " heave"] = {"x": t, "y": [v - mean for v in z]}
    depth.invert_yaxis()
    depth.set_ylabel("depth z [m] (down)")
    heave.set_ylabel("heave z - mean z [m]")
    heave.set_xlabel("t [s]")
    if bodies:
        legend(depth, len(bodies))
    else:
        depth.set_title("no computed (non-prescribed) node")
    save(fig, figures, "bodies", title, series)


def plot_tensions(results, figures, title, cables):
    fig, ax = plt.subplots(figsize=(10, 5))
    series = {}
    for cable in cables:
        columns = read_csv(
            os.path.join(results, "cables", cable + ".csv"), ("t [s]", "tension_start [N]", "tension_end [N]")
        )
        for end in ("start", "end"):
            y = columns[f"tension_{end} [N]"]
            ax.plot(columns["t [s]"], y, label=f"{cable} {end}")
            series[f"{cable} {end}"] = {"x": columns["t [s]"], "y": y}
    ax.set_xlabel("t [s]")
    ax.set_ylabel("tension [N]")
    legend(ax, 2 * len(cables))
    save(fig, figures, "tensions", title, series)


def plot_newton(solver, figures, title):
    fig, ax = plt.subplots(figsize=(10, 4))
    t, n = solver["t [s]"], solver["newton_iterations"]
    ax.step(t, n, where="post")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("Newton iterations per step [-]")
    save(fig, figures, "newton", title, {"newton_iterations": {"x": t, "y": n}})


def main():
    if len(sys.argv) != 2:
        print("usage: plot_results.py RESULTS_DIR", file=sys.stderr)
        return 1
    results = sys.argv[1]
    summary_path = os.path.join(results, "summary.json")
    try:
        with open(summary_path) as f:
            summary = json.load(f)
        title = summary["input"]["name"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        print(f"{results}: not a cablenet results folder ({summary_path}: {e})", file=sys.stderr)
        return 2
    figures = os.path.join(results, "figures")
    os.makedirs(figures, exist_ok=True)
    try:
        drawn, skipped = draw(results, figures, title, summary)
    except NotResults as e:
        print(f"{results}: not a complete cablenet results folder: {e}", file=sys.stderr)
        return 2
    with open(os.path.join(figures, "index.json"), "w") as f:
        json.dump({"title": title, "drawn": drawn, "skipped": skipped}, f, indent=2)
    print(f"{figures}: " + ", ".join(drawn))
    return 0


def draw(results, figures, title, summary):
    """Every figure the folder has data for: the names drawn, and the skipped ones with why."""
    order, snapshots = read_snapshots(results)
    plot_shapes(figures, title, order, snapshots)
    plot_plan(figures, title, order, snapshots)
    drawn, skipped = ["shapes.png", "plan.png"], {}
    solver = read_csv(os.path.join(results, "solver.csv"), ("t [s]", "newton_iterations"))
    time_figures = ("bodies.png", "tensions.png", "newton.png")
    if not solver.get("t [s]"):
        for name in time_figures:
            skipped[name] = "steady-only results: no time steps in solver.csv"
            for ext in (".png", ".json"):  # an earlier run's figure would mislead
                stale = os.path.join(figures, name[:-4] + ext)
                if os.path.exists(stale):
                    os.remove(stale)
    else:
        prescribed = prescribed_nodes(summary)
        bodies = sorted(n for n in summary.get("nodes", {}) if n not in prescribed)
        plot_bodies(results, figures, title, bodies)
        plot_tensions(results, figures, title, sorted(summary.get("cables", {})))
        plot_newton(solver, figures, title)
        drawn += list(time_figures)
    return drawn, skipped


if __name__ == "__main__":
    sys.exit(main())
