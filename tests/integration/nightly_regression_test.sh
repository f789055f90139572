#!/usr/bin/env bash
# scripts/nightly.sh catches a planted regression in one paper's method: p14's modified GNG with its
# insertion threshold t_gamma changed from the default 10 h to 40 h (a "changed default", planted
# through a copy of the experiment file that sets the param) makes nightly's compare exit 1 and name
# the regressed metric. Around it: an experiment without a baseline makes nightly exit 1 and is listed
# under NO BASELINE; with a baseline made from that night (as experiments/baselines/README.md says) and
# the file unchanged, nightly exits 0; every night appends to the history CSV. Quick size, no build, no
# fuzzing; timings are not gated (--timing-ratio 1000) so that a loaded machine cannot fail the test.
# Usage: nightly_regression_test.sh PERCEPTBENCH_BINARY SOURCE_ROOT
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
setup_sanity_test "$@"

scratch=$(mktemp -d "${TMPDIR:-/tmp}/pb_nightly_test.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
gng_file=$root/experiments/p14_gng/fig5.yaml
gng_id=p14_fig5_epoch_noise
[ -f "$gng_file" ] || fail "$gng_file: missing"

# nightly NIGHT EXPERIMENTS...: scripts/nightly.sh into $scratch/NIGHT at size quick.
nightly() {
  local night=$1
  shift
  PB_NIGHTLY_BUILD=0 PERCEPTBENCH="$PB" PB_NIGHTLY_SIZE=quick PB_NIGHTLY_FUZZ_SECONDS=0 PB_NIGHTLY_THREADS=2 \
    PB_NIGHTLY_BASELINES="$scratch/baselines" PB_NIGHTLY_HISTORY="$scratch/history.csv" \
    PB_NIGHTLY_COMPARE_FLAGS="--timing-ratio 1000" PB_NIGHTLY_EXPERIMENTS="$*" \
    bash "$root/scripts/nightly.sh" "$scratch/$night"
}

# The sanity experiment's baseline exists from the start; the GNG experiment has none.
expect_exit 0 "quick run of $id for its baseline" "$PB" run "$experiment" --size quick --out "$scratch/seed" \
  --threads 2 --progress quiet
expect_exit 0 "make_baseline.py of $id" python3 "$root/scripts/make_baseline.py" --allow-dirty "$scratch/seed/$id" \
  "$scratch/baselines"

# 1. An experiment without a baseline fails the night and is listed.
expect_exit 1 "nightly with no baseline for $gng_id" nightly night1 "$experiment" "$gng_file"
expect_output_has "NO BASELINE section" "NO BASELINE: 1 experiment of the new run has no baseline"
expect_output_has "the unbaselined experiment is listed" "  $gng_id"
expect_output_has "the summary line counts it" "1 without a baseline"
per_night=$(awk -F, -v id="$gng_id" '$3 == id' "$scratch/history.csv" | wc -l)
[ "$per_night" -gt 0 ] || fail "history.csv has no rows of $gng_id after the first night"

# 2. The night's summary as the baseline (refreshed deliberately), the file unchanged: exit 0.
expect_exit 0 "make_baseline.py of $gng_id" python3 "$root/scripts/make_baseline.py" --allow-dirty \
  "$scratch/night1/$gng_id" "$scratch/baselines"
grep -q '"tables": \[\]' "$scratch/baselines/$gng_id/summary.json" || fail "make_baseline.py kept the tables"
expect_exit 0 "nightly with every baseline and nothing changed" nightly night2 "$experiment" "$gng_file"
expect_output_has "no regression" "compare: 0 regressed"

# 3. The planted change of a default: t_gamma 40 h instead of 10 h in the no_epoch_noise method.
mkdir -p "$scratch/planted"
planted=$scratch/planted/fig5.yaml
sed 's/^\(    params: {t_alpha_spacing: 0, max_epochs: 100, noise_each_epoch: false\)}/\1, t_gamma_spacing: 40}/' \
  "$gng_file" > "$planted"
grep -q 't_gamma_spacing: 40' "$planted" || fail "the plant did not apply to $planted"
expect_exit 1 "nightly with the planted t_gamma" nightly night3 "$experiment" "$planted"
regressed=$(printf '%s\n' "$LAST_OUTPUT" | awk -v id="$gng_id" '$1 == id && / regressed / { print $2 }')
[ -n "$regressed" ] || { printf '%s\n' "$LAST_OUTPUT" >&2; fail "no regressed metric of $gng_id named"; }
printf '%s\n' "$regressed" | grep -q '/no_epoch_noise' ||
  fail "the regressed metrics do not include the planted method's: $regressed"
if printf '%s\n' "$regressed" | grep -q '/with_epoch_noise'; then
  fail "a metric of the unchanged method regressed: $regressed"
fi
printf '%s\n' "$LAST_OUTPUT" | grep -q "^$id .* regressed " && fail "the unchanged $id regressed"

# 4. History: each night appended the GNG metrics, and the last night's index charts them.
rows=$(awk -F, -v id="$gng_id" '$3 == id' "$scratch/history.csv" | wc -l)
[ "$rows" -eq $((3 * per_night)) ] || fail "history.csv: $rows rows of $gng_id, expected 3 nights x $per_night"
grep -q 'id="history"' "$scratch/night3/index.html" || fail "night3/index.html has no history section"

echo "PASS: nightly exits 1 with $gng_id listed under NO BASELINE, 0 with its baseline, 1 on the planted" \
  "t_gamma naming $(printf '%s\n' "$regressed" | wc -l) regressed metric(s) ($(printf '%s' "$regressed" | head -1), ...)" \
  "; history.csv holds $rows rows of $gng_id"
