#!/usr/bin/env bash
# Set-up (scripts/setup.sh), then the default suite: every experiment under experiments/ on the
# built-in procedural CAD library, written to reports/out/ with index.html. `--quick` is the default
# (under 10 minutes on 2 cores); pass --full for the full-size configurations.
# Usage: scripts/run.sh [--full] [extra `perceptbench run` flags, e.g. --threads 2]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${PB_BUILD_DIR:-$root/build}
quick=--quick
args=()
for a in "$@"; do
  if [ "$a" = "--full" ]; then quick=""; else args+=("$a"); fi
done
"$root/scripts/setup.sh" "$build"
export LP_NUM_THREADS=${LP_NUM_THREADS:-0}
cd "$root"
start=$(date +%s)
"$build/experiments/perceptbench" run --all $quick --out "$root/reports/out" --threads "$(nproc)" "${args[@]}"
echo "run: default suite finished in $(( $(date +%s) - start )) s"
