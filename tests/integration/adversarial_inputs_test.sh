#!/usr/bin/env bash
# Adversarial inputs through the real CLI (issue 18): each must be refused with exit 2 before any work,
# with exactly one line on stderr, "error: ..." (the README's "Adversarial inputs" table counts them).
# Command-line syntax errors (CLI11) are checked for exit 2 only: CLI11 adds a "Run with --help" line.
# Usage: adversarial_inputs_test.sh PERCEPTBENCH_BINARY SOURCE_ROOT
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
setup_sanity_test "$@"

scratch=$(mktemp -d "${TMPDIR:-/tmp}/pb_adversarial.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
count=0
declare -A kinds

# refused KIND WHAT CMD...: CMD must exit 2, print exactly one stderr line starting "error: " and create
# no output folder (out/).
refused() {
  local kind=$1 what=$2
  shift 2
  local rc=0
  "$@" >"$scratch/stdout" 2>"$scratch/stderr" || rc=$?
  [ "$rc" -eq 2 ] || { cat "$scratch/stderr" >&2; fail "$kind: $what: exit $rc, expected 2: $*"; }
  local lines
  lines=$(wc -l <"$scratch/stderr")
  [ "$lines" -eq 1 ] || { cat "$scratch/stderr" >&2; fail "$kind: $what: $lines lines on stderr, expected 1"; }
  grep -q '^error: ' "$scratch/stderr" || { cat "$scratch/stderr" >&2; fail "$kind: $what: no 'error: ' line"; }
  [ ! -e "$scratch/out/adv" ] || fail "$kind: $what: work started (out/adv exists)"
  count=$((count + 1))
  kinds[$kind]=$((${kinds[$kind]:-0} + 1))
}

# A valid classification experiment (planned in milliseconds), with extra text appended.
valid() {
  cat <<'EOF'
id: adv
title: "Adversarial input base"
task: classification
paper: {citation: "none"}
seed: 1
dataset:
  kind: procedural
  categories: [can, box, mug]
  instances_per_category: 3
  train_instances: 1
methods:
  - name: pcl_vfh_nn
EOF
  printf '%s' "${1:-}"
}
# spec NAME TEXT: writes experiment file NAME.yaml with TEXT; prints its path.
spec() {
  printf '%s' "$2" >"$scratch/$1.yaml"
  echo "$scratch/$1.yaml"
}
run_file() { "$PB" run "$1" --out "$scratch/out" --progress quiet "${@:2}"; }

# 1. Experiment files.
ok_spec=$(spec ok "$(valid)")
refused yaml "syntax error" run_file "$(spec syntax "id: [unclosed")"
printf 'id: \001\002\377\376 x\n\000\000\n' >"$scratch/binary.yaml"
refused yaml "binary bytes" run_file "$scratch/binary.yaml"
printf 'id: adv\ntitle: "caf\351"\n' >"$scratch/latin1.yaml"
refused yaml "text that is not UTF-8" run_file "$scratch/latin1.yaml"
refused yaml "empty file" run_file "$(spec empty "")"
refused yaml "a list document" run_file "$(spec list "[1, 2, 3]")"
refused yaml "a second document" run_file "$(spec second "$(valid $'---\nid: other\n')")"
refused yaml "duplicate key" run_file "$(spec dupkey "$(valid $'seed: 2\n')")"
refused yaml "500 levels of nesting" run_file "$(spec deep "$(valid "extra: $(printf '[%.0s' $(seq 500))$(printf ']%.0s' $(seq 500))")")"
refused yaml "alias bomb" run_file "$(spec bomb "$(valid $'a: &a [x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]\nc: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]\nd: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]\ne: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]\nf: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e]\ng: [*f, *f, *f, *f, *f, *f, *f, *f, *f]\n')")"
refused yaml "merge key" run_file "$(spec mergekey "$(valid $'base: &b {x: 1}\nother:\n  <<: *b\n')")"
head -c 1100000 /dev/zero | tr '\0' '#' >"$scratch/huge.yaml"
refused yaml "file over 1 MiB" run_file "$scratch/huge.yaml"
refused spec "unknown key" run_file "$(spec unknown "$(valid $'trails: 5\n')")"
refused spec "wrong type" run_file "$(spec type "$(valid | sed 's/instances_per_category: 3/instances_per_category: four/')")"
refused spec "bad value hidden by quick:" run_file "$(spec quickhidden "$(valid | sed 's/instances_per_category: 3/instances_per_category: four/')"$'\nquick:\n  dataset: {instances_per_category: 3}\n')" --quick
refused spec "bad value in quick:" run_file "$(spec quickbad "$(valid $'quick:\n  dataset: {instances_per_category: -1}\n')")"
refused spec "nan in a number" run_file "$(spec nan "$(valid | sed 's/seed: 1/seed: .nan/')")"
refused spec "300-character id" run_file "$(spec longid "$(valid | sed "s/^id: adv/id: $(printf 'a%.0s' $(seq 300))/")")"
refused spec "id that is not snake_case" run_file "$(spec badid "$(valid | sed 's/^id: adv/id: Bad-Id/')")"
refused spec "unknown task family" run_file "$(spec family "$(valid | sed 's/task: classification/task: nope/')")"
refused spec "unknown method" run_file "$(spec method "$(valid | sed 's/pcl_vfh_nn/no_such_method/')")"
refused spec "repeated category" run_file "$(spec repeat "$(valid | sed 's/\[can, box, mug\]/[can, can, mug]/')")"
refused spec "tolerance on an unknown metric" run_file "$(spec tolerance "$(valid $'tolerances: {no_such_metric: 0.1}\n')")"
refused spec "published value of an unknown metric" run_file "$(spec published "$(valid | sed 's/paper: {citation: "none"}/paper: {citation: none, published: [{quantity: q, value: 1, metric: nope}]}/')")"
refused spec "missing file" run_file "$scratch/no_such.yaml"
refused spec "a folder as the file" run_file "$scratch"

# 2. Run options (on the valid file).
refused options "--seed -1" run_file "$ok_spec" --seed -1
refused options "--seed abc" run_file "$ok_spec" --seed abc
refused options "--shard 3/2" run_file "$ok_spec" --shard 3/2
refused options "more shards than trials" run_file "$ok_spec" --shard 5/1000
refused options "SLURM_ARRAY_TASK_ID=abc" env SLURM_ARRAY_TASK_ID=abc SLURM_ARRAY_TASK_COUNT=2 "$PB" run "$ok_spec" --out "$scratch/out"
refused options "--out ''" "$PB" run "$ok_spec" --out ""
touch "$scratch/a_file"
refused options "--out naming a file" "$PB" run "$ok_spec" --out "$scratch/a_file"
refused options "--out under a file" "$PB" run "$ok_spec" --out "$scratch/a_file/sub"
refused options "no experiment named" "$PB" run --out "$scratch/out"
refused options "unknown experiment id" "$PB" run no_such_experiment --out "$scratch/out"

# 3. merge inputs.
mkdir -p m1/e/shard_0_of_1 m2/e/shard_0_of_1 m3/e/shard_0_of_1 m4/e/shard_0_of_1 m5/nothing
echo '{"id":"x"}' >m1/e/shard_0_of_1/run.json
printf '%s' '{"id":"x","spec_file":"/x.yaml","quick":false,"seed":1,"config_hash":"h","git_commit":"c","shard":{"index":0,"count":"3"},"trial_ids":[],"complete":true}' >m2/e/shard_0_of_1/run.json
printf '%s' '{"id":"../../escape","spec_file":"/x.yaml","quick":false,"seed":1,"config_hash":"h","git_commit":"c","shard":{"index":0,"count":1},"trial_ids":[],"complete":true}' >m3/e/shard_0_of_1/run.json
head -c 3000 /dev/urandom >m4/e/shard_0_of_1/run.json
refused merge "manifest without shard" "$PB" merge m1 --out "$scratch/out"
refused merge "shard.count a string" "$PB" merge m2 --out "$scratch/out"
refused merge "id that is a path" "$PB" merge m3 --out "$scratch/out"
refused merge "binary manifest" "$PB" merge m4 --out "$scratch/out"
refused merge "no shard folders" "$PB" merge m5 --out "$scratch/out"
refused merge "missing folder" "$PB" merge no_such_folder --out "$scratch/out"

# 4. compare inputs.
mkdir -p c1/e c2/e c3
printf '{"schema_version": 1' >c1/e/summary.json
head -c 3000 /dev/urandom >c2/e/summary.json
refused compare "missing NEW" "$PB" compare c3 no_such_run
refused compare "truncated summary.json" "$PB" compare c1 c1
refused compare "binary summary.json" "$PB" compare c2 c2
refused compare "folder without summary.json" "$PB" compare c3 c3

# 5. render inputs.
printf 'ply\nformat ascii 1.0\nelement vertex 99999999999\nend_header\n' >lying.ply
head -c 2000 /dev/urandom >garbage.stl
refused render "missing mesh" "$PB" render --mesh no_such.obj --out "$scratch/out"
refused render "lying PLY header" "$PB" render --mesh lying.ply --out "$scratch/out"
refused render "garbage STL" "$PB" render --mesh garbage.stl --out "$scratch/out"
refused render "unknown category" "$PB" render --model no_such_category --out "$scratch/out"
refused render "empty --out" "$PB" render --model box --out ""

# 6. Command-line syntax (CLI11: exit 2; its message has a second line pointing at --help).
expect_exit 2 "no subcommand" "$PB"
expect_exit 2 "unknown subcommand" "$PB" frobnicate
expect_exit 2 "unknown flag" "$PB" run "$ok_spec" --no-such-flag
expect_exit 2 "--threads 0" "$PB" run "$ok_spec" --threads 0
expect_exit 2 "--progress bogus" "$PB" run "$ok_spec" --progress bogus
syntax=5

# The base file the option, merge and compare cases build on is itself valid: it runs (about 2 s).
expect_exit 0 "the valid base file runs" "$PB" run "$ok_spec" --out "$scratch/valid_out" --progress quiet

for kind in "${!kinds[@]}"; do echo "  $kind: ${kinds[$kind]}"; done | sort
echo "PASS: $count inputs refused with exit 2 and one 'error:' line; $syntax command-line syntax errors exit 2"
