#!/usr/bin/env bash
# Nightly: full-size suite, regression verdict against experiments/baselines/, history append.
# Usage: scripts/nightly.sh [OUT_DIR]   (default reports/nightly/<UTC date>). Exit 1 on a regression.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${PB_BUILD_DIR:-$root/build}
out=${1:-$root/reports/nightly/$(date -u +%Y-%m-%d)}
# The default build leaves the Google Benchmark targets out (no test runs them); nightly builds them too.
PB_CMAKE_ARGS="-DPB_BUILD_BENCHMARKS=ON ${PB_CMAKE_ARGS:-}" "$root/scripts/setup.sh" "$build"
export LP_NUM_THREADS=${LP_NUM_THREADS:-0}
pb="$build/experiments/perceptbench"
status=0
"$pb" run --all --size full --out "$out" --threads "$(nproc)" --progress log || status=$?
if [ -d "$root/experiments/baselines" ]; then
  "$pb" compare "$root/experiments/baselines" "$out" --history "$root/reports/nightly/history.csv" || status=1
fi
# Longer fuzzing than the suite's 20 s smoke runs (PB_NIGHTLY_FUZZ_SECONDS per target, default 600).
fuzz_seconds=${PB_NIGHTLY_FUZZ_SECONDS:-600}
for fuzzer in "$build"/tests/fuzz/bin/*; do
  [ -x "$fuzzer" ] || continue
  name=$(basename "$fuzzer")
  corpus="$build/tests/fuzz/${name}_corpus"
  mkdir -p "$corpus" "$out/fuzz"
  echo "nightly: fuzzing $name for ${fuzz_seconds} s"
  PB_FUZZ_CORPUS="$corpus" "$fuzzer" -max_total_time="$fuzz_seconds" -rss_limit_mb=2560 -timeout=25 -detect_leaks=0 \
    -artifact_prefix="$out/fuzz/$name-" "$corpus" > "$out/fuzz/$name.log" 2>&1 || { echo "nightly: $name found a crash (see $out/fuzz)"; status=1; }
done
echo "nightly: $out (exit $status)"
exit $status
