#!/usr/bin/env bash
# Nightly: every experiment (the nightly suite: the papers' tables and every study, head-to-head
# example and sanity check beside them) at size `default`, regression verdict against experiments/baselines/ (made
# at that size), history append, longer fuzzing. The full size does not fit a night on 2 cores (p15
# Table II alone takes ~58 min); full-size runs go through the Slurm array (scripts/slurm_submit.sh,
# experiments/baselines/README.md).
# Usage: scripts/nightly.sh [OUT_DIR]   (default reports/nightly/<UTC date>).
# Exit 1 on a regression, on an experiment without a baseline or on a fuzzer crash.
# Environment [default]:
#   PB_NIGHTLY_SIZE          run size [default]; the baselines must be of the same size
#   PB_NIGHTLY_EXPERIMENTS   experiment files or ids, space-separated [every file: --all --suite nightly]
#   PB_NIGHTLY_BASELINES     baseline folder [experiments/baselines]
#   PB_NIGHTLY_HISTORY       history CSV the night's metrics are appended to [reports/nightly/history.csv]
#   PB_NIGHTLY_BUILD         1: build first with scripts/setup.sh (benchmarks included); 0: use the
#                            existing binary ($PERCEPTBENCH, else $PB_BUILD_DIR/experiments/perceptbench) [1]
#   PB_NIGHTLY_FUZZ_SECONDS  fuzzing time per fuzzer, 0 = no fuzzing [600]
#   PB_NIGHTLY_THREADS       threads of the run [nproc]
#   PB_NIGHTLY_COMPARE_FLAGS extra flags of `perceptbench compare`, e.g. "--timing-ratio 2" [none]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${PB_BUILD_DIR:-$root/build}
out=${1:-$root/reports/nightly/$(date -u +%Y-%m-%d)}
size=${PB_NIGHTLY_SIZE:-default}
baselines=${PB_NIGHTLY_BASELINES:-$root/experiments/baselines}
history=${PB_NIGHTLY_HISTORY:-$root/reports/nightly/history.csv}
if [ "${PB_NIGHTLY_BUILD:-1}" != 0 ]; then
  # The default build leaves the Google Benchmark targets out (no test runs them); nightly builds them too.
  PB_CMAKE_ARGS="-DPB_BUILD_BENCHMARKS=ON ${PB_CMAKE_ARGS:-}" "$root/scripts/setup.sh" "$build"
fi
export LP_NUM_THREADS=${LP_NUM_THREADS:-0}
pb=${PERCEPTBENCH:-$build/experiments/perceptbench}
read -r -a experiments <<<"${PB_NIGHTLY_EXPERIMENTS:---all --suite nightly}"
status=0
"$pb" run "${experiments[@]}" --size "$size" --out "$out" --threads "${PB_NIGHTLY_THREADS:-$(nproc)}" \
  --progress log || status=$?
# compare exits 1 on a regression and on an experiment of the run without a baseline (NO BASELINE).
read -r -a compare_flags <<<"${PB_NIGHTLY_COMPARE_FLAGS:-}"
"$pb" compare "$baselines" "$out" --history "$history" "${compare_flags[@]}" || status=1
# Longer fuzzing than the suite's 20 s smoke runs.
fuzz_seconds=${PB_NIGHTLY_FUZZ_SECONDS:-600}
for fuzzer in "$build"/tests/fuzz/bin/*; do
  [ "$fuzz_seconds" -gt 0 ] && [ -x "$fuzzer" ] || continue
  name=$(basename "$fuzzer")
  corpus="$build/tests/fuzz/${name}_corpus"
  mkdir -p "$corpus" "$out/fuzz"
  echo "nightly: fuzzing $name for ${fuzz_seconds} s"
  PB_FUZZ_CORPUS="$corpus" "$fuzzer" -max_total_time="$fuzz_seconds" -rss_limit_mb=2560 -timeout=25 -detect_leaks=0 \
    -artifact_prefix="$out/fuzz/$name-" "$corpus" > "$out/fuzz/$name.log" 2>&1 || { echo "nightly: $name found a crash (see $out/fuzz)"; status=1; }
done
echo "nightly: $out (exit $status)"
exit $status
