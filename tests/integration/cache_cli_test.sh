#!/usr/bin/env bash
# The render cache through the real CLI: a quick run fills <out>/.cache; `cache stats` reports the
# entries and bytes a directory walk finds; `run --cache-max-size` keeps the cache within the cap;
# `cache prune --all` empties it and a rerun, served by a cold cache, gives the same results; bad sizes,
# ages and a folder that is not a cache exit 2 with one line; --help documents every option.
# Usage: cache_cli_test.sh PERCEPTBENCH_BINARY SOURCE_ROOT
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
setup_sanity_test "$@"
experiment=$root/experiments/sanity/vfh_baseline_classification.yaml  # renders through the cache
id=sanity_vfh_baseline_classification
unset PERCEPTBENCH_CACHE_MAX

scratch=$(mktemp -d "${TMPDIR:-/tmp}/pb_cache_test.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"

# Entries and bytes of the *.blob files under $1, by find.
walk_entries() { find "$1" -name '*.blob' -type f | wc -l | tr -d ' '; }
walk_bytes() { find "$1" -name '*.blob' -type f -printf '%s\n' | awk '{ s += $1 } END { printf "%d\n", s }'; }
# The "entries" count and the byte count of `cache stats` output $1.
stats_entries() { awk '$1 == "entries" { print $2 }' <<<"$1"; }
stats_bytes() { sed -n 's/^  size .*(\([0-9]*\) bytes)$/\1/p' <<<"$1"; }

# 1. Help.
expect_exit 0 "cache --help" "$PB" cache --help
expect_output_has "cache --help lists stats" "stats"
expect_output_has "cache --help lists prune" "prune"
expect_exit 0 "cache prune --help" "$PB" cache prune --help
for option in --max-size --older-than --all; do expect_output_has "prune --help documents $option" "$option"; done
expect_exit 0 "run --help" "$PB" run --help
expect_output_has "run --help documents --cache-max-size" "--cache-max-size"
expect_output_has "run --help names the environment variable" "PERCEPTBENCH_CACHE_MAX"

# 2. A run fills the cache; stats agree with a walk.
expect_exit 0 "first run" "$PB" run "$experiment" --quick --out "$scratch/a" --progress quiet --threads 1
cache=$scratch/a/.cache
[ -f "$cache/CACHEDIR.TAG" ] || fail "$cache: no CACHEDIR.TAG"
entries=$(walk_entries "$cache")
bytes=$(walk_bytes "$cache")
[ "$entries" -ge 4 ] || fail "$cache: only $entries entries after a run"
expect_exit 0 "cache stats" "$PB" cache stats "$cache"
[ "$(stats_entries "$LAST_OUTPUT")" = "$entries" ] || fail "stats entries $(stats_entries "$LAST_OUTPUT") != walk $entries"
[ "$(stats_bytes "$LAST_OUTPUT")" = "$bytes" ] || fail "stats bytes $(stats_bytes "$LAST_OUTPUT") != walk $bytes"
expect_output_has "stats splits by kind" "rendered_view"
expect_output_has "stats reports recorded lookups" "misses"

# 3. A cap of half that size holds (one worker: the cache's size estimate is exact).
cap=$((bytes / 2))
expect_exit 0 "capped run" "$PB" run "$experiment" --quick --out "$scratch/b" --progress quiet --threads 1 --cache-max-size "$cap"
capped=$(walk_bytes "$scratch/b/.cache")
[ "$capped" -le "$cap" ] || fail "capped cache holds $capped bytes, cap $cap"
[ "$(walk_entries "$scratch/b/.cache")" -ge 1 ] || fail "the capped cache is empty"
expect_same_results "$scratch/a/$id/results.csv" "$scratch/b/$id/results.csv"
PERCEPTBENCH_CACHE_MAX=$cap expect_exit 0 "capped run through the environment" \
  "$PB" run "$experiment" --quick --out "$scratch/c" --progress quiet --threads 1
[ "$(walk_bytes "$scratch/c/.cache")" -le "$cap" ] || fail "PERCEPTBENCH_CACHE_MAX=$cap did not cap the cache"

# 4. Prune by size, then everything; the emptied cache still works and gives the same results.
expect_exit 0 "prune to a quarter" "$PB" cache prune "$cache" --max-size $((bytes / 4))
[ "$(walk_bytes "$cache")" -le $((bytes / 4)) ] || fail "prune --max-size left $(walk_bytes "$cache") bytes"
expect_exit 0 "prune --older-than" "$PB" cache prune "$cache" --older-than 30d
expect_exit 0 "prune --all" "$PB" cache prune "$cache" --all
[ "$(walk_entries "$cache")" = 0 ] || fail "prune --all left entries"
expect_exit 0 "stats of the empty cache" "$PB" cache stats "$cache"
[ "$(stats_entries "$LAST_OUTPUT")" = 0 ] || fail "stats of an emptied cache: $LAST_OUTPUT"
cp "$scratch/a/$id/results.csv" "$scratch/first_results.csv"
expect_exit 0 "run on the emptied cache" "$PB" run "$experiment" --quick --out "$scratch/a" --progress quiet --threads 1
[ "$(walk_entries "$cache")" = "$entries" ] || fail "the emptied cache refilled to $(walk_entries "$cache") entries, not $entries"
expect_same_results "$scratch/first_results.csv" "$scratch/a/$id/results.csv"

# 5. Bad input: exit 2, one line naming the problem.
expect_exit 2 "prune --max-size 4X" "$PB" cache prune "$cache" --max-size 4X
expect_output_has "bad size is named" "'4X'"
expect_exit 2 "prune --older-than 3y" "$PB" cache prune "$cache" --older-than 3y
expect_exit 2 "stats of a folder that is not a cache" "$PB" cache stats "$scratch/a"
expect_output_has "not-a-cache message" "not a perceptbench cache"
expect_exit 2 "prune of a missing folder" "$PB" cache prune "$scratch/none" --all
expect_exit 2 "run --cache-max-size 0" "$PB" run "$experiment" --quick --out "$scratch/d" --cache-max-size 0
expect_exit 2 "run --cache-max-size lots" "$PB" run "$experiment" --quick --out "$scratch/d" --cache-max-size lots
PERCEPTBENCH_CACHE_MAX=lots expect_exit 2 "PERCEPTBENCH_CACHE_MAX=lots" "$PB" run "$experiment" --quick --out "$scratch/d"
expect_output_has "the variable is named" "PERCEPTBENCH_CACHE_MAX"
[ -d "$scratch/a/$id" ] || fail "the run folder is gone"

echo "PASS: cache stats = walk ($entries entries, $bytes bytes), cap $cap held ($capped bytes), prune to a quarter / --all, rerun identical, bad input exit 2"
