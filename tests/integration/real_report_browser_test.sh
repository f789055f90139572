#!/usr/bin/env bash
# The headless-Chromium report check (tests/reports/check_report_in_browser.js) on reports the real CLI
# generates, at quick size: p01 Table I (paper claims, a recognition gallery of per-trial pictures), the
# p01 mOSD segmentation (no claims; a segmentation gallery where the data is present, skipped rows
# otherwise), p15 Table II (cells "train (leave-one-out)"), and three reports whose picture captions and
# claim evidence carry measured numbers (p14 Fig. 4, p09 Fig. 3, the odometry sanity run), plus the index. The check
# reads each report's summary.json for its claims and loads the gallery's thumbnails from the page's
# folder. Skipped (77) without node, chromium or playwright-core.
# Usage: real_report_browser_test.sh PERCEPTBENCH_BINARY SOURCE_ROOT
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
setup_sanity_test "$@"

node=$(command -v node || command -v nodejs || true)
[ -n "$node" ] || skip "node not found"
chromium=$(command -v chromium || command -v chromium-browser || echo /usr/bin/chromium)
[ -x "$chromium" ] || skip "no chromium"
[ -d "$root/reports/assets/node_modules/playwright-core" ] || skip "no playwright-core under reports/assets (npm ci)"

scratch=$(mktemp -d "${TMPDIR:-/tmp}/pb_real_report_test.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
out=$scratch/out
"$PB" run "$root/experiments/p01_cvfh/table1.yaml" "$root/experiments/p01_cvfh/osd_segmentation.yaml" \
  "$root/experiments/p15_vosch/table2.yaml" "$root/experiments/p14_gng/fig4.yaml" \
  "$root/experiments/p09_milp_search/fig3_policies.yaml" "$root/experiments/sanity/odometry_baseline.yaml" \
  --quick --threads 2 --out "$out" --progress quiet >"$scratch/run.log" 2>&1 ||
  { cat "$scratch/run.log" >&2; fail "run failed"; }

claims=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1])).get('claims', [])))" \
  "$out/p01_table1/summary.json")
[ "$claims" -ge 1 ] || fail "p01_table1's summary.json lists no claims (the check needs a report with claims)"
for id in p01_osd_segmentation p15_table2; do
  n=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1])).get('claims', [])))" "$out/$id/summary.json")
  [ "$n" -eq 0 ] || fail "$id now has claims: pick another report without claims"
done
grep -q 'id="gallery"' "$out/p01_table1/report.html" || fail "p01_table1's report has no gallery"

"$node" "$root/tests/reports/check_report_in_browser.js" --assets "$root/reports/assets" --chromium "$chromium" \
  "$out/p01_table1/report.html" "$out/p01_osd_segmentation/report.html" "$out/p15_table2/report.html" \
  "$out/p14_fig4_cup_epochs/report.html" "$out/p09_fig3_policies/report.html" \
  "$out/sanity_odometry_baseline/report.html" "$out/index.html" || fail "the browser check failed on real reports"
echo "PASS: real reports (with $claims claims, and without) pass the browser check"
