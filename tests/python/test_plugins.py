"""Plug-ins from Python (plugins=) load as `cablenet run --plugin` loads them: a topology using
the test plug-in's element type runs to the command line's numbers, bit for bit, is recorded
with its library in summary.json and the checkpoint (so `cablenet run --resume` continues the
folder), and a library that cannot be used raises InputError with load_plugin's message. The
libraries are tests/plugins/*.cpp."""

import json
import os

import pytest

import cablenet
from conftest import g10, read_csv, run_cli, source, plugin_library as plugin

# A plug-in's "plugin_depressor" is the ball depressor under another name (tests/plugins/good.cpp).
UNKNOWN_TYPE = 'unknown node type "plugin_depressor"'


def plugin_tow():
    """examples/single_tow.json, 20 steps long, with its depressor of the good plug-in's type."""
    with open(source("examples/single_tow.json")) as f:
        data = json.load(f)
    del data["$schema"]
    data["nodes"][1]["type"] = "plugin_depressor"
    data["simulation"].update(duration=6.0, dt=0.3)
    data["output"]["checkpoint_interval"] = 3.0
    return data


@pytest.fixture
def tow_file(tmp_path):
    path = tmp_path / "plugin_tow.json"
    path.write_text(json.dumps(plugin_tow()))
    return path


def test_plugin_type_runs_as_with_the_command_line_and_is_recorded(tmp_path, tow_file):
    good = plugin("good")
    cli_dir, py_dir = tmp_path / "cli", tmp_path / "py"
    run_cli("run", str(tow_file), "--plugin", good, "--quiet", "--out", str(cli_dir))
    tow = cablenet.load(tow_file, plugins=[good])
    assert tow.plugins == [os.path.realpath(good)]
    tow.set("/nodes/ship/motion/speed", 6.28)  # a reload: through the same registry, plug-in included
    sim = tow.simulation(out=py_dir)
    sim.run()
    assert sim.end_reason == "completed" and sim.steps == 20

    header, rows = read_csv(cli_dir / "nodes" / "depressor.csv")
    history = sim.node_history("depressor")
    for k, name in enumerate(history.dtype.names):
        assert [g10(v) for v in history[name]] == [r[k] for r in rows], name
    for relative in ("shapes.csv", "solver.csv", "nodes/depressor.csv", "cables/primary.csv"):
        assert (py_dir / relative).read_bytes() == (cli_dir / relative).read_bytes(), relative

    recorded = sim.summary()["input"]["plugins"]
    assert recorded == json.loads((cli_dir / "summary.json").read_text())["input"]["plugins"]
    assert [(p["file"], p["name"], p["types"]) for p in recorded] == \
        [(os.path.realpath(good), "test_good", ["plugin_depressor"])]
    assert "--plugin " + os.path.realpath(good) in sim.summary()["command"]

    # The checkpoint names the library: the stock program resumes the folder Python wrote.
    written = (py_dir / "nodes" / "depressor.csv").read_bytes()
    resumed = run_cli("run", "--resume", str(py_dir), "--quiet", check=False)
    assert resumed.returncode == 0, resumed.stderr
    assert (py_dir / "nodes" / "depressor.csv").read_bytes() == written


def test_without_the_plugin_its_type_is_unknown(tow_file):
    with pytest.raises(cablenet.InputError) as e:
        cablenet.load(tow_file)
    assert UNKNOWN_TYPE in str(e.value)
    assert any(pointer == "/nodes/1/type" for pointer, _ in e.value.problems)
    with pytest.raises(cablenet.InputError, match=UNKNOWN_TYPE):
        cablenet.from_dict(plugin_tow())
    assert cablenet.from_dict(plugin_tow(), plugins=[plugin("good")]).node_ids == ["ship", "depressor"]


@pytest.mark.parametrize("name, why", [
    ("missing", "no such file"),
    ("no_entry", "not a cablenet plug-in: it has no entry point cablenet_plugin_info"),
    ("api_mismatch", "plug-in API version"),  # both numbers: tests/cli/plugin_test.cpp
    ("duplicate_type", "which is already registered"),
])
def test_a_library_that_cannot_be_used_raises_input_error_naming_it(tmp_path, tow_file, name, why):
    path = str(tmp_path / "missing.so") if name == "missing" else plugin(name)
    with pytest.raises(cablenet.InputError) as e:
        cablenet.load(tow_file, plugins=[path])
    assert str(e.value).startswith("plugins=: plug-in " + path)  # where it came from, and which
    assert why in str(e.value)
    assert e.value.file is None and e.value.problems == [("", str(e.value))]  # no topology was read
    with pytest.raises(cablenet.InputError, match="plug-in " + path):
        cablenet.run_study(tmp_path / "no_study.json", plugins=[path])  # before the study is read


def test_plugins_is_a_list_of_paths(tow_file):
    with pytest.raises(TypeError, match="plugins=\\["):
        cablenet.load(tow_file, plugins=plugin("good"))


def test_a_study_with_plugins_builds_every_case_with_them(tmp_path, tow_file):
    study = tmp_path / "speeds.json"
    study.write_text(json.dumps({
        "name": "speeds",
        "base": str(tow_file),
        "parameters": [{"path": "/nodes/ship/motion/speed", "values": [4.0, 6.0]}],
        "quantities": [{"name": "depth", "pointer": "/nodes/depressor/depth [m]/mean"}],
    }))
    without = cablenet.run_study(study, out=tmp_path / "without")  # every case fails on the type
    assert [r["status"] for r in without] == ["failed", "failed"] and UNKNOWN_TYPE in without[0]["error"]
    good = plugin("good")
    rows = cablenet.run_study(study, out=tmp_path / "out", jobs=2, plugins=[good])
    assert [r["status"] for r in rows] == ["ok", "ok"]
    for row in rows:
        case = json.loads((tmp_path / "out" / "cases" / row["key"] / "summary.json").read_text())
        assert [p["file"] for p in case["input"]["plugins"]] == [os.path.realpath(good)]
        sim = cablenet.load(tow_file, overrides={"/nodes/ship/motion/speed": row["/nodes/ship/motion/speed"]},
                            plugins=[good]).simulation()
        sim.run()
        assert row["depth"] == sim.summary()["nodes"]["depressor"]["depth [m]"]["mean"]
