#!/usr/bin/env python3
"""Every experiment file has a regression baseline, and every baseline belongs to an experiment file.

Experiment files are experiments/<folder>/*.yaml with a top-level `id:` (the folders baselines/,
families/, ... hold none); a baseline is experiments/baselines/<id>/summary.json of a default-size run
(experiments/baselines/README.md). Nightly fails with NO BASELINE for a file without one; this check
finds it at test time instead of the next night.

  scripts/check_baselines.py [SOURCE_ROOT]
"""
import glob
import json
import os
import re
import sys


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    experiments = os.path.join(root, "experiments")
    ids = {}
    for path in sorted(glob.glob(os.path.join(experiments, "*", "*.yaml"))):
        with open(path) as f:
            match = re.search(r"^id:\s*['\"]?([A-Za-z0-9_]+)", f.read(), re.M)
        if match:
            ids[match.group(1)] = os.path.relpath(path, root)
    baselines = os.path.join(experiments, "baselines")
    have = {d for d in os.listdir(baselines) if os.path.isfile(os.path.join(baselines, d, "summary.json"))}
    problems = []
    for exp_id, path in sorted(ids.items()):
        if exp_id not in have:
            problems.append(f"{path}: experiment {exp_id} has no baseline (scripts/make_baseline.py, "
                            "experiments/baselines/README.md)")
            continue
        with open(os.path.join(baselines, exp_id, "summary.json")) as f:
            summary = json.load(f)
        size = summary.get("provenance", {}).get("run", {}).get("size")
        if size != "default":
            problems.append(f"experiments/baselines/{exp_id}: run size {size!r}, expected 'default'")
        if summary.get("provenance", {}).get("git", {}).get("dirty"):
            problems.append(f"experiments/baselines/{exp_id}: made by a binary built from a dirty tree")
    for stale in sorted(have - set(ids)):
        problems.append(f"experiments/baselines/{stale}: no experiment file has this id")
    for p in problems:
        print(p, file=sys.stderr)
    print(f"check_baselines: {len(ids)} experiment files, {len(have)} baselines, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
