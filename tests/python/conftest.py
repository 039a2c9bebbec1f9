"""Shared fixtures of the Python package's tests (run by ctest: tests/python/CMakeLists.txt).

ctest sets PYTHONPATH to build/python, VANTAGE_BIN to the `vantage` program and
VANTAGE_SOURCE_DIR to the checkout.
"""

import json
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("VANTAGE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
VANTAGE_BIN = os.environ.get("VANTAGE_BIN", os.path.join(SOURCE_DIR, "build", "tools", "vantage"))
POLICIES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "policies")
EXAMPLES = os.path.join(SOURCE_DIR, "examples", "policies")


def run_cli(*args, cwd=None, timeout=900):
    """`vantage ARGS...`: (exit status, stdout + stderr)."""
    env = dict(os.environ)
    env.pop("VANTAGE_CAMPAIGN_WORKER", None)
    done = subprocess.run(
        [VANTAGE_BIN, *map(str, args)],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        cwd=cwd,
        env=env,
        timeout=timeout,
    )
    return done.returncode, done.stdout


def without_timings(record):
    record = json.loads(json.dumps(record))
    record.pop("timings", None)
    return record


def read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


@pytest.fixture
def policies_dir():
    return POLICIES
