#!/usr/bin/env bash
# `vantage perceive` as a user calls it, on a laser scan of a shipped scene: the JSON, the
# --png picture (a valid PNG of two 640 x 480 views side by side, the same bytes on a second
# run), and bad input (exit 1, a 'vantage: error:' line, no half-written output).
set -uo pipefail
vantage=$1
root=$2
scene="$root/assets/scenes/paper_scene_1.yaml"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
source "$(dirname "$0")/lib.sh"

# The PR2 laser's scan of paper scene 1 from its start view; the mug stands at the table centre.
check "scan the scene" 0 "$vantage" scan --scene "$scene" --out "$out/s1.pcd"
perceive=("$vantage" perceive --cloud "$out/s1.pcd" --hint 0,0,0.8 --sensor-origin 0.8155,0,1.1394
  --frame-up 0,0,1)

# png_size FILE: "WIDTH HEIGHT" from the IHDR chunk (bytes 16-23, big-endian).
png_size() {
  local w h
  w=$(od -An -tu1 -j16 -N4 "$1" | awk '{print $1*16777216 + $2*65536 + $3*256 + $4}')
  h=$(od -An -tu1 -j20 -N4 "$1" | awk '{print $1*16777216 + $2*65536 + $3*256 + $4}')
  echo "$w $h"
}

check "perceive with --png" 0 "${perceive[@]}" --out "$out/a.json" --png "$out/a.png"
expect_in_output "logs the GL renderer" 'GL renderer: '
check "JSON written, status ok" 0 grep -q '"status": "ok"' "$out/a.json"
check "PNG written" 0 test -s "$out/a.png"
check "PNG signature" 0 bash -c "head -c 8 '$out/a.png' | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a'"
check "PNG starts with its IHDR chunk" 0 bash -c "head -c 16 '$out/a.png' | tail -c 4 | grep -q IHDR"
LAST_OUT=$(png_size "$out/a.png")
if [ "$LAST_OUT" = "1280 480" ]; then echo "ok   PNG is 1280 x 480 (two 640 x 480 views)"; else
  _fail "PNG is 1280 x 480: got '$LAST_OUT'"; fi
# The whole file decodes: `vantage render`'s reader is not exposed, so check the chunk chain
# (each chunk: 4-byte length, type, data, CRC) runs from the signature to IEND at the end.
chunks_ok() {
  local f=$1 size pos=8 len type
  size=$(stat -c %s "$f")
  while [ "$pos" -lt "$size" ]; do
    len=$(od -An -tu1 -j"$pos" -N4 "$f" | awk '{print $1*16777216 + $2*65536 + $3*256 + $4}')
    type=$(dd if="$f" bs=1 skip=$((pos + 4)) count=4 2>/dev/null)
    pos=$((pos + 12 + len))
    if [ "$type" = IEND ]; then [ "$pos" -eq "$size" ]; return; fi
  done
  return 1
}
check "PNG chunks run to IEND at the file's end" 0 chunks_ok "$out/a.png"
check "perceive again" 0 "${perceive[@]}" --out "$out/b.json" --png "$out/b.png"
check "same PNG bytes" 0 cmp "$out/a.png" "$out/b.png"
check "same JSON bytes" 0 cmp "$out/a.json" "$out/b.json"
check "no temporary file left" 0 bash -c "! ls -a '$out' | grep -q tmp"

# A bad --png path: exit 1 naming it; neither the PNG nor the JSON is written (the picture is
# written first, so a finished JSON means both are there), nothing half-written is left.
check "--png in a missing directory" 1 "${perceive[@]}" --out "$out/x.json" --png "$out/missing/x.png"
expect_in_output "names the PNG path" '^vantage: error: .*missing/x.png'
check "no JSON after the PNG failed" 0 test ! -e "$out/x.json"
check "no PNG in a missing directory" 0 test ! -e "$out/missing"
check "--png under a file" 1 "${perceive[@]}" --out "$out/x.json" --png "$out/a.json/x.png"
expect_in_output "names the path under the file" 'a.json/x.png'
check "no JSON after the PNG failed (under a file)" 0 test ! -e "$out/x.json"
check "--png is a directory" 1 "${perceive[@]}" --out "$out/x.json" --png "$out"
check "the directory is unchanged" 0 test -d "$out"
check "no JSON after the PNG failed (directory)" 0 test ! -e "$out/x.json"
check "no temporary file left after the errors" 0 bash -c "! ls -a '$out' | grep -q tmp"
check "an earlier PNG is not touched by a failed run" 0 cmp "$out/a.png" "$out/b.png"

# Other bad input.
check "missing cloud" 1 "$vantage" perceive --cloud "$out/none.pcd" --hint 0,0,0.8 --out "$out/x.json"
expect_in_output "names the cloud" 'none.pcd'
check "malformed hint" 1 "$vantage" perceive --cloud "$out/s1.pcd" --hint 0,0 --out "$out/x.json"
expect_in_output "names the option" '^vantage: error: option --hint: expected x,y,z' 
check "hint off every cluster" 1 "$vantage" perceive --cloud "$out/s1.pcd" --hint 0.3,0.3,0.8 \
  --sensor-origin 0.8155,0,1.1394 --frame-up 0,0,1 --out "$out/far.json" --png "$out/far.png"
expect_in_output "says which status" 'no_target_cluster'
check "the status is in the JSON" 0 grep -q '"status": "no_target_cluster"' "$out/far.json"
check "no PNG when segmentation fails" 0 test ! -e "$out/far.png"
check "without --out is a usage error" 2 "$vantage" perceive --cloud "$out/s1.pcd" --hint 0,0,0.8

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all checks passed"
