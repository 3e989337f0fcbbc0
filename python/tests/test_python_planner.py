"""A planner written in Python (pure pursuit, here in the test) registered with
occnav.register_planner: it runs an episode, a compare and a 4-case sweep, measured with the
same metrics; the step API drives the same simulator as run()."""

import math
import threading

import numpy as np
import pytest

import occnav
from conftest import PAPER, STRAIGHT_YAML


class PurePursuit:
    """Pure pursuit on the reference path at a constant speed, blind to obstacles."""

    paper_name = "Pure pursuit (Python)"
    parameters = {
        "lookahead": occnav.Param(2.0, unit="m", min=0.1, max=20.0, doc="look-ahead distance along the path"),
        "speed": occnav.Param(1.5, unit="m/s", min=0.0, max=5.0, doc="cruise speed"),
    }

    def __init__(self, params):
        self.lookahead = params["lookahead"]
        self.speed = params["speed"]
        self.resets = []

    def reset(self, seed):
        self.resets.append(seed)

    def target(self, obs):
        # The path point `lookahead` beyond the robot's projection on the polyline.
        path = obs["reference_path"]
        p = np.array([obs["x"], obs["y"]])
        best, s_best, s = math.inf, 0.0, 0.0
        for a, b in zip(path[:-1], path[1:]):
            seg = b - a
            L = float(np.hypot(*seg))
            u = min(max(float(np.dot(p - a, seg)) / (L * L), 0.0), 1.0)
            d = float(np.hypot(*(a + u * seg - p)))
            if d < best:
                best, s_best = d, s + u * L
            s += L
        goal_s = s_best + self.lookahead
        s = 0.0
        for a, b in zip(path[:-1], path[1:]):
            L = float(np.hypot(*(b - a)))
            if s + L >= goal_s:
                return a + (goal_s - s) / L * (b - a)
            s += L
        return path[-1]

    def plan(self, obs):
        tx, ty = self.target(obs)
        alpha = math.atan2(ty - obs["y"], tx - obs["x"]) - obs["theta"]
        curvature = 2.0 * math.sin(alpha) / self.lookahead
        return self.speed, self.speed * curvature


@pytest.fixture(scope="module", autouse=True)
def registered():
    occnav.register_planner("pp", PurePursuit)


def test_listed_with_declared_parameters():
    info = occnav.planner("pp")
    assert info["external"] and info["paper_name"] == "Pure pursuit (Python)"
    assert info["description"].startswith("Pure pursuit on the reference path")
    keys = {p["key"]: p for p in info["params"]}
    assert keys["lookahead"]["default"] == 2.0 and keys["lookahead"]["unit"] == "m"
    assert keys["speed"]["max"] == 5.0
    assert "lookahead (number, default 2.0 m, range [0.1, 20])" in occnav.run.__doc__
    assert occnav.planners()[-1]["name"] == "pp"


def test_episode_on_a_straight_route_hand_values():
    # Straight 20 m route, no obstacles: accelerate at max_accel 2 m/s² to 1.5 m/s (0.75 s,
    # 0.5625 m), then cruise; the goal tolerance 0.5 m is reached after 19.5 m:
    # t = 0.75 + (19.5 - 0.5625) / 1.5 = 13.375 s (to within a physics step of 0.01 s).
    r = occnav.run(occnav.load_scenario_text(STRAIGHT_YAML), planner="pp", seed=5)
    m = r.metrics
    assert r.status == "ok" and m["success"] == 1.0 and m["collision"] == 0.0
    assert abs(m["time_to_goal"] - 13.375) <= 0.02
    assert abs(m["path_length"] - 19.5) <= 0.02
    assert m["lat_vel_range"] < 1e-9 and np.all(np.abs(r.trace["y"]) < 1e-9)
    assert r.params == {"lookahead": 2.0, "speed": 1.5}
    assert np.all(r.trace["status"][r.trace["planned"]] == "open_loop")
    assert r.metrics["plan_ms_mean"] > 0.0  # its time is measured
    assert len(r.steps) == m["steps"]


def test_params_and_compare():
    sc = occnav.load_scenario_text(STRAIGHT_YAML)
    slow = occnav.run(sc, planner="pp", params={"speed": 1.0}, seed=5)
    assert abs(slow.metrics["time_to_goal"] - (0.5 + (19.5 - 0.25) / 1.0)) <= 0.02
    with pytest.raises(occnav.InputError, match="out of range"):
        occnav.run(sc, planner="pp", params={"speed": 9.0})
    results = occnav.compare(PAPER, planners=["tracker", "pp"], seed=1)
    assert list(results) == ["tracker", "pp"]
    # Both are blind to the hidden movers on the paper's scene, so both are hit.
    assert results["pp"].metrics["collision"] == 1.0


