#!/usr/bin/env bash
# Set-up (scripts/setup.sh, building only the perceptbench CLI: tests, fuzzers and benchmarks are
# scripts/test.sh's and nightly's), then the default suite: every experiment under experiments/ at
# `--size default` (each file's default: overrides: numbers that mean something, <= 20 minutes on 2
# cores), written to reports/out/ with index.html. --quick runs the CI smoke sizes (about a minute; not
# comparable with the papers), --full the papers' sizes (what scripts/nightly.sh runs, hours).
# The files run as one lane per core (--lanes N, default nproc): N `perceptbench run FILE...
# --threads 1` processes at once into one output root, the files split by scripts/suite_lanes.py
# (longest expected first), then `perceptbench index`. One --threads N process leaves a core idle
# whenever a file has fewer ready trials than threads (serial training, a long last trial); results
# do not depend on the split. --lanes 1 (or --threads N) runs one `run --all` process of N threads.
# Usage: scripts/run.sh [--quick|--full] [--lanes N] [extra `perceptbench run` flags, e.g. --resume]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${PB_BUILD_DIR:-$root/build}
out=$root/reports/out
size=default
lanes=$(nproc)
threads_given=0
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --full) size=full ;;
    --quick) size=quick ;;
    --lanes)
      [ $# -ge 2 ] && [[ "$2" =~ ^[1-9][0-9]*$ ]] || { echo "error: run.sh: --lanes needs a whole number >= 1" >&2; exit 2; }
      lanes=$2
      shift ;;
    --threads|--threads=*) lanes=1; threads_given=1; args+=("$1") ;;  # one process of N threads
    *) args+=("$1") ;;
  esac
  shift
done
PB_BUILD_TARGETS=perceptbench "$root/scripts/setup.sh" "$build"
export LP_NUM_THREADS=${LP_NUM_THREADS:-0}
cd "$root"
start=$(date +%s)
status=0
pb="$build/experiments/perceptbench"
if [ "$lanes" -eq 1 ]; then
  threads=()
  [ "$threads_given" -eq 1 ] || threads=(--threads "$(nproc)")
  "$pb" run --all --size "$size" --out "$out" "${threads[@]}" "${args[@]}" || status=$?
else
  # Each lane's log goes to $out/lane-K.log and its summary lines to the terminal. Background jobs of
  # a script ignore Ctrl-C, so the trap passes it on as SIGTERM (perceptbench stops after the trials
  # in flight; finished trials stay stored for --resume).
  mkdir -p "$out"
  pids=()
  trap 'kill -TERM "${pids[@]}" 2>/dev/null; wait; echo "run: interrupted; rerun with --resume to continue" >&2; exit 130' INT TERM
  k=0
  while IFS=$'\t' read -r -a files; do
    k=$((k + 1))
    [ ${#files[@]} -gt 0 ] || continue
    echo "run: lane $k of $lanes: ${#files[@]} files, log $out/lane-$k.log"
    ( code=0
      "$pb" run "${files[@]}" --size "$size" --out "$out" --threads 1 --progress quiet "${args[@]}" \
        > "$out/lane-$k.log" 2>&1 || code=$?
      grep -E "trials \(|first failure|every trial was skipped|interrupted" "$out/lane-$k.log" || true
      exit $code ) &
    pids+=($!)
  done < <(python3 "$root/scripts/suite_lanes.py" "$lanes")
  for p in "${pids[@]}"; do
    wait "$p" || status=$?
  done
  "$pb" index "$out" > /dev/null || status=$?
fi
echo "run: $size suite finished in $(( $(date +%s) - start )) s (exit $status)"
if [ -f "$out/index.html" ]; then
  echo "run: the dashboard is $out/index.html"
  echo "run: open it in a browser: xdg-open $out/index.html   (or file://$out/index.html; it needs no server)"
fi
exit $status
