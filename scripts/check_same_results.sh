#!/usr/bin/env bash
# Shows that a change of code leaves every experiment's results.csv as it was (timing columns aside):
# builds REV (default: HEAD~1) in a temporary worktree, runs the same suite with REV's binary and with
# this checkout's, and compares the outputs with scripts/same_results.py.
# Usage: scripts/check_same_results.sh [--rev REV] [--full] [--keep DIR] [experiment ids or files...]
#   --rev REV    the commit to compare against (default HEAD~1)
#   --full       full-size configurations (default: --quick, the CI smoke sizes)
#   --keep DIR   write both runs under DIR (base/, new/) and keep them (default: a temporary folder)
#   ids          experiments to run (default: every file, --all --suite nightly)
# Exit 0 when every experiment is the same, 1 when one differs.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rev=HEAD~1
quick=--quick
keep=""
ids=()
while [ $# -gt 0 ]; do
  case "$1" in
    --rev) rev=$2; shift 2 ;;
    --full) quick=""; shift ;;
    --keep) keep=$2; shift 2 ;;
    *) ids+=("$1"); shift ;;
  esac
done
[ ${#ids[@]} -gt 0 ] || ids=(--all --suite nightly)
out=${keep:-$(mktemp -d)}
mkdir -p "$out"
base_tree="$out/base_tree"
sha=$(git -C "$root" rev-parse --verify "$rev^{commit}")
echo "check_same_results: base $rev ($sha), new = this checkout ($(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet || echo ', dirty'))"

"$root/scripts/setup.sh" "$root/build"
if [ ! -d "$base_tree" ]; then git -C "$root" worktree add --detach "$base_tree" "$sha" >/dev/null; fi
git -C "$base_tree" checkout -q --detach "$sha"
# The chart assets are the same pinned packages: share the installed ones instead of a second npm ci.
if [ -d "$root/reports/assets/node_modules" ] && [ ! -e "$base_tree/reports/assets/node_modules" ]; then
  ln -s "$root/reports/assets/node_modules" "$base_tree/reports/assets/node_modules"
fi
"$base_tree/scripts/setup.sh" "$base_tree/build"

export LP_NUM_THREADS=${LP_NUM_THREADS:-0}
# Both sides read the same real data (the base tree is not beside ../shared).
if [ -z "${PERCEPTBENCH_DATA:-}" ] && [ -d "$root/../shared/data" ]; then
  export PERCEPTBENCH_DATA=$(cd "$root/../shared/data" && pwd)
fi
threads=$(nproc)
for side in base new; do
  tree=$root
  [ "$side" = base ] && tree=$base_tree
  echo "check_same_results: running the $side side"
  (cd "$tree" && "$tree/build/experiments/perceptbench" run "${ids[@]}" $quick --out "$out/$side" \
      --threads "$threads" --progress quiet) || true  # exit 1 (failed rows) is compared like any other result
done
status=0
python3 "$root/scripts/same_results.py" "$out/base" "$out/new" || status=$?
if [ -z "$keep" ]; then git -C "$root" worktree remove --force "$base_tree"; rm -rf "$out"; fi
exit $status
