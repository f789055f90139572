#!/usr/bin/env bash
# The default suite's lanes (scripts/run.sh): scripts/suite_lanes.py puts every experiment file in
# exactly one lane, longest expected first into the lightest lane, the same split on every call; two
# `perceptbench run FILE --threads 1` processes at once into one output root give the rows of one
# `--threads 2` run (time_ms.* columns aside), and `perceptbench index` lists both experiments; index
# of a root without experiment folders exits 2. run.sh refuses a bad --lanes with exit 2.
# Usage: suite_lanes_test.sh PERCEPTBENCH_BINARY SOURCE_ROOT
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
setup_sanity_test "$@"

scratch=$(mktemp -d "${TMPDIR:-/tmp}/pb_lanes_test.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"

# 1. The split: every file once, deterministic, balanced by LPT on the baselines' core-seconds.
lanes=$(python3 "$root/scripts/suite_lanes.py" 2)
[ "$(printf '%s\n' "$lanes" | wc -l)" -eq 2 ] || fail "suite_lanes.py 2 printed $(printf '%s\n' "$lanes" | wc -l) lines"
[ "$lanes" = "$(python3 "$root/scripts/suite_lanes.py" 2)" ] || fail "two calls gave different splits"
listed=$(printf '%s\n' "$lanes" | tr '\t' '\n' | sed '/^$/d' | sort)
expected=$(ls "$root"/experiments/*/*.yaml | grep -v '/baselines/' | xargs -n1 realpath | sort)
[ "$listed" = "$expected" ] || fail "the lanes do not hold every experiment file exactly once:
$(diff <(echo "$listed") <(echo "$expected") || true)"
# A hand-made set: costs 5, 4, 3, 3 (s x threads) and one file without a baseline (120) on 2 lanes.
mkdir -p fake/a fake/baselines
for spec in e5:5 e4:4 e3a:3 e3b:3 enone:0; do
  name=${spec%%:*}; cost=${spec##*:}
  printf 'id: %s\n' "$name" > "fake/a/$name.yaml"
  [ "$cost" -eq 0 ] && continue
  mkdir -p "fake/baselines/$name"
  printf '{"provenance": {"run": {"started_utc": "2026-01-01T00:00:00Z", "finished_utc": "2026-01-01T00:00:0%sZ", "threads": 1}}}\n' \
    "$cost" > "fake/baselines/$name/summary.json"
done
split=$(python3 "$root/scripts/suite_lanes.py" 2 --experiments fake | sed "s#$scratch/fake/a/##g; s#\.yaml##g")
[ "$split" = "$(printf 'enone\ne5\te4\te3a\te3b')" ] || fail "LPT split of the hand-made set: got
$split"
expect_exit 2 "suite_lanes.py 0" python3 "$root/scripts/suite_lanes.py" 0

# 2. Two single-threaded lanes into one root = one two-threaded run; then the index.
other=$root/experiments/sanity/vfh_baseline_classification.yaml
other_id=sanity_vfh_baseline_classification
expect_exit 0 "one --threads 2 run" "$PB" run "$experiment" "$other" --quick --threads 2 --out "$scratch/one" --progress quiet
"$PB" run "$experiment" --quick --threads 1 --out "$scratch/lanes" --progress quiet > lane1.log 2>&1 &
p1=$!
"$PB" run "$other" --quick --threads 1 --out "$scratch/lanes" --progress quiet > lane2.log 2>&1 &
p2=$!
wait "$p1" || fail "lane 1 failed: $(cat lane1.log)"
wait "$p2" || fail "lane 2 failed: $(cat lane2.log)"
expect_same_results "$scratch/lanes/$id/results.csv" "$scratch/one/$id/results.csv"
expect_same_results "$scratch/lanes/$other_id/results.csv" "$scratch/one/$other_id/results.csv"
rm -f lanes/index.html
expect_exit 0 "index" "$PB" index "$scratch/lanes"
for e in "$id" "$other_id"; do
  grep -q "$e" lanes/index.html || fail "index.html does not list $e"
done
mkdir -p empty
expect_exit 2 "index of a root without experiments" "$PB" index "$scratch/empty"
expect_output_has "index message" "no experiment folder"

# 3. run.sh's argument check (before any build or run).
expect_exit 2 "run.sh --lanes 0" bash "$root/scripts/run.sh" --lanes 0
expect_exit 2 "run.sh --lanes without a number" bash "$root/scripts/run.sh" --lanes
echo "PASS: suite lanes"
