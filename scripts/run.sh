#!/usr/bin/env bash
# Set-up (scripts/setup.sh, building only the perceptbench CLI: tests, fuzzers and benchmarks are
# scripts/test.sh's and nightly's), then the default suite: the papers' tables, figures and claims
# (every experiment file without `suite: nightly`) at `--size default` (each file's default: overrides:
# numbers that mean something, <= 20 minutes on 2 cores), written to reports/out/ with index.html. --quick runs the CI smoke sizes (about a minute; not
# comparable with the papers), --full the papers' sizes (what scripts/nightly.sh runs, hours).
# Usage: scripts/run.sh [--quick|--full] [extra `perceptbench run` flags, e.g. --threads 2]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${PB_BUILD_DIR:-$root/build}
out=$root/reports/out
size=default
args=()
for a in "$@"; do
  case "$a" in
    --full) size=full ;;
    --quick) size=quick ;;
    *) args+=("$a") ;;
  esac
done
PB_BUILD_TARGETS=perceptbench "$root/scripts/setup.sh" "$build"
export LP_NUM_THREADS=${LP_NUM_THREADS:-0}
cd "$root"
start=$(date +%s)
status=0
"$build/experiments/perceptbench" run --all --size "$size" --out "$out" --threads "$(nproc)" "${args[@]}" || status=$?
echo "run: $size suite finished in $(( $(date +%s) - start )) s (exit $status)"
if [ -f "$out/index.html" ]; then
  echo "run: the dashboard is $out/index.html"
  echo "run: open it in a browser: xdg-open $out/index.html   (or file://$out/index.html; it needs no server)"
fi
exit $status
