#!/usr/bin/env bash
# A run killed without warning (SIGKILL) and resumed equals the uninterrupted run (issue 18), at 20 kill
# points drawn with a fixed seed from every atomic write of the run: right after a write is in place (a
# trial stored, a render-cache entry, run.json, a report file: the trial boundaries) or half way into
# it (a torn temp file). The kill comes from inside the process at the chosen write
# (PERCEPTBENCH_TEST_KILL_AT_WRITE, datasets/core/atomic_file.cpp), so each point is reproducible.
# Each killed run is resumed with --resume; its results.csv must equal the uninterrupted run's apart
# from the time_ms.* columns, and no temp file may be left in the run folder.
# Experiment: the quick render round trip (5 trials); the 20 kill-and-resume pairs take about 20 s.
# Usage: kill_resume_test.sh PERCEPTBENCH_BINARY SOURCE_ROOT
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
setup_sanity_test "$@"

scratch=$(mktemp -d "${TMPDIR:-/tmp}/pb_kill_test.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
run() { "$PB" run "$experiment" --quick --threads 1 --progress quiet "$@"; }

expect_exit 0 "uninterrupted run" run --out "$scratch/ref"
# Every file of the run was written atomically at least once (run.json twice), so the count of files
# (the folder lock aside) is at most the number of atomic writes: every point below is a real kill.
writes=$(find "$scratch/ref" -type f ! -name .lock | wc -l)
[ "$writes" -ge 10 ] || fail "the uninterrupted run wrote only $writes files"

RANDOM=18  # the seed of the kill points
summary=""
for k in $(seq 1 20); do
  n=$((RANDOM % writes + 1))
  point=$n
  [ $((RANDOM % 2)) -eq 0 ] && point=$n:mid
  out=$scratch/kill_$k
  rc=0
  PERCEPTBENCH_TEST_KILL_AT_WRITE=$point run --out "$out" >"$scratch/kill_$k.log" 2>&1 || rc=$?
  [ "$rc" -eq 137 ] || { cat "$scratch/kill_$k.log" >&2; fail "kill point $k (write $point): exit $rc, expected 137 (SIGKILL)"; }
  expect_exit 0 "resume after kill point $k (write $point)" run --out "$out" --resume
  expect_same_results "$scratch/ref/$id/results.csv" "$out/$id/results.csv"
  left=$(find "$out/$id" -name '*.tmp.*' | head -3)
  [ -z "$left" ] || fail "kill point $k (write $point): temp files left after the resume: $left"
  summary="$summary $point"
  rm -rf "$out"
done
echo "PASS: 20 kill points (atomic write numbers of $writes):$summary"
