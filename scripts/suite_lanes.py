#!/usr/bin/env python3
"""Splits the experiment files into N lanes of about equal expected run time (scripts/run.sh).

scripts/run.sh runs the suite as N `perceptbench run FILE... --threads 1` processes at once, one per
core, instead of one `--threads N` process: files with few trials, serial training or a long last
trial leave a core idle under --threads N (the 45 files of 2026-12-24 used 149 % of 2 cores), while
N single-threaded lanes keep every core busy. Results do not depend on the thread count (the
conformance test ThreadsShardsAndResumeGiveIdenticalRows).

Expected time of a file: its baseline's run (experiments/baselines/<id>/summary.json, run at size
default) as core-seconds, i.e. wall seconds x the run's threads; a file without a baseline counts as
the 60-s per-file cap x 2 cores. Lanes are filled longest first, each file into the lane with the
least expected time so far (LPT); ties go to the lower lane, so the split is deterministic.

Usage: scripts/suite_lanes.py LANES [--experiments DIR] [--baselines DIR]
Prints LANES lines, each the tab-separated paths of one lane's files (a lane may be empty when there
are fewer files than lanes), then nothing else. Exit 2 on bad input.
"""
import argparse
import datetime
import json
import os
import sys

FALLBACK_CORE_SECONDS = 120.0  # the 60-s default cap (README, "Three sizes") on 2 cores


def experiment_files(experiments_dir):
    """(id, path) of every experiment file, as perceptbench's catalogue finds them."""
    out = []
    for folder in sorted(os.listdir(experiments_dir)):
        full = os.path.join(experiments_dir, folder)
        if folder == "baselines" or not os.path.isdir(full):
            continue
        for name in sorted(os.listdir(full)):
            if not name.endswith(".yaml"):
                continue
            path = os.path.abspath(os.path.join(full, name))
            exp_id = ""
            with open(path, encoding="utf-8") as f:
                for line in f:
                    if line.startswith("id:"):
                        exp_id = line.split(":", 1)[1].split("#", 1)[0].strip().strip('"\'')
                        break
            out.append((exp_id, path))
    return out


def expected_core_seconds(baselines_dir, exp_id):
    """The baseline run's wall seconds x threads, or the fallback when there is none."""
    summary = os.path.join(baselines_dir, exp_id, "summary.json")
    try:
        with open(summary, encoding="utf-8") as f:
            run = json.load(f)["provenance"]["run"]
        parse = lambda s: datetime.datetime.strptime(s, "%Y-%m-%dT%H:%M:%SZ")
        wall = (parse(run["finished_utc"]) - parse(run["started_utc"])).total_seconds()
        return max(1.0, wall) * max(1, int(run.get("threads", 1)))
    except (OSError, KeyError, ValueError):
        return FALLBACK_CORE_SECONDS


def split_lanes(costs, lanes):
    """LPT: items (name, cost) longest first into the currently lightest lane. Returns lists of names."""
    order = sorted(costs, key=lambda item: (-item[1], item[0]))
    totals = [0.0] * lanes
    out = [[] for _ in range(lanes)]
    for name, cost in order:
        lane = min(range(lanes), key=lambda i: (totals[i], i))
        out[lane].append(name)
        totals[lane] += cost
    return out


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("lanes", type=int)
    parser.add_argument("--experiments", default=os.path.join(root, "experiments"))
    parser.add_argument("--baselines", default=None)
    args = parser.parse_args()
    if args.lanes < 1:
        print("error: suite_lanes: LANES must be >= 1", file=sys.stderr)
        return 2
    if not os.path.isdir(args.experiments):
        print(f"error: suite_lanes: no experiments folder '{args.experiments}'", file=sys.stderr)
        return 2
    baselines = args.baselines or os.path.join(args.experiments, "baselines")
    files = experiment_files(args.experiments)
    costs = [(path, expected_core_seconds(baselines, exp_id)) for exp_id, path in files]
    for lane in split_lanes(costs, args.lanes):
        print("\t".join(lane))
    return 0


if __name__ == "__main__":
    sys.exit(main())
