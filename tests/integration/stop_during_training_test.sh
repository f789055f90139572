#!/usr/bin/env bash
# Ctrl-C during a long training (issue 18 case 7), through the real CLI: a classification run whose
# training (3888 views rendered at 640 x 480 and described by VFH; about a minute on one core, longer
# than 10 s on any machine this runs on) is signalled 3 s in, while no trial has finished.
#  - First SIGINT: the run says "stopping after the current trials", gives the training up at the next
#    view and exits 130 within a few seconds (the bound, 8 s, checks that it stops, not how fast).
#  - SIGINT then SIGTERM: "stopping now", exit 130.
# Neither leaves a stored trial (the one in flight was cut short), so --resume starts it again.
# Usage: stop_during_training_test.sh PERCEPTBENCH_BINARY SOURCE_ROOT
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
setup_sanity_test "$@"

scratch=$(mktemp -d "${TMPDIR:-/tmp}/pb_stop_test.XXXXXX")
pid=
trap '[ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null; rm -rf "$scratch"' EXIT
spec=$scratch/long_training.yaml
cat >"$spec" <<'EOF'
id: long_training
title: "A classification run whose training takes about a minute"
task: classification
paper: {citation: "none (test configuration)"}
seed: 1
dataset:
  kind: procedural
  categories: [can, box, book, mug, bowl, bottle, cone, torus]
  instances_per_category: 4
  train_instances: 3
train_views: {kind: icosahedron_vertices, level: 2, radius_m: 1.0}
test_views: {kind: icosahedron_vertices, level: 0, radius_m: 1.0}
camera: {width: 640, height: 480}
methods:
  - name: pcl_vfh_nn
EOF
out=$scratch/out
trials=$out/long_training/trials

# now_ms: milliseconds since the epoch.
now_ms() { date +%s%3N; }
# stored_trials: how many trial files the run has stored (0 before trials/ exists).
stored_trials() { find "$trials" -name '*.json' 2>/dev/null | wc -l || true; }

# run_signalled LABEL SIGNAL...: starts the run, waits 3 s, checks that it is still training, sends the
# signals back to back and waits for the exit. Sets rc, elapsed_ms (signal to exit) and err (stderr).
run_signalled() {
  local label=$1
  shift
  err=$scratch/$label.err
  "$PB" run "$spec" --out "$out" --threads 1 --cache none --progress quiet 2>"$err" &
  pid=$!
  sleep 3
  kill -0 "$pid" 2>/dev/null || { cat "$err" >&2; fail "$label: the run ended within 3 s"; }
  local stored
  stored=$(stored_trials)
  [ "$stored" -eq 0 ] || fail "$label: $stored trial(s) finished within 3 s: the training is too short for this test"
  local start
  start=$(now_ms)
  for s in "$@"; do kill -"$s" "$pid"; done
  rc=0
  wait "$pid" || rc=$?
  pid=
  elapsed_ms=$(($(now_ms) - start))
  echo "$label: exit $rc, ${elapsed_ms} ms from the signal to the exit"
}

# 1. One SIGINT during the training.
run_signalled first_signal INT
[ "$rc" -eq 130 ] || { cat "$err" >&2; fail "first SIGINT: exit $rc, expected 130"; }
grep -q "stopping after the current trials" "$err" || { cat "$err" >&2; fail "first SIGINT: no 'stopping after the current trials'"; }
grep -q "interrupted: finished trials are stored" "$err" || { cat "$err" >&2; fail "first SIGINT: no 'interrupted' notice"; }
[ "$elapsed_ms" -lt 8000 ] || fail "first SIGINT: the run took ${elapsed_ms} ms to stop (bound 8000 ms)"
[ "$(stored_trials)" -eq 0 ] || fail "first SIGINT: the trial cut short was stored"
grep -q '"complete": false' "$out/long_training/run.json" || fail "first SIGINT: run.json does not say the run is incomplete"

# 2. A second signal while the first is being honoured stops at once.
run_signalled second_signal INT TERM
[ "$rc" -eq 130 ] || { cat "$err" >&2; fail "SIGINT + SIGTERM: exit $rc, expected 130"; }
grep -q "stopping now" "$err" || { cat "$err" >&2; fail "SIGINT + SIGTERM: no 'stopping now'"; }
[ "$elapsed_ms" -lt 8000 ] || fail "SIGINT + SIGTERM: the run took ${elapsed_ms} ms to stop (bound 8000 ms)"
echo "PASS"
