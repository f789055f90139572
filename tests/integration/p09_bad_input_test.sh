#!/usr/bin/env bash
# Bad input of the p09_milp_search family through the real CLI (issue 23): n or m < 1, R_min < 1, an
# unknown mode, solver or schedule, a solve cap <= 0 and objects that cannot be placed min_object_spacing_m
# apart each exit 2 with one "error: " line naming the file (file:line:col for keys of the file) and
# the key. A valid base file (n = 3, m = 1, the DP) exits 0, so each refusal is the edit's doing.
# Usage: p09_bad_input_test.sh PERCEPTBENCH_BINARY SOURCE_ROOT
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
setup_sanity_test "$@"

scratch=$(mktemp -d "${TMPDIR:-/tmp}/pb_p09_bad.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"

# base KEYS METHODS: a small p09 file with the family keys KEYS and the method list METHODS.
base() {
  cat <<EOT
id: p09_bad
title: "p09 bad input base"
task: p09_milp_search
paper: {citation: "none"}
seed: 9
$1
methods:
$2
EOT
}
dp_methods='  - {name: p09_dp}'
write() { printf '%s\n' "$2" >"$scratch/$1.yaml"; echo "$scratch/$1.yaml"; }
run_file() { "$PB" run "$1" --out "$scratch/out" --progress quiet; }

# refused NAME KEY TEXT: the file NAME.yaml with TEXT exits 2, one stderr line, naming the file
# (with line:col when WANT_LINE is set) and KEY.
refused() {
  local name=$1 key=$2 file rc=0
  file=$(write "$name" "$3")
  run_file "$file" >"$scratch/stdout" 2>"$scratch/stderr" || rc=$?
  [ "$rc" -eq 2 ] || { cat "$scratch/stderr" >&2; fail "$name: exit $rc, expected 2"; }
  [ "$(wc -l <"$scratch/stderr")" -eq 1 ] || { cat "$scratch/stderr" >&2; fail "$name: not one stderr line"; }
  grep -q '^error: ' "$scratch/stderr" || { cat "$scratch/stderr" >&2; fail "$name: no 'error: ' line"; }
  grep -qF "$name.yaml" "$scratch/stderr" || { cat "$scratch/stderr" >&2; fail "$name: file not named"; }
  if [ -n "${WANT_LINE:-}" ]; then
    grep -qE "$name\.yaml:[0-9]+:[0-9]+" "$scratch/stderr" || { cat "$scratch/stderr" >&2; fail "$name: no file:line:col"; }
  fi
  grep -qF "$key" "$scratch/stderr" || { cat "$scratch/stderr" >&2; fail "$name: key '$key' not named"; }
}

ok=$(write ok "$(base 'mode: solve_time
objects: [3]
viewpoints: [1]
worlds_per_config: 1' "$dp_methods")")
expect_exit 0 "valid base file" run_file "$ok"

WANT_LINE=1 refused zero_objects objects "$(base 'mode: solve_time
objects: [0]
viewpoints: [1]' "$dp_methods")"
WANT_LINE=1 refused zero_viewpoints viewpoints "$(base 'mode: solve_time
objects: [3]
viewpoints: [0]' "$dp_methods")"
WANT_LINE=1 refused zero_r_min r_min "$(base 'mode: solve_time
objects: [3]
viewpoints: [1]
r_min: [0]' "$dp_methods")"
WANT_LINE=1 refused unknown_mode mode "$(base 'mode: fastest
objects: [3]
viewpoints: [1]' "$dp_methods")"
WANT_LINE=1 refused unknown_schedule schedule "$(base 'mode: iterative
objects: [3]
viewpoints: [1]
t_max_fractions: [0.5]' '  - {name: p09_iterative, params: {schedule: sideways}}')"
WANT_LINE=1 refused zero_cap time_limit_s "$(base 'mode: solve_time
objects: [3]
viewpoints: [1]' '  - {name: p09_milp7_glpk, params: {time_limit_s: 0}}')"
WANT_LINE=1 refused unknown_solver solver "$(base 'mode: iterative
objects: [3]
viewpoints: [1]
t_max_fractions: [0.5]' '  - {name: p09_iterative, params: {solver: gurobi}}')"
WANT_LINE=1 refused crowded min_object_spacing_m "$(base 'mode: solve_time
objects: [7]
viewpoints: [1]
world: {min_object_spacing_m: 30}' "$dp_methods")"
echo "p09 bad input: 8 refusals, exit 2 each, the key named"
