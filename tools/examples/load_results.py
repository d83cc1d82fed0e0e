#!/usr/bin/env python3
"""Load haptex results into pandas: a sweep's summary.csv and a run's timeseries.csv.

Needs only the standard library and pandas (Debian: apt-get install python3-pandas).

    tools/examples/load_results.py SWEEP_DIR            # the sweep's table, a metric per axis value
    tools/examples/load_results.py RUN_DIR              # a run's time series and phases
    tools/examples/load_results.py SWEEP_DIR POINT_ID   # one point of the sweep as a run

In your own code:

    import sys; sys.path.insert(0, "tools/examples")
    from load_results import load_summary, load_timeseries, load_events
    summary = load_summary("sweeps/fw")          # one row per point
    ts = load_timeseries("sweeps/fw/points/0")   # one row per recorded tick, indexed by time_s
    ts["left_tip_normal_force_N"].plot()
"""
import json
import os
import sys

import pandas as pd


def load_summary(sweep_dir):
    """summary.csv of a merged sweep: id, axis columns, repeat, seed, status, metrics, path."""
    # seeds are 64-bit unsigned: keep them as text rather than let them overflow int64
    return pd.read_csv(os.path.join(sweep_dir, "summary.csv"), dtype={"seed": str}, keep_default_na=True)


def load_timeseries(run_dir):
    """timeseries.csv of a run, indexed by time_s; units are in the column names ("nan" -> NaN)."""
    return pd.read_csv(os.path.join(run_dir, "timeseries.csv")).set_index("time_s")


def load_events(run_dir):
    """events.jsonl of a run as a list of dicts (phase starts and transitions, contacts, trial end)."""
    with open(os.path.join(run_dir, "events.jsonl")) as f:
        return [json.loads(line) for line in f if line.strip()]


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    path = argv[1]
    if os.path.exists(os.path.join(path, "summary.csv")) and len(argv) == 2:
        summary = load_summary(path)
        print(summary.drop(columns=["path"]).to_string(index=False))
        with open(os.path.join(path, "plan.json")) as f:
            plan = json.load(f)
        metric, axis = (plan["metrics"] or [None])[0], plan["axes"][0]["keys"][0]
        if metric in summary:
            print(f"\nmean {metric} per {axis}:")
            print(summary.groupby(axis)[metric].mean().to_string())
        return 0
    run_dir = os.path.join(path, "points", argv[2]) if len(argv) > 2 else path
    ts = load_timeseries(run_dir)
    forces = [c for c in ts.columns if c.endswith("_tip_normal_force_N")]
    print(f"{run_dir}: {len(ts)} rows, {ts.index[0]:g} to {ts.index[-1]:g} s, {len(ts.columns)} columns")
    print(ts[forces].describe().to_string())
    phases = [e for e in load_events(run_dir) if e.get("event") == "phase_start"]
    for p, q in zip(phases, phases[1:] + [None]):
        end = q["t_s"] if q else ts.index[-1]
        print(f"  {p['phase']} from {p['t_s']:.3f} s for {end - p['t_s']:.3f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
