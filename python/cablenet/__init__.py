"""cablenet from Python: load a topology, change it, run it, read its results (docs/python.md).

    import cablenet
    tow = cablenet.load("topologies/two_part_tow.json")
    tow.set("/nodes/ship/motion/speed", 4.0)       # the paths of `cablenet run --set`
    sim = tow.simulation(duration=60)
    sim.run()                                       # Ctrl-C stops it between steps
    vehicle = sim.node_history("vehicle")           # numpy array, fields t, x, y, z, ...
    print(sim.summary()["nodes"]["vehicle"]["heave_amplitude [m]"])

The computing is the library's own (the loader, the simulation, the run driver, the results
writer): a simulation writes the results folder `cablenet run` writes, into a temporary folder
removed with it unless `out` names one.
"""

import csv
import json
import os

import numpy as np

from cablenet import _cablenet
from cablenet._cablenet import __version__, commit
from cablenet.errors import Error, InputError, OutputError, SolverError

__all__ = ["load", "from_dict", "run_study", "Topology", "Simulation",
           "Error", "InputError", "SolverError", "OutputError", "__version__", "commit"]


def _override_pairs(overrides):
    """A dict {path: value} or a list of (path, value) as (path, JSON text) pairs, in order."""
    items = overrides.items() if isinstance(overrides, dict) else (overrides or [])
    return [(path, json.dumps(value)) for path, value in items]


def _plugin_paths(plugins):
    """A list of plug-in library paths (str or os.PathLike) as strings."""
    if plugins is None:
        return []
    if isinstance(plugins, (str, bytes, os.PathLike)):
        raise TypeError("plugins: expected a list of paths of plug-in libraries, got one path; "
                        "write plugins=[%r]" % (plugins,))
    return [os.fspath(p) for p in plugins]


def _plugin_words(paths):
    """The recorded command line's --plugin options."""
    return ["--plugin " + p for p in paths]


def load(path, overrides=None, plugins=None):
    """Reads and checks the topology file `path` (docs/topology-format.md).

    overrides: {path: value} (or a list of pairs) changed before it is checked, as
    `--set PATH=VALUE` does. plugins: paths of plug-in libraries whose element types it may
    use, loaded first as `--plugin LIB.so` loads them (docs/extending.md). Raises InputError
    listing every problem, or naming the plug-in that cannot be loaded."""
    return Topology(_cablenet.Topology.from_file(os.fspath(path), _override_pairs(overrides),
                                                 _plugin_paths(plugins)))


def from_dict(data, label="<dict>", base_dir=".", overrides=None, plugins=None):
    """A topology from a dict holding what a topology file holds.

    label names it in messages (InputError.file); base_dir resolves the data files it names
    (a time series); overrides and plugins as for load(). Raises InputError listing every
    problem."""
    text = json.dumps(data)
    return Topology(_cablenet.Topology.from_text(text, label, os.fspath(base_dir), _override_pairs(overrides),
                                                 _plugin_paths(plugins)))


def _forwarded(name, doc, convert=lambda value: value):
    """A read-only property: the handle's attribute `name`."""
    return property(lambda self: convert(getattr(self._h, name)), doc=doc)


class Topology:
    """A checked topology and the changes made to it. Build simulations from it."""

    def __init__(self, handle):
        self._h = handle

    file = _forwarded("file", "The file's path, or a dict's label.")
    name = _forwarded("name", "The topology's name.")
    node_ids = _forwarded("node_ids", "The node ids, in the file's order.", list)
    cable_ids = _forwarded("cable_ids", "The cable ids, in the file's order.", list)
    plugins = _forwarded("plugins", "The plug-in libraries given as plugins= (their canonical paths), "
                                    "whose types every simulation of it is built with.", list)

    @property
    def overrides(self):
        """The changes made to the file, [(path, value), ...] in order."""
        return [(path, json.loads(text)) for path, text in self._h.overrides]

    def get(self, path):
        """The value at a --set path ("/nodes/ship/motion/speed", "/cables/primary/length")."""
        return json.loads(self._h.get(path))

    def set(self, path, value):
        """Changes the value at a --set path and checks the topology again; on InputError the
        topology stays as it was. Returns self."""
        self._h.set(path, json.dumps(value))
        return self

    __getitem__ = get
    __setitem__ = set

    def to_dict(self):
        """The topology with its changes applied."""
        return json.loads(self._h.source)

    def simulation(self, out=None, duration=None, dt=None, alpha=None, steady_only=False):
        """A new simulation of this topology (its own model, built from the topology as it is now).

        out: its results folder (None: a temporary one, removed with the simulation);
        duration, dt [s], alpha: as `cablenet run --duration --dt --alpha`;
        steady_only: as `cablenet steady` (the run ends at the steady state)."""
        settings = {k: v for k, v in (("duration", duration), ("dt", dt), ("alpha", alpha)) if v is not None}
        words = ["cablenet (python)", "steady" if steady_only else "run", self.file]
        words += _plugin_words(self._h.plugins)
        words += ["--set %s=%s" % (p, t) for p, t in self._h.overrides]
        words += ["--%s %r" % (k, v) for k, v in settings.items()]
        if out is not None:
            words.append("--out " + os.fspath(out))
        handle = _cablenet.Simulation(self._h, json.dumps(settings), "" if out is None else os.fspath(out),
                                      steady_only, " ".join(words))
        return Simulation(handle)


