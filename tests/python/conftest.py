"""Shared helpers of the Python module's tests (run by ctest's group `python`, which sets
PYTHONPATH to the build tree's package and CABLENET_BINARY to the command line)."""

import csv
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]


def source(relative):
    return str(SOURCE / relative)


def cablenet_binary():
    binary = os.environ.get("CABLENET_BINARY", str(SOURCE / "build" / "cablenet"))
    if not os.path.exists(binary):
        pytest.skip("no cablenet binary (ctest sets CABLENET_BINARY)")
    return binary


def run_cli(*args, check=True):
    """`cablenet ARGS`; its CompletedProcess (stdout and stderr as text)."""
    result = subprocess.run([cablenet_binary(), *args], capture_output=True, text=True)
    if check:
        assert result.returncode == 0, result.stderr
    return result


def read_csv(path):
    """(header, rows) of a CSV file, every cell as its text."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def g10(value):
    """A number as the results writer prints it (%.10g, io/format_number.hpp)."""
    return "%.10g" % value


def rss_bytes():
    """The process's resident memory, from /proc/self/statm (pages)."""
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def plugin_library(name):
    """The path of the test plug-in tests/plugins/NAME.cpp (ctest sets CABLENET_TEST_PLUGIN_DIR)."""
    folder = os.environ.get("CABLENET_TEST_PLUGIN_DIR", str(SOURCE / "build" / "test_plugins"))
    path = os.path.join(folder, name + ".so")
    if not os.path.exists(path):
        pytest.skip("no test plug-in %s (ctest sets CABLENET_TEST_PLUGIN_DIR)" % path)
    return path
