#!/usr/bin/env bash
# Library console chatter stays off the terminal: two quick runs known to make PCL talk, p14's
# ground-truth experiment (PCL's bundled Poisson code printf()s "Vertex pair not in list" to stdout)
# and p01's occlusion sweep (OUR-CVFH's PCL_WARN "Both axes are equally easy/difficult to
# disambiguate" on stderr). Without --verbose neither line reaches the run's stdout or stderr, and
# each is in a trial's artifacts/<trial>/log.txt, which report.html links; with --verbose the line is
# on the terminal again.
# Usage: library_console_test.sh PERCEPTBENCH_BINARY SOURCE_ROOT
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
setup_sanity_test "$@"

scratch=$(mktemp -d "${TMPDIR:-/tmp}/pb_console_test.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"

# check_quiet NAME EXPERIMENT_FILE ID LINE THREADS: a run whose terminal lacks LINE, with LINE in a trial log.
check_quiet() {
  local name=$1 file=$2 id=$3 line=$4 threads=$5 out=$scratch/$1
  "$PB" run "$file" --quick --threads "$threads" --out "$out" --progress log --cache none >"$out.stdout" 2>"$out.stderr" ||
    { cat "$out.stdout" "$out.stderr" >&2; fail "$name: run failed"; }
  grep -qF "$line" "$out.stdout" "$out.stderr" && { cat "$out.stdout" "$out.stderr" >&2; fail "$name: '$line' reached the terminal"; }
  grep -qF "$id:" "$out.stderr" "$out.stdout" || fail "$name: the run's own summary line is missing from the terminal"
  local logs
  logs=$(grep -lF "$line" "$out/$id"/artifacts/*/log.txt 2>/dev/null | wc -l)
  [ "$logs" -ge 1 ] || fail "$name: no artifacts/*/log.txt holds '$line'"
  # report.html links every trial log there is.
  local links files
  links=$(grep -o 'href="artifacts/[^"]*/log.txt"' "$out/$id/report.html" | sort -u | wc -l)
  files=$(ls "$out/$id"/artifacts/*/log.txt | wc -l)
  [ "$links" -eq "$files" ] || fail "$name: report.html links $links of the $files trial logs"
  echo "$name: '$line' in $logs trial log(s), not on the terminal"
}

p14=$root/experiments/p14_gng/groundtruth.yaml
p01=$root/experiments/p01_cvfh/occlusion_sweep.yaml
[ -f "$p14" ] && [ -f "$p01" ] || fail "experiment files missing"
check_quiet p14 "$p14" p14_groundtruth_vs_noise "Vertex pair not in list" 1
check_quiet p01 "$p01" p01_occlusion_sweep "Both axes are equally easy/difficult to disambiguate" 1
check_quiet p14_two_threads "$p14" p14_groundtruth_vs_noise "Vertex pair not in list" 2

# --verbose: on the terminal (stdout for printf, stderr for PCL_WARN), as without the capture.
"$PB" run "$p14" --quick --threads 1 --out "$scratch/verbose" --progress quiet --cache none --verbose >"$scratch/verbose.all" 2>&1 ||
  fail "verbose run failed"
grep -qF "Vertex pair not in list" "$scratch/verbose.all" || fail "--verbose: the Poisson lines are not on the terminal"
if ls "$scratch/verbose/p14_groundtruth_vs_noise"/artifacts/*/log.txt >/dev/null 2>&1; then
  fail "--verbose still wrote trial logs"
fi
echo "PASS: library chatter goes to trial logs (p14 Poisson printf, p01 PCL_WARN; 1 and 2 threads), --verbose shows it"
