#!/usr/bin/env python3
"""Compares the results.csv files of two perceptbench output roots, ignoring timing columns.

Usage: scripts/same_results.py [--ignore COLUMN[,COLUMN...]] BASE_ROOT NEW_ROOT
  BASE_ROOT, NEW_ROOT: folders holding <experiment id>/results.csv (what `perceptbench run --out` writes).
  --ignore: columns left out on both sides, for a deliberate change of those columns (e.g. a column
            renamed or turned into an artifact path: --ignore picture_png,picture).

Two results are the same when both roots hold the same experiments and, per experiment, the same
columns apart from `time_ms.*` and the same rows (sorted by trial id and method) with equal cells.
Prints one line per experiment ("same" or what differs: missing experiment, columns, first differing
row and cell) and a closing "N same, M differ" line. Exit 0 when every experiment is the same, 1 when
any differs, 2 on bad arguments.
"""
import csv
import os
import sys

TIMING_PREFIX = "time_ms."


def read_results(path, ignored=frozenset()):
    """Returns (columns without timings and `ignored`, rows as dicts keyed by those columns) of one results.csv."""
    csv.field_size_limit(1 << 30)  # cells may hold whole files (base64 pictures of older outputs)
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        columns = [c for c in (reader.fieldnames or []) if not c.startswith(TIMING_PREFIX) and c not in ignored]
        rows = [{c: row.get(c, "") for c in columns} for row in reader]
    rows.sort(key=lambda r: (r.get("trial_id", ""), r.get("method", "")))
    return columns, rows


def experiments(root):
    """Experiment ids under `root` that have a results.csv."""
    return sorted(d for d in os.listdir(root) if os.path.isfile(os.path.join(root, d, "results.csv")))


def compare_one(base_csv, new_csv, ignored=frozenset()):
    """Returns None when the two files hold the same results, else a one-line reason."""
    base_cols, base_rows = read_results(base_csv, ignored)
    new_cols, new_rows = read_results(new_csv, ignored)
    if set(base_cols) != set(new_cols):
        only_base = sorted(set(base_cols) - set(new_cols))
        only_new = sorted(set(new_cols) - set(base_cols))
        return f"columns differ: only in base {only_base}, only in new {only_new}"
    if len(base_rows) != len(new_rows):
        return f"row count differs: {len(base_rows)} vs {len(new_rows)}"
    for b, n in zip(base_rows, new_rows):
        for c in base_cols:
            if b[c] != n[c]:
                return f"trial {b.get('trial_id')} method {b.get('method')}: {c} = {b[c]!r} vs {n[c]!r}"
    return None


def main(argv):
    ignored = frozenset()
    if len(argv) >= 3 and argv[1] == "--ignore":
        ignored = frozenset(c for c in argv[2].split(",") if c)
        argv = argv[:1] + argv[3:]
    if len(argv) != 3 or not all(os.path.isdir(a) for a in argv[1:]):
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    base_root, new_root = argv[1], argv[2]
    base_ids, new_ids = experiments(base_root), experiments(new_root)
    same = differ = 0
    for eid in sorted(set(base_ids) | set(new_ids)):
        if eid not in new_ids or eid not in base_ids:
            print(f"{eid}: only in {'base' if eid in base_ids else 'new'}")
            differ += 1
            continue
        reason = compare_one(os.path.join(base_root, eid, "results.csv"), os.path.join(new_root, eid, "results.csv"),
                             ignored)
        if reason is None:
            print(f"{eid}: same")
            same += 1
        else:
            print(f"{eid}: {reason}")
            differ += 1
    ignoring = f" (ignoring {','.join(sorted(ignored))})" if ignored else ""
    print(f"same_results: {same} same, {differ} differ{ignoring}")
    return 0 if differ == 0 and same > 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
