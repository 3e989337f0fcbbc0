"""The Python bindings' cost per episode against the command line, on the same runs.

For every built-in planner on one scenario and seed (the same episode each way), the smallest of
--repeat wall times of:
  core    the C++ episode alone, without recorded steps: the wall_s `occnav sweep` stores for the case
  bare    occnav.run(..., steps=False) in a running interpreter: the same work from Python
  cli     `occnav run` as a process (start, load, episode with steps, result.json, trace.csv, steps.json)
  py      occnav.run(..., steps=True), then converting metrics, trace, events and steps to Python
and the bindings' overhead bare - core. Also checks that the Python run's metrics equal the
CLI's (timings aside), so the numbers compare like with like.

    PYTHONPATH=build/python python3 python/tools/bench_overhead.py --occnav build/occnav \\
        [--scenario scenarios/paper.yaml] [--seed 1] [--repeat 5]
"""

import argparse
import json
import math
import pathlib
import sqlite3
import subprocess
import tempfile
import time

import occnav


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def same_metrics(a, b):
    for k, v in b.items():
        if k.startswith(("solve_ms", "plan_ms")) or k == "first_collision_obstacle":
            continue
        x = a[k]
        if v is None:
            if math.isfinite(x):
                return False
        elif x != float(v):
            return False
    return True


def main():
    ap = argparse.ArgumentParser(description="bindings overhead per episode")
    ap.add_argument("--occnav", required=True, help="the occnav binary")
    ap.add_argument("--scenario", default=str(pathlib.Path(__file__).resolve().parents[2] / "scenarios" / "paper.yaml"))
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    names = [p["name"] for p in occnav.planners() if not p["external"]]
    best = {n: {"core": math.inf, "bare": math.inf, "cli": math.inf, "py": math.inf} for n in names}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        suite = tmp / "bench.yaml"
        suite.write_text(json.dumps({"name": "bench", "planners": names, "scenarios": [{"file": a.scenario}],
                                     "seeds": [a.seed]}))
        for rep in range(a.repeat):
            out = tmp / f"sweep{rep}"
            subprocess.run([a.occnav, "sweep", str(suite), "--out", str(out), "--jobs", "1", "--quiet"], check=True,
                           capture_output=True)
            with sqlite3.connect(out / "bench.db") as db:
                for planner, wall in db.execute("SELECT planner, wall_s FROM episodes"):
                    best[planner]["core"] = min(best[planner]["core"], wall)
            for n in names:
                d = tmp / f"{n}-{rep}"
                t, p = timed(lambda: subprocess.run([a.occnav, "run", a.scenario, "--planner", n, "--seed",
                                                      str(a.seed), "--out", str(d)], capture_output=True))
                if p.returncode != 0:
                    raise SystemExit(p.stderr)
                best[n]["cli"] = min(best[n]["cli"], t)
                t, _ = timed(lambda: occnav.run(a.scenario, planner=n, seed=a.seed, steps=False))
                best[n]["bare"] = min(best[n]["bare"], t)
                t, r = timed(lambda: occnav.run(a.scenario, planner=n, seed=a.seed, steps=True))
                tc, _ = timed(lambda: (r.metrics, r.trace, r.events, r.steps))
                best[n]["py"] = min(best[n]["py"], t + tc)
                cli_metrics = json.loads((d / "result.json").read_text())["metrics"]
                if not same_metrics(r.metrics, cli_metrics):
                    raise SystemExit(f"{n}: Python and CLI metrics differ")
    print(f"scenario {a.scenario}, seed {a.seed}, best of {a.repeat} (ms per episode)\n")
    print("| planner | core: C++ episode | occnav.run(steps=False) | binding overhead | "
          "occnav run (process, 3 files) | occnav.run(steps=True) + conversion |")
    print("|---|---:|---:|---:|---:|---:|")
    for n in names:
        b = best[n]
        print(f"| {n} | {b['core'] * 1e3:.1f} | {b['bare'] * 1e3:.1f} | {(b['bare'] - b['core']) * 1e3:+.2f} | "
              f"{b['cli'] * 1e3:.1f} | {b['py'] * 1e3:.1f} |")


if __name__ == "__main__":
    main()
