#!/usr/bin/env bash
# Sharding on a plain multi-core box, through the CLI only: the quick sanity experiment run as
# `--shard I/3` (three processes at once with GNU parallel when installed, else one after another)
# and `perceptbench merge` must give the unsharded run's results.csv (time_ms.* columns aside); the
# Slurm array variables select the same shard as --shard; merge refuses a missing and a duplicated
# shard (exit 2, naming the shard); a bad --shard and an experiment file with an unknown key exit 2,
# the latter with file:line:col. PB_NO_PARALLEL=1 forces the loop.
# Usage: shard_merge_cli_test.sh PERCEPTBENCH_BINARY SOURCE_ROOT
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
setup_sanity_test "$@"

scratch=$(mktemp -d "${TMPDIR:-/tmp}/pb_shard_test.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
export PB experiment scratch

# 1. Unsharded reference, then the three shards.
expect_exit 0 "unsharded run" "$PB" run "$experiment" --quick --out "$scratch/unsharded" --progress quiet
if [ "${PB_NO_PARALLEL:-0}" != 1 ] && command -v parallel >/dev/null && parallel --version 2>/dev/null | grep -q 'GNU parallel'; then
  runner="GNU parallel"
  expect_exit 0 "shards with GNU parallel" parallel --will-cite --halt now,fail=1 -j 3 \
    '"$PB" run "$experiment" --quick --out "$scratch/shards" --shard {}/3 --progress quiet' ::: 0 1 2
else
  runner="a loop"
  for i in 0 1 2; do
    expect_exit 0 "shard $i/3" "$PB" run "$experiment" --quick --out "$scratch/shards" --shard "$i/3" --progress quiet
  done
fi
for i in 0 1 2; do
  [ -f "shards/$id/shard_${i}_of_3/run.json" ] || fail "shard $i/3 wrote no shards/$id/shard_${i}_of_3/run.json"
done
[ ! -e "shards/$id/results.csv" ] || fail "a shard run wrote an unsharded results.csv"

expect_exit 0 "merge" "$PB" merge "$scratch/shards" --out "$scratch/merged"
expect_same_results "$scratch/merged/$id/results.csv" "$scratch/unsharded/$id/results.csv"
[ -f "merged/$id/summary.json" ] && [ -f "merged/$id/report.html" ] || fail "merge wrote no summary.json/report.html"

# 2. SLURM_ARRAY_TASK_ID/COUNT (offset by SLURM_ARRAY_TASK_MIN) pick the same trials as --shard 1/3.
trial_ids() { tr -d ' \n' <"$1" | grep -o '"trial_ids":\[[^]]*\]'; }
expect_exit 0 "shard from Slurm variables" env SLURM_ARRAY_TASK_ID=6 SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_MIN=5 \
  "$PB" run "$experiment" --quick --out "$scratch/env" --progress quiet
[ -f "env/$id/shard_1_of_3/run.json" ] || fail "SLURM_ARRAY_TASK_ID=6 MIN=5 COUNT=3 did not run shard 1/3: $(ls -R env)"
[ "$(trial_ids "env/$id/shard_1_of_3/run.json")" = "$(trial_ids "shards/$id/shard_1_of_3/run.json")" ] ||
  fail "the Slurm-variable shard and --shard 1/3 hold different trials"

# 3. Merge refusals: a missing shard, a duplicated shard.
mkdir -p missing/$id
cp -r "shards/$id/shard_0_of_3" "shards/$id/shard_2_of_3" "missing/$id/"
expect_exit 2 "merge with shard 1/3 missing" "$PB" merge "$scratch/missing" --out "$scratch/merged_missing"
expect_output_has "missing-shard message" "shard 1/3 is missing"
[ ! -e "merged_missing/$id/results.csv" ] || fail "a refused merge wrote results.csv"

mkdir -p again/$id
cp -r "shards/$id/shard_2_of_3" "again/$id/"
expect_exit 2 "merge with shard 2/3 twice" "$PB" merge "$scratch/shards" "$scratch/again" --out "$scratch/merged_dup"
expect_output_has "duplicate-shard message" "shard 2/3 appears twice"
[ ! -e "merged_dup/$id/results.csv" ] || fail "a refused merge wrote results.csv"

# 4. Bad input before any work: an out-of-range --shard, an unknown key (reported at its line:col).
expect_exit 2 "--shard 3/3" "$PB" run "$experiment" --quick --out "$scratch/bad_shard" --shard 3/3 --progress quiet
expect_output_has "bad --shard message" "--shard"

bad=$scratch/bad_key.yaml
awk '{ print } /^  depth_tolerance_mm:/ { print "  depth_tolerence_mm: 0.5"; line = NR + 1 } END { if (!line) exit 1 }' \
  "$experiment" >"$bad" || fail "$experiment has no checks.depth_tolerance_mm line to plant a typo next to"
bad_line=$(grep -n '^  depth_tolerence_mm:' "$bad" | cut -d: -f1)
expect_exit 2 "unknown key" "$PB" run "$bad" --quick --out "$scratch/bad_out" --progress quiet
expect_output_has "unknown-key message" "$bad:$bad_line:3:"
expect_output_has "unknown-key message" "depth_tolerence_mm"
[ ! -e "bad_out/$id" ] || fail "a rejected experiment file still produced output in bad_out/$id"

echo "PASS: 3 shards ($runner) + merge == unsharded; Slurm variables == --shard; merge refuses missing/duplicate shards; bad --shard and unknown key exit 2"
