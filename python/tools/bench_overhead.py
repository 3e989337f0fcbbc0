"""The Python bindings' cost per episode against the command line, on the same runs.

For every built-in planner on one scenario and seed (the same episode each way), --repeat times:
  core     run_episode's own wall time, measured in C++ inside occnav.run (Result.wall_s)
  call     the whole occnav.run(..., steps=True) call from Python (load, argument conversion,
           GIL release, the episode, the Result object)
  overhead call - core, paired per call (insensitive to the machine's load, which moves both)
  convert  turning metrics, trace, events and steps into Python objects afterwards
  cli      `occnav run` as a process: start, load, the episode, result.json, trace.csv, steps.json
           (wall time, and CPU time of the process)
  py cpu   CPU time of the Python process during `call` (all threads)
Medians are printed. Also checks that the Python run's metrics equal the CLI's (timings aside),
so the numbers compare like with like.

    PYTHONPATH=build/python python3 python/tools/bench_overhead.py --occnav build/occnav \\
        [--scenario scenarios/paper.yaml] [--seed 1] [--repeat 5]
"""

import argparse
import json
import math
import pathlib
import resource
import statistics
import subprocess
import tempfile
import time

import occnav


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


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def main():
    ap = argparse.ArgumentParser(description="bindings overhead per episode")
    ap.add_argument("--occnav", required=True, help="the occnav binary")
    ap.add_argument("--scenario", default=str(pathlib.Path(__file__).resolve().parents[2] / "scenarios" / "paper.yaml"))
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    names = [p["name"] for p in occnav.planners() if not p["external"]]
    keys = ["core", "call", "overhead", "convert", "cli", "cli_cpu", "py_cpu"]
    m = {n: {k: [] for k in keys} for n in names}
    with tempfile.TemporaryDirectory() as tmp:
        for rep in range(a.repeat):
            for n in names:
                d = pathlib.Path(tmp) / f"{n}-{rep}"
                c0, t0 = children_cpu(), time.perf_counter()
                p = subprocess.run([a.occnav, "run", a.scenario, "--planner", n, "--seed", str(a.seed), "--out", str(d)],
                                   capture_output=True, text=True)
                m[n]["cli"].append(time.perf_counter() - t0)
                m[n]["cli_cpu"].append(children_cpu() - c0)
                if p.returncode != 0:
                    raise SystemExit(p.stderr)
                q0, t0 = time.process_time(), time.perf_counter()
                r = occnav.run(a.scenario, planner=n, seed=a.seed, steps=True)
                call = time.perf_counter() - t0
                m[n]["py_cpu"].append(time.process_time() - q0)
                m[n]["call"].append(call)
                m[n]["core"].append(r.wall_s)
                m[n]["overhead"].append(call - r.wall_s)
                t0 = time.perf_counter()
                _ = (r.metrics, r.trace, r.events, r.steps)
                m[n]["convert"].append(time.perf_counter() - t0)
                if not same_metrics(r.metrics, json.loads((d / "result.json").read_text())["metrics"]):
                    raise SystemExit(f"{n}: Python and CLI metrics differ")
    print(f"scenario {a.scenario}, seed {a.seed}, median of {a.repeat}, ms per episode\n")
    print("| planner | core (C++ episode) | occnav.run call | binding overhead | conversion to Python | "
          "occnav run process (CPU) | occnav.run (CPU) |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for n in names:
        med = {k: statistics.median(v) * 1e3 for k, v in m[n].items()}
        print(f"| {n} | {med['core']:.1f} | {med['call']:.1f} | {med['overhead']:.2f} | {med['convert']:.1f} | "
              f"{med['cli']:.1f} ({med['cli_cpu']:.1f}) | {med['py_cpu']:.1f} |")


if __name__ == "__main__":
    main()
