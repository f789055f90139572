#!/usr/bin/env bash
# Set-up (scripts/setup.sh) and the whole test suite through ctest.
# Usage: scripts/test.sh [ctest args...]   e.g. scripts/test.sh -R renderers
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${PB_BUILD_DIR:-$root/build}
"$root/scripts/setup.sh" "$build"
# llvmpipe: fixed thread count for determinism and to avoid the OSMesa exit hang (reference/reliability.md 1.4).
export LP_NUM_THREADS=${LP_NUM_THREADS:-0}
cd "$build"
start=$(date +%s)
ctest --output-on-failure -j "$(nproc)" "$@"
echo "test: suite finished in $(( $(date +%s) - start )) s"
