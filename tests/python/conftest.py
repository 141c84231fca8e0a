"""Shared fixtures of the Python module's tests: the built swarmsim binary (SWARMSIM_BINARY, set
by ctest), the source tree, and a runner of the command line."""

import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("SWARMSIM_SOURCE_DIR",
                            os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
BINARY = os.environ.get("SWARMSIM_BINARY", os.path.join(SOURCE_DIR, "build", "src", "swarmsim"))
PAPER = os.path.join(SOURCE_DIR, "scenes", "paper.toml")


def cli(*args, check=True):
    """Runs the built swarmsim with `args`; returns the CompletedProcess (text)."""
    r = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError("swarmsim %s: exit %d\n%s" % (" ".join(map(str, args)), r.returncode,
                                                            r.stderr))
    return r


def cli_error(*args):
    """The one-line message the CLI prints for bad input, without its 'swarmsim: error: '."""
    r = cli(*args, check=False)
    assert r.returncode == 2, r.stderr
    line = r.stderr.strip().splitlines()[-1]
    prefix = "swarmsim: error: "
    assert line.startswith(prefix), line
    return line[len(prefix):]


@pytest.fixture(scope="session")
def paper_path():
    return PAPER
