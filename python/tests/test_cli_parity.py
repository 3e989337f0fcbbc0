"""Every planner through the bindings gives what the command line gives, bit for bit: the same
metrics (measured times aside) and the same trace.csv, for the same scenario, parameters and seed."""

import csv
import io
import json
import math

import pytest

import occnav
from conftest import CORRIDOR, PAPER, run_cli

TIMING_COLUMNS = {"plan_ms", "solve_ms"}


def is_timing(key):
    return key.startswith("solve_ms") or key.startswith("plan_ms")


def trace_without_timing(text):
    rows = list(csv.DictReader(io.StringIO(text)))
    return [{k: v for k, v in r.items() if k not in TIMING_COLUMNS} for r in rows]


def cli_result(binary, tmp_path, scenario, planner, seed, sets=()):
    out = tmp_path / f"{planner}-{seed}"
    args = ["run", scenario, "--planner", planner, "--seed", seed, "--out", out]
    for s in sets:
        args += ["--set", s]
    p = run_cli(binary, *args)
    assert p.returncode == 0, p.stderr
    return json.loads((out / "result.json").read_text()), (out / "trace.csv").read_text()


@pytest.mark.parametrize("planner", [p["name"] for p in occnav.planners() if not p["external"]])
def test_planner_matches_cli(planner, occnav_binary, tmp_path):
    cli, cli_trace = cli_result(occnav_binary, tmp_path, PAPER, planner, 1)
    r = occnav.run(PAPER, planner=planner, seed=1)
    assert r.status == "ok"
    assert r.params == cli["planner"]["params"]
    m = r.metrics
    assert set(m) == set(cli["metrics"])
    for key, value in cli["metrics"].items():
        if is_timing(key):
            continue
        mine = m[key]
        if value is None:  # JSON null stands for a non-finite value
            assert not math.isfinite(mine), key
        elif isinstance(value, bool):
            assert mine == float(value), key
        else:
            assert mine == value, f"{key}: {mine!r} != {value!r}"  # exact, not approximate
    assert trace_without_timing(r.trace_csv()) == trace_without_timing(cli_trace)
    # The NumPy trace holds the same numbers as the CSV.
    rows = list(csv.DictReader(io.StringIO(cli_trace)))
    assert len(r.trace["t"]) == len(rows)
    assert [float(x["v_lat"]) for x in rows] == r.trace["v_lat"].tolist()
    assert [e["kind"] for e in r.events] == [e["kind"] for e in cli["events"]]


def test_params_and_seed_match_cli(occnav_binary, tmp_path):
    cli, cli_trace = cli_result(occnav_binary, tmp_path, CORRIDOR, "cmpc", 7,
                                sets=["planner.consensus_steps=4", "planner.branch_vobs=[0, 0.5, 1]"])
    r = occnav.run(CORRIDOR, planner="cmpc", params={"consensus_steps": 4, "branch_vobs": [0, 0.5, 1.0]}, seed=7)
    assert r.params == cli["planner"]["params"]
    assert r.params["consensus_steps"] == 4
    assert trace_without_timing(r.trace_csv()) == trace_without_timing(cli_trace)


def test_result_json_is_the_cli_format(occnav_binary, tmp_path):
    cli, _ = cli_result(occnav_binary, tmp_path, PAPER, "tracker", 1)
    mine = json.loads(occnav.run(PAPER, planner="tracker", seed=1).result_json())
    assert mine.keys() == cli.keys()
    untimed = lambda m: {k: v for k, v in m.items() if not is_timing(k)}  # noqa: E731
    assert untimed(mine["metrics"]) == untimed(cli["metrics"])
    assert mine["planner"] == cli["planner"] and mine["scenario"] == cli["scenario"]
