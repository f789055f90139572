#!/usr/bin/env bash
# The CLI's exit-code contract: `compare` of identical runs exits 0; a metric moved within its
# tolerance exits 0; a planted regression (one summary.json metric moved past its tolerance in the bad
# direction) exits 1 and names the metric; a missing run exits 2. `--help` on the program and on each
# subcommand exits 0; no subcommand or an unknown one exits 2, and so do an unknown --size and --quick
# beside another --size.
# Usage: cli_exit_codes_test.sh PERCEPTBENCH_BINARY SOURCE_ROOT
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
setup_sanity_test "$@"

scratch=$(mktemp -d "${TMPDIR:-/tmp}/pb_exit_test.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"

# 1. --help everywhere; bad command lines.
expect_exit 0 "perceptbench --help" "$PB" --help
for sub in list run merge compare render; do
  expect_output_has "top-level help lists '$sub'" "$sub"
done
for sub in list run merge compare render; do
  expect_exit 0 "perceptbench $sub --help" "$PB" "$sub" --help
done
expect_exit 0 "run --help" "$PB" run --help
expect_output_has "run --help documents --shard" "--shard"
expect_exit 2 "no subcommand" "$PB"
expect_exit 2 "unknown subcommand" "$PB" frobnicate
expect_exit 2 "unknown flag" "$PB" run "$experiment" --no-such-flag
expect_exit 0 "run --help" "$PB" run --help
expect_output_has "run --help documents --size" "--size"
expect_exit 2 "unknown size" "$PB" run "$experiment" --size medium --out "$scratch/bad_size" --progress quiet
expect_exit 2 "--quick contradicts --size full" "$PB" run "$experiment" --quick --size full --out "$scratch/bad_size"

# 2. One real run, copied: NEW starts identical to BASE.
expect_exit 0 "base run" "$PB" run "$experiment" --quick --out "$scratch/base" --progress quiet
summary=$scratch/base/$id/summary.json
[ -f "$summary" ] || fail "$summary: missing"

# Prints summary.json $1 with the "value" of metric $2 replaced by $3. summary.json is written with
# sorted keys, one per line, so a metric object's "value" line follows its "name" line (layout in
# reports/json_writer.h).
set_metric() {
  awk -v metric="$2" -v value="$3" '
    $0 ~ "\"name\": \"" metric "\"" { in_metric = 1 }
    in_metric && /"value":/ { sub(/"value": *[^,]*/, "\"value\": " value); in_metric = 0; done = 1 }
    { print }
    END { if (!done) exit 1 }
  ' "$1"
}
# Prints metric $2's tolerance and value from summary.json $1 ("tolerance value").
metric_fields() {
  awk -v metric="$2" '
    /^    \{/ { tol = ""; val = ""; hit = 0 }
    $0 ~ "\"name\": \"" metric "\"" { hit = 1 }
    /"tolerance":/ { t = $0; sub(/^[^:]*: */, "", t); sub(/,$/, "", t); tol = t }
    /"value":/ { v = $0; sub(/^[^:]*: */, "", v); sub(/,$/, "", v); val = v }
    /^    \}/ && hit { print tol, val; exit }
  ' "$1"
}
# A copy of the base run with metric $2 set to $3, in folder $1.
planted_copy() {
  rm -rf "$1"
  cp -r "$scratch/base" "$1"
  set_metric "$summary" "$2" "$3" >"$1/$id/summary.json" || fail "no metric $2 in $summary"
  cmp -s "$summary" "$1/$id/summary.json" && fail "planting $2=$3 changed nothing"
  return 0
}

metric=pixel_agreement_min  # higher is better
read -r tolerance value <<<"$(metric_fields "$summary" "$metric")"
[ -n "${tolerance:-}" ] && [ -n "${value:-}" ] || fail "cannot read $metric's tolerance and value from $summary"
within=$(awk -v v="$value" -v t="$tolerance" 'BEGIN { printf "%.10g", v - t / 2 }')
past=$(awk -v v="$value" -v t="$tolerance" 'BEGIN { printf "%.10g", v - 10 * t }')
better=$(awk -v v="$value" -v t="$tolerance" 'BEGIN { printf "%.10g", v + 10 * t }')

expect_exit 0 "compare identical experiment folders" "$PB" compare "$scratch/base/$id" "$scratch/base/$id" --html "$scratch/same.html"
[ -s "$scratch/same.html" ] || fail "compare wrote no $scratch/same.html"
cp -r "$scratch/base" "$scratch/copy"
expect_exit 0 "compare identical output roots" "$PB" compare "$scratch/base" "$scratch/copy"
[ -s "$scratch/copy/compare.html" ] || fail "compare wrote no compare.html beside NEW ($scratch/copy)"
expect_exit 0 "compare summary.json files" "$PB" compare "$summary" "$scratch/copy/$id/summary.json"

planted_copy "$scratch/within" "$metric" "$within"
expect_exit 0 "$metric moved by half its tolerance ($value -> $within)" "$PB" compare "$scratch/base" "$scratch/within"

planted_copy "$scratch/improved" "$metric" "$better"
expect_exit 0 "$metric improved past its tolerance ($value -> $better)" "$PB" compare "$scratch/base" "$scratch/improved"

planted_copy "$scratch/regressed" "$metric" "$past"
expect_exit 1 "planted regression of $metric ($value -> $past, tolerance $tolerance)" \
  "$PB" compare "$scratch/base" "$scratch/regressed"
expect_output_has "regression table names the metric" "$metric"
# The same regression seen the other way round is an improvement.
expect_exit 0 "reversed compare of the regression" "$PB" compare "$scratch/regressed" "$scratch/base" --html "$scratch/rev.html"

# A lower-is-better metric raised past its tolerance regresses too.
lower=depth_error_max_mm
read -r ltol lval <<<"$(metric_fields "$summary" "$lower")"
[ -n "${ltol:-}" ] && [ -n "${lval:-}" ] || fail "cannot read $lower from $summary"
planted_copy "$scratch/worse_error" "$lower" "$(awk -v v="$lval" -v t="$ltol" 'BEGIN { printf "%.10g", v + 2 * t }')"
expect_exit 1 "planted regression of $lower (tolerance $ltol)" "$PB" compare "$scratch/base" "$scratch/worse_error"
expect_output_has "regression table names the metric" "$lower"

expect_exit 2 "compare with a missing NEW" "$PB" compare "$scratch/base" "$scratch/no_such_run"

echo "PASS: compare exits 0 on identical/within-tolerance/improved runs, 1 on planted regressions ($metric, $lower), 2 on a missing run; --help exits 0 everywhere"
