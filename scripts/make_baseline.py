#!/usr/bin/env python3
"""Copies a run's summary.json into experiments/baselines/<id>/ without its tables and figures.

`perceptbench compare` and the nightly history read a baseline's metrics, published-vs-ours rows,
claims and provenance only; the tables and chart data (p15 Table III's are 2.6 MB) stay in the run's
own folder. The result is still a valid summary.json (empty `tables`, empty `figures` lists).

  scripts/make_baseline.py [--allow-dirty] RUN_OUT/ID [BASELINES_DIR, default experiments/baselines]

--allow-dirty accepts a run whose binary was built from a tree with uncommitted changes (tests only:
a committed baseline must name the commit that made it).
"""
import json
import os
import sys


def main():
    args = sys.argv[1:]
    allow_dirty = "--allow-dirty" in args
    args = [a for a in args if a != "--allow-dirty"]
    if len(args) not in (1, 2):
        sys.exit(__doc__)
    run_dir = args[0].rstrip("/")
    baselines = args[1] if len(args) == 2 else os.path.join(os.path.dirname(__file__), "..",
                                                                     "experiments", "baselines")
    src = os.path.join(run_dir, "summary.json")
    try:
        with open(src) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        print(f"make_baseline: {src}: {e}", file=sys.stderr)
        sys.exit(2)
    if not allow_dirty and summary.get("provenance", {}).get("git", {}).get("dirty"):
        print(f"make_baseline: {src}: the run's binary was built from a dirty tree; commit first", file=sys.stderr)
        sys.exit(2)
    summary["tables"] = []
    summary["figures"] = {"confusion_matrices": [], "line_charts": [], "bar_charts": []}
    out_dir = os.path.join(baselines, summary["id"])
    os.makedirs(out_dir, exist_ok=True)
    out = os.path.join(out_dir, "summary.json")
    tmp = out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(summary, f, indent=2, sort_keys=True)
        f.write("\n")
    os.replace(tmp, out)
    print(f"make_baseline: {out} ({os.path.getsize(out)} bytes)")


if __name__ == "__main__":
    main()
