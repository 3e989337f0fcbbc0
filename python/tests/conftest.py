"""Shared fixtures: the source tree, the occnav binary (OCCNAV_BINARY, set by CTest) and small
scenarios written in the tests."""

import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("OCCNAV_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
PAPER = SOURCE_DIR / "scenarios" / "paper.yaml"
CORRIDOR = SOURCE_DIR / "scenarios" / "corridor.yaml"

# A straight 20 m route without obstacles (x from 0 to 20 on y = 0), for hand-checked values.
STRAIGHT_YAML = """\
name: straight
seed: 3
robot:
  start: {x: 0, y: 0, theta_deg: 0}
  goal: {x: 20, y: 0}
  max_accel: 2.0
  goal_tolerance: 0.5
sim: {physics_rate: 100, control_rate: 10, time_limit: 30}
"""


@pytest.fixture(scope="session")
def occnav_binary():
    path = os.environ.get("OCCNAV_BINARY")
    if not path or not os.access(path, os.X_OK):
        pytest.skip("OCCNAV_BINARY not set (run through CTest)")
    return path


@pytest.fixture(scope="session")
def straight_file(tmp_path_factory):
    p = tmp_path_factory.mktemp("scenes") / "straight.yaml"
    p.write_text(STRAIGHT_YAML)
    return p


def run_cli(binary, *args, cwd=None):
    return subprocess.run([binary, *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=600)
