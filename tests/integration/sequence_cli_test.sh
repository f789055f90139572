#!/usr/bin/env bash
# `perceptbench sequence`: a small floor tour written as a TUM RGB-D folder (rgb/, depth/, the three
# lists, camera.yaml; one line per frame in each list); bad building params, an unknown key, a
# malformed trajectory file and a missing file each exit 2 with one line naming the file and the key
# (building files, read by worlds::ReadBuildingParams) or the line, and write nothing.
# Usage: sequence_cli_test.sh PERCEPTBENCH_BINARY SOURCE_ROOT
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
setup_sanity_test "$@"

scratch=$(mktemp -d "${TMPDIR:-/tmp}/pb_sequence_test.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"

printf 'num_floors: 1\ncells_x: 2\nfurnished: false\n' > building.yaml
printf 'sensor_rate_hz: 10\nsensor_pitch_deg: 5\n' > route.yaml
expect_exit 0 "a 12-frame tour" "$PB" sequence --building building.yaml --route route.yaml --seed 4 --frames 12 \
  --width 80 --height 60 --out tour
expect_output_has "progress on stderr" "sequence: 12 / 12 frames"
for f in rgb.txt depth.txt groundtruth.txt camera.yaml; do [ -f "tour/$f" ] || fail "tour/$f: missing"; done
[ "$(grep -vc '^#' tour/rgb.txt)" -eq 12 ] || fail "rgb.txt: expected 12 entries"
[ "$(grep -vc '^#' tour/depth.txt)" -eq 12 ] || fail "depth.txt: expected 12 entries"
[ "$(grep -vc '^#' tour/groundtruth.txt)" -eq 12 ] || fail "groundtruth.txt: expected 12 poses"
[ "$(ls tour/depth | wc -l)" -eq 12 ] || fail "depth/: expected 12 PNGs"
grep -q '^0.100000 depth/0.100000.png$' tour/depth.txt || fail "depth.txt: the 10 Hz stamps of route.yaml"
# PNG header: bit depth (byte 25) 16 and colour type (byte 26) 0 = grey for depth; 8 and 2 = RGB for colour.
first_depth=tour/$(grep -v '^#' tour/depth.txt | head -1 | cut -d' ' -f2)
first_rgb=tour/$(grep -v '^#' tour/rgb.txt | head -1 | cut -d' ' -f2)
[ "$(od -An -tu1 -j24 -N2 "$first_depth" | tr -s ' ')" = " 16 0" ] || fail "$first_depth: not 16-bit grey"
[ "$(od -An -tu1 -j24 -N2 "$first_rgb" | tr -s ' ')" = " 8 2" ] || fail "$first_rgb: not 8-bit RGB"

# The same folder again is replaced; nothing else is left beside it.
expect_exit 0 "rewrite" "$PB" sequence --building building.yaml --frames 3 --width 80 --height 60 --out tour
[ "$(grep -vc '^#' tour/rgb.txt)" -eq 3 ] || fail "rewrite: expected 3 entries"
[ "$(ls -A . | sort | tr '\n' ' ')" = "building.yaml route.yaml tour " ] || fail "left behind: $(ls -A .)"

# Bad input: exit 2, one line naming the file and line, nothing written.
expect_one_line_error() {
  local what=$1 expected=$2
  shift 2
  expect_exit 2 "$what" "$PB" sequence "$@" --out bad_out
  expect_output_has "$what" "$expected"
  [ "$(printf '%s\n' "$LAST_OUTPUT" | wc -l)" -eq 1 ] || fail "$what: expected one line, got: $LAST_OUTPUT"
  [ ! -e bad_out ] || fail "$what: bad_out was written"
}
printf 'num_floors: 1\ncells_y: 2\n' > cannot_lay_out.yaml
expect_one_line_error "building that cannot be laid out" "cannot_lay_out.yaml: cells_y: must be in" \
  --building cannot_lay_out.yaml
printf '{"num_floors": 1,\n "cell_sise_m": 4}\n' > typo.json
expect_one_line_error "unknown key" "typo.json: cell_sise_m: unknown key" --building typo.json
printf 'num_floors: 1\ncells_x: [2\n' > broken.yaml
expect_one_line_error "YAML syntax error" "broken.yaml:" --building broken.yaml
printf 'num_floors: 1\ncooccurrence:\n  - {object_class: car}\n' > bad_class.yaml
expect_one_line_error "bad nested value" "bad_class.yaml: cooccurrence[0].object_class:" --building bad_class.yaml
printf '0.0 0 0 1 0 0 0 1\n0.1 0 0 1 0 0 0\n' > short.txt
expect_one_line_error "trajectory line of 7 columns" "short.txt:2: expected 8 columns" \
  --building building.yaml --trajectory short.txt
printf '0.0 0 0 1 0 0 0 1\n0.0 0 0 1 0 0 0 1\n' > repeated.txt
expect_one_line_error "repeated timestamp" "repeated.txt:2: timestamp" --building building.yaml --trajectory repeated.txt
printf 'speed_mps: -1\n' > bad_route.yaml
expect_one_line_error "bad route params" "bad_route.yaml:1: speed_mps" --building building.yaml --route bad_route.yaml
expect_one_line_error "missing building file" "missing.yaml: cannot open" --building missing.yaml
echo "PASS"
