#!/usr/bin/env python3
"""Table I on 10 scenes, and Fig. 4, from Python.

Runs the five planners of the paper's Table I (scenarios/suites/paper-table1.yaml) on its first
N generated `crossing` scenes (default 10) into an SQLite results database, prints Table I from
it, and plots Fig. 4 (longitudinal and lateral velocity of cmpc, mpc-worst and control-tree on
scenarios/paper.yaml, with the times hidden movers come into view) when python3-matplotlib is
installed. Everything is computed here; nothing is read from results/.

    PYTHONPATH=build/python python3 examples/python/table1.py [--scenes 10] [--jobs 2] [--out out/py-table1]
"""

import argparse
import os
import pathlib
import sys
import time

import occnav

ROOT = pathlib.Path(__file__).resolve().parents[2]


def table1(scenes, jobs, out):
    suite = occnav.load_suite(ROOT / "scenarios" / "suites" / "paper-table1.yaml")
    db = out / "paper-table1.db"
    t0 = time.perf_counter()
    summary = occnav.run_suite(suite, db, jobs=jobs, scenes=scenes)
    print(f"{summary['ran']} episodes run ({summary['skipped']} already in {db}, {summary['failed']} failed) "
          f"in {time.perf_counter() - t0:.1f} s")
    results = occnav.open_results(db)
    rows = [r for r in results.rows() if r["family"] == "crossing"]
    print(f"\nTable I on {len({r['scenario'] for r in rows})} generated crossing scenes:\n")
    print(occnav.table(rows, layout="comparison", format="md"))


def fig4(out):
    scenario = occnav.load_scenario(ROOT / "scenarios" / "paper.yaml")
    runs = {name: occnav.run(scenario, planner=name, seed=1, steps=False) for name in ["cmpc", "mpc-worst", "control-tree"]}
    moving = {i for i, o in enumerate(scenario.obstacles) if o["moving"]}
    first = runs["cmpc"]
    appear = [e["t"] for e in first.events if e["kind"] == "first_seen" and e["obstacle"] in moving]
    for name, r in runs.items():
        m = r.metrics
        print(f"{name:13s} lat_vel_range {m['lat_vel_range']:.3f} m/s, peak_lat_acc {m['peak_lat_acc']:.3f} m/s², "
              f"collision {'yes' if m['collision'] else 'no'}, time_to_goal {m['time_to_goal']:.2f} s")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed (apt-get install python3-matplotlib): Fig. 4 not drawn")
        return
    fig, (ax_lon, ax_lat) = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
    for name, r in runs.items():
        info = occnav.planner(name)
        ax_lon.plot(r.trace["t"], r.trace["v_lon"], label=info["paper_name"])
        ax_lat.plot(r.trace["t"], r.trace["v_lat"], label=info["paper_name"])
    for t in appear:
        for ax in (ax_lon, ax_lat):
            ax.axvline(t, color="grey", linestyle=":", linewidth=1)
    ax_lon.set_ylabel("longitudinal velocity (m/s)")
    ax_lat.set_ylabel("lateral velocity (m/s)")
    ax_lat.set_xlabel("time (s)")
    ax_lon.legend(fontsize=8)
    fig.tight_layout()
    path = out / "fig4-velocity.png"
    fig.savefig(path, dpi=120)
    print(f"Fig. 4: {path} (dotted: hidden movers come into view at {', '.join(f'{t:.1f}' for t in appear)} s)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", type=int, default=10, help="generated crossing scenes (default 10)")
    ap.add_argument("--jobs", type=int, default=2, help="sweep threads (default 2)")
    ap.add_argument("--out", default="out/py-table1", help="output folder (default out/py-table1)")
    a = ap.parse_args()
    if a.scenes < 1:
        ap.error("--scenes must be at least 1")
    out = pathlib.Path(a.out)
    os.makedirs(out, exist_ok=True)
    try:
        table1(a.scenes, a.jobs, out)
        fig4(out)
    except occnav.InputError as e:
        print(f"table1.py: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