def test_four_case_sweep(tmp_path, straight_file):
    suite = {
        "name": "pp-sweep",
        "planners": ["pp"],
        "scenarios": [{"file": str(straight_file)}],
        "seeds": [1, 2],
        "grid": {"planner.speed": [1.0, 1.5]},
    }
    db = tmp_path / "pp.db"
    seen = []
    summary = occnav.run_suite(suite, db, jobs=2, progress=lambda p: seen.append(p["done"]))
    assert summary["cases"] == 4 and summary["ran"] == 4 and summary["failed"] == 0
    assert seen == [1, 2, 3, 4]  # called after every episode, one at a time
    results = occnav.open_results(db)
    cols = results.arrays()
    assert cols["time_to_goal"].dtype == np.float64 and len(cols["time_to_goal"]) == 4
    assert sorted(cols["seed"].tolist()) == [1, 1, 2, 2]
    rows = results.rows()
    assert len(rows) == 4 and all(r["status"] == "ok" and r["planner"] == "pp" for r in rows)
    sc = occnav.load_scenario(straight_file)
    for row in rows:
        again = occnav.run(sc, planner="pp", params=row["params"], seed=row["seed"]).metrics
        for k in occnav.metric_keys():
            if not k.startswith(("solve_ms", "plan_ms")):
                # The database stores a non-finite value (no obstacle: clearance inf) as NULL.
                assert row[k] == again[k] or not (math.isfinite(row[k]) or math.isfinite(again[k])), k
    table = occnav.table(db, format="rows")
    assert [t["planner"] for t in table] == ["pp", "pp"]
    assert sorted(t["variant"] for t in table) == ["speed=1.0", "speed=1.5"]  # the grid's text
    assert all(t["episodes"] == 2 and t["collisions"] == 0 for t in table)
    assert "Pure pursuit (Python)" in occnav.table(db)
    # Re-running resumes: nothing left to do.
    assert occnav.run_suite(suite, db)["ran"] == 0


def test_python_calls_are_serialised(tmp_path, straight_file):
    active, peak, lock = [0], [0], threading.Lock()

    class Counting(PurePursuit):
        def plan(self, obs):
            with lock:
                active[0] += 1
                peak[0] = max(peak[0], active[0])
            try:
                return super().plan(obs)
            finally:
                with lock:
                    active[0] -= 1

    occnav.register_planner("pp-counting", Counting)
    suite = {"name": "serial", "planners": ["pp-counting"], "scenarios": [{"file": str(straight_file)}],
             "seeds": [1, 2, 3, 4]}
    assert occnav.run_suite(suite, tmp_path / "s.db", jobs=2)["ran"] == 4
    assert peak[0] == 1


def test_step_api_is_the_same_simulator():
    # Replaying a run's commands through Episode.step gives the run's trace and metrics.
    sc = occnav.load_scenario(PAPER)
    ref = occnav.run(sc, planner="cmpc", seed=1)
    env = occnav.Episode(sc, seed=1)
    cmds = list(zip(ref.trace["v_cmd"], ref.trace["omega_cmd"], ref.trace["planned"]))
    i = 0
    while not env.done:
        obs = env.observation()
        assert obs["t"] == ref.trace["t"][i]
        assert cmds[i][2]
        env.step(cmds[i][0], cmds[i][1])
        i += 1
    mine = env.result()
    for col in ["t", "x", "y", "theta", "v", "v_lat", "a_lat", "clearance", "visible_count", "planned"]:
        assert np.array_equal(mine.trace[col], ref.trace[col]), col
    for k in occnav.metric_keys():
        if not k.startswith(("solve_ms", "plan_ms")) and k not in ("iterations_mean", "converged_fraction", "fallback_count"):
            assert mine.metrics[k] == ref.metrics[k], k
    assert [e["kind"] for e in mine.events] == [e["kind"] for e in ref.events]
    assert env.result() is mine or env.result().metrics == mine.metrics
    with pytest.raises(occnav.InputError, match="the episode is over"):
        env.step(1.0, 0.0)


