"""Shared by the tests of the Python module: the isbs executable they compare with
(ISBS_EXECUTABLE, set by CTest) and the source tree (ISBS_SOURCE_DIR)."""

import json
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("ISBS_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


class Cli:
    """Runs `isbs ARGS…` and returns the completed process (text output)."""

    def __init__(self, path):
        self.path = path

    def __call__(self, *args, expect=0):
        done = subprocess.run([self.path, *map(str, args)], capture_output=True, text=True)
        assert done.returncode == expect, done.stderr
        return done

    def json(self, *args):
        """The JSON object `isbs ARGS… --json` prints."""
        return json.loads(self(*args, "--json").stdout)

    def error(self, *args):
        """The message of a bad-input failure (exit 2), without the 'isbs: error: ' prefix."""
        line = self(*args, expect=2).stderr.strip()
        prefix = "isbs: error: "
        assert line.startswith(prefix), line
        return line[len(prefix):]


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("ISBS_EXECUTABLE")
    if not path:
        pytest.fail("ISBS_EXECUTABLE (the isbs executable) is not set: run the tests through ctest")
    return Cli(path)


@pytest.fixture(scope="session")
def source_dir():
    """The source tree (campaign files, examples)."""
    return SOURCE_DIR
