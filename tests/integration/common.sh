# Shared helpers for the integration tests (sourced, not run). Exit code 77 = skipped (ctest
# SKIP_RETURN_CODE in tests/integration/CMakeLists.txt).

# Prints a message and skips the test.
skip() {
  echo "SKIP: $*"
  exit 77
}

# Prints a message and fails the test.
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# Checks that the perceptbench binary given as $1 exists; sets PB to its absolute path.
need_perceptbench() {
  PB=${1:-}
  [ -n "$PB" ] && [ -x "$PB" ] || fail "no perceptbench binary at '${PB}' (build target perceptbench)"
  PB=$(cd "$(dirname "$PB")" && pwd)/$(basename "$PB")
}

# The set-up every integration test shares: checks the binary ($1, sets PB), sets root (from $2, else
# the repository), experiment and id (the quick sanity experiment), drops any SLURM_* variables a
# test run inside a Slurm job would inherit, and pins llvmpipe's thread count.
setup_sanity_test() {
  need_perceptbench "${1:-}"
  root=${2:-$(cd "$here/../.." && pwd)}
  experiment=$root/experiments/sanity/render_roundtrip.yaml
  id=sanity_render_roundtrip
  [ -f "$experiment" ] || fail "$experiment: missing"
  for v in $(compgen -e | grep '^SLURM_' || true); do unset "$v"; done
  export LP_NUM_THREADS=0
}

# Prints CSV file $1 without the columns whose header starts with "time_ms." (the timings, which
# differ between runs). RFC 4180 quoting is honoured: a quoted field may hold commas, doubled quotes
# and newlines; fields are passed through byte for byte.
strip_timing_columns() {
  awk '
    {
      rec = pending ? rec "\n" $0 : $0
      copy = rec
      if (gsub(/"/, "", copy) % 2 == 1) { pending = 1; next }  # a quoted field goes on
      pending = 0
      nf = 0; field = ""; inq = 0; n = length(rec)
      for (i = 1; i <= n; i++) {
        c = substr(rec, i, 1)
        if (c == "\"") inq = !inq
        if (c == "," && !inq) { f[++nf] = field; field = "" } else field = field c
      }
      f[++nf] = field
      if (++records == 1) {
        for (i = 1; i <= nf; i++) { h = f[i]; gsub(/"/, "", h); keep[i] = index(h, "time_ms.") != 1 }
      }
      out = ""; sep = ""
      for (i = 1; i <= nf; i++) if (keep[i]) { out = out sep f[i]; sep = "," }
      print out
    }
    END { if (pending) { print FILENAME ": unterminated quoted field" > "/dev/stderr"; exit 1 } }
  ' "$1"
}

# Fails unless results.csv files $1 and $2 are equal apart from the time_ms.* columns, and hold at
# least one data row.
expect_same_results() {
  local a=$1 b=$2 sa sb
  [ -f "$a" ] || fail "$a: missing"
  [ -f "$b" ] || fail "$b: missing"
  sa=$(strip_timing_columns "$a") || fail "$a: unreadable CSV"
  sb=$(strip_timing_columns "$b") || fail "$b: unreadable CSV"
  [ "$(printf '%s\n' "$sa" | wc -l)" -ge 2 ] || fail "$a: no data rows"
  if [ "$sa" != "$sb" ]; then
    echo "results differ (time_ms.* columns dropped): < $a  > $b" >&2
    diff <(printf '%s\n' "$sa") <(printf '%s\n' "$sb") >&2 || true
    fail "results.csv of $a and $b differ"
  fi
  if [ "$(head -1 "$a")" = "$(printf '%s\n' "$sa" | head -1)" ]; then
    echo "note: $a has no time_ms.* columns"
  fi
}

# expect_exit WANT WHAT CMD...: runs CMD, fails (printing its output) unless it exits WANT; WHAT names
# the check. The combined stdout+stderr is left in LAST_OUTPUT.
expect_exit() {
  local want=$1 what=$2
  shift 2
  local out rc=0
  out=$("$@" 2>&1) || rc=$?
  if [ "$rc" -ne "$want" ]; then
    printf '%s\n' "$out" >&2
    fail "$what: exit $rc, expected $want: $*"
  fi
  LAST_OUTPUT=$out
}

# Fails unless LAST_OUTPUT (from expect_exit) contains the fixed string $2; $1 names the check.
expect_output_has() {
  case $LAST_OUTPUT in
    *"$2"*) ;;
    *) printf '%s\n' "$LAST_OUTPUT" >&2; fail "$1: output lacks '$2'" ;;
  esac
}