def test_step_api_guards():
    env = occnav.Episode(occnav.load_scenario_text(STRAIGHT_YAML))
    assert env.seed == 3 and env.t == 0.0
    obs = env.observation()
    assert obs["obstacles"] == [] and obs["robot"]["max_speed"] > 0
    with pytest.raises(occnav.InputError, match="finite"):
        env.step(float("nan"), 0.0)
    env.step(100.0, 100.0)  # clamped to the car's limits, as every planner's command is
    r = env.result()  # ended early: the last row is the current state, unplanned
    assert r.trace["v_cmd"][0] == obs["robot"]["max_speed"]
    assert r.trace["planned"].tolist() == [True, False]
    assert env.done


class Faulty(PurePursuit):
    """Raises on the third call."""

    def plan(self, obs):
        if obs["step"] == 2:
            raise ZeroDivisionError("planned failure")
        return super().plan(obs)


class BadReturn(PurePursuit):
    """Returns something that is not a command."""

    def plan(self, obs):
        return "fast"


def test_python_planner_faults_are_statuses_not_crashes(tmp_path, straight_file):
    occnav.register_planner("pp-faulty", Faulty)
    occnav.register_planner("pp-bad", BadReturn)
    r = occnav.run(straight_file, planner="pp-faulty")
    assert r.status.startswith("error: planner pp-faulty") and "planned failure" in r.status
    assert r.metrics["steps"] == 2
    r = occnav.run(straight_file, planner="pp-bad")
    assert r.status.startswith("error: planner pp-bad")
    suite = {"name": "faulty", "planners": ["pp-faulty"], "scenarios": [{"file": str(straight_file)}]}
    occnav.run_suite(suite, tmp_path / "f.db")
    rows = occnav.open_results(tmp_path / "f.db").rows()
    assert rows[0]["status"] == "failed" and "planned failure" in rows[0]["error"]
    with pytest.raises(occnav.InputError, match="built-in"):
        occnav.register_planner("cmpc", PurePursuit)
    with pytest.raises(occnav.InputError):
        occnav.register_planner("bad name!", PurePursuit)


class WithBranches(PurePursuit):
    """Pure pursuit that also reports a straight predicted branch and one risk region."""

    def plan(self, obs):
        v, w = super().plan(obs)
        xs = obs["x"] + np.arange(5) * 0.5
        branch = np.column_stack([xs, np.full(5, obs["y"]), np.zeros(5)])
        return {"v": v, "omega": w, "branches": [branch], "risk_regions": [(0, obs["x"] + 2.0, 1.0, 0.75)]}


def test_python_plans_are_recorded_for_plotting(straight_file):
    occnav.register_planner("pp-branches", WithBranches)
    r = occnav.run(straight_file, planner="pp-branches", seed=1)
    assert r.status == "ok"
    step = r.steps[3]
    plan = step["plan"]
    assert plan["branches"][0]["states"].shape == (5, 3)
    assert plan["branches"][0]["states"][0, 0] == step["pose"][0]
    assert plan["risk_regions"].tolist() == [[0.0, step["pose"][0] + 2.0, 1.0, 0.75]]
    # The command is the plain pure pursuit's: the extras change nothing.
    plain = occnav.run(straight_file, planner="pp", seed=1)
    assert np.array_equal(r.trace["v_cmd"], plain.trace["v_cmd"])


def test_one_episode_from_two_threads_stays_consistent(straight_file):
    env = occnav.Episode(occnav.load_scenario(straight_file))
    errors = []

    def drive():
        try:
            while True:
                env.step(1.0, 0.0)
        except occnav.InputError as e:  # the other thread ended it: "the episode is over"
            if "the episode is over" not in str(e):
                errors.append(e)

    threads = [threading.Thread(target=drive) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    r = env.result()
    assert r.metrics["success"] == 1.0
    # One control step every 0.1 s whichever thread applied it.
    assert np.allclose(np.diff(r.trace["t"][:-1]), 0.1)


def test_a_failing_progress_callback_stops_the_sweep(tmp_path, straight_file):
    suite = {"name": "cb", "planners": ["pp"], "scenarios": [{"file": str(straight_file)}], "seeds": [1, 2, 3, 4]}

    def boom(p):
        raise RuntimeError("callback broke")

    with pytest.warns(RuntimeWarning, match="callback broke"):
        summary = occnav.run_suite(suite, tmp_path / "cb.db", jobs=1, progress=boom)
    assert summary["interrupted"] and summary["ran"] < 4
    assert len(occnav.open_results(tmp_path / "cb.db").rows()) == summary["ran"]
