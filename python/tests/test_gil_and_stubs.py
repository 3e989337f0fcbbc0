"""The GIL is released while C++ runs (a Python thread makes progress during an episode and a
sweep), and the typed stubs and docstrings come from the declared parameters."""

import ast
import pathlib
import threading
import time

import occnav
from conftest import PAPER


class Ticker(threading.Thread):
    """Counts loop turns until stopped; each turn needs the GIL."""

    def __init__(self):
        super().__init__(daemon=True)
        self.ticks = 0
        self.stop = threading.Event()

    def run(self):
        while not self.stop.is_set():
            self.ticks += 1
            time.sleep(0.0005)


def ticks_during(fn):
    t = Ticker()
    t.start()
    time.sleep(0.05)  # let it start
    before = t.ticks
    fn()
    during = t.ticks - before
    t.stop.set()
    t.join()
    return during


def test_a_thread_runs_while_an_episode_does():
    # With the GIL held through the C++ episode the ticker could turn only in the call's brief
    # Python parts (the interpreter hands the GIL over every 5 ms): at most a turn or two. With it
    # released it turns every half millisecond or so for the whole episode (control-tree on the
    # paper's scene: well over 20 ms of C++ on any machine).
    out = []
    during = ticks_during(lambda: out.append(occnav.run(PAPER, planner="control-tree", seed=1, steps=False)))
    assert out[0].wall_s > 0.02, "episode too short to tell"
    assert during >= 5, f"only {during} ticks in {out[0].wall_s:.3f} s of C++"


def test_a_thread_runs_while_a_sweep_does(tmp_path):
    suite = {"name": "gil", "planners": ["cmpc"], "scenarios": [{"file": str(PAPER)}], "seeds": [1, 2]}
    during = ticks_during(lambda: occnav.run_suite(suite, tmp_path / "g.db", jobs=2))
    assert during >= 5


def test_help_lists_every_planner_and_parameter():
    doc = occnav.run.__doc__
    for info in occnav.planners():
        assert f"  {info['name']} ({info['paper_name']}" in doc
        for p in info["params"]:
            assert f"      {p['key']} ({p['kind']}, default" in doc, p["key"]


def test_stubs_are_generated_from_the_registry():
    stub = pathlib.Path(occnav.__file__).with_name("__init__.pyi")
    text = stub.read_text()
    tree = ast.parse(text)  # valid Python syntax
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    cmpc = classes["CmpcParams"]
    fields = [n.target.id for n in cmpc.body if isinstance(n, ast.AnnAssign)]
    assert fields == [p["key"] for p in occnav.planner("cmpc")["params"]]
    assert "ControlTreeParams" in classes and "TrackerParams" in classes
    funcs = {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}
    public = set(occnav.__all__) - set(classes)
    assert public <= funcs | {"Param", "Results"}, public - funcs