def _structured(columns, values, integer=()):
    """A 2-D float64 table as a 1-D numpy array with one named field per column."""
    out = np.empty(len(values), dtype=[(c, np.int64 if c in integer else np.float64) for c in columns])
    for i, c in enumerate(columns):
        out[c] = values[:, i]
    return out


class Simulation:
    """One run of a topology: steady state, then time steps, into a results folder.

    Histories are kept in memory from the steady state (t = 0) on, one sample per step."""

    def __init__(self, handle):
        self._h = handle

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        """Releases the results folder (a temporary one is removed); the simulation is unusable after."""
        self._h = _Closed()

    def solve_steady(self):
        """Solves and records the steady state (once; step() and run() do it when needed).
        Returns {"pseudo_steps", "newton_iterations", "scaled_residual"}."""
        return self._h.solve_steady()

    def step(self, n=1):
        """Takes n more time steps (fewer at the end of the run). Returns the time reached [s]."""
        self._h.run_until(self._h.next_step + n)
        return self.time

    def run(self, duration=None):
        """Steps for `duration` seconds of simulated time (to the first step that reaches it),
        or to the end of the run (None). Returns the time reached [s].

        Ctrl-C (any Python signal handler that raises) stops it between two steps: the results
        up to the last step stay readable, the run ends as an interrupted `cablenet run` does
        (summary "completed": false, a checkpoint), and the exception is raised. A solver
        failure raises SolverError, the results up to the last step kept."""
        last = self._h.total_steps if duration is None else self._h.step_reaching(self.time + duration)
        self._h.run_until(last)
        return self.time

    time = _forwarded("time", "The simulated time reached [s].")
    steps = _forwarded("next_step", "Time steps taken.")
    total_steps = _forwarded("total_steps", "Time steps of the whole run (duration / dt).")
    end_reason = _forwarded("end_reason", '"completed", "interrupted by signal N", or the failure\'s message '
                                          '("" while running).')
    directory = _forwarded("directory", "The results folder.")
    node_ids = _forwarded("node_ids", "The topology's node ids.", list)
    cable_ids = _forwarded("cable_ids", "The topology's cable ids.", list)

    @property
    def done(self):
        """True once the run completed, was stopped or failed (nothing more can be stepped)."""
        return not self._h.open

    def node_history(self, node):
        """The node's history: fields t, x, y, z, vx, vy, vz and the body's own states (a
        vehicle: u, v, w, p, q, r, roll, pitch, yaw), the columns of nodes/<id>.csv in their
        units, one row per step from t = 0."""
        return _structured(*self._h.node_history(node))

    def cable_tensions(self, cable):
        """The tension at both ends: fields t, tension_start, tension_end [N], one row per step."""
        return _structured(*self._h.cable_history(cable))

    def shape(self, cable):
        """The cable's shape now: fields mesh_node, s (unstretched arclength), x, y, z [m], tension [N]."""
        return _structured(*self._h.shape(cable), integer=("mesh_node",))

    def summary(self):
        """summary.json as a dict (docs/outputs.md), once the run has ended."""
        text = self._h.summary()
        if text is None:
            raise RuntimeError("no summary: it is written when the run ends (%s)" %
                               (self._h.end_reason or "the run has not ended; run() it to the end"))
        return json.loads(text)


class _Closed:
    """What a closed simulation holds instead of its handle."""

    def __getattr__(self, name):
        raise RuntimeError("the simulation is closed")


def _cell(text):
    """A results.csv cell: a number as a number, empty as None, anything else as text."""
    if text == "":
        return None
    try:
        value = json.loads(text)
    except ValueError:
        return text
    return value if isinstance(value, (int, float)) else text


def run_study(path, out=None, jobs=1, plugins=None):
    """Runs the study file `path` (docs/studies.md) on `jobs` threads; returns results.csv's
    rows as dicts (column name: value), in the cases' order. out: the study's folder (None:
    the file's output.directory); plugins: as for load(), for every case."""
    path = os.fspath(path)
    paths = _plugin_paths(plugins)
    folder = _cablenet.run_study(path, "" if out is None else os.fspath(out), jobs,
                                 " ".join(["cablenet (python) study", path] + _plugin_words(paths)), paths)
    with open(os.path.join(folder, "results.csv"), newline="") as f:
        return [{k: _cell(v) for k, v in row.items()} for row in csv.DictReader(f)]
