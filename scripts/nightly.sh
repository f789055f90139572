#!/usr/bin/env bash
# Nightly: full-size suite, regression verdict against experiments/baselines/, history append.
# Usage: scripts/nightly.sh [OUT_DIR]   (default reports/nightly/<UTC date>). Exit 1 on a regression.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${PB_BUILD_DIR:-$root/build}
out=${1:-$root/reports/nightly/$(date -u +%Y-%m-%d)}
"$root/scripts/setup.sh" "$build"
export LP_NUM_THREADS=${LP_NUM_THREADS:-0}
pb="$build/experiments/perceptbench"
status=0
"$pb" run --all --out "$out" --threads "$(nproc)" --progress log || status=$?
if [ -d "$root/experiments/baselines" ]; then
  "$pb" compare "$root/experiments/baselines" "$out" --history "$root/reports/nightly/history.csv" || status=1
fi
echo "nightly: $out (exit $status)"
exit $status
