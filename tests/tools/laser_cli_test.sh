#!/usr/bin/env bash
# `vantage scan` and `vantage render` as a user calls them, on a shipped scene.
set -uo pipefail
vantage=$1
root=$2
scene="$root/assets/scenes/paper_scene_1.yaml"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
source "$(dirname "$0")/lib.sh"

check "scan" 0 "$vantage" scan --scene "$scene" --view 0.3,0.1 --threads 1 --out "$out/a.pcd"
expect_in_output "scan sees the target" "[1-9][0-9]* on the target 'target_mug'"
check "scan on 2 threads" 0 "$vantage" scan --scene "$scene" --view 0.3,0.1 --threads 2 \
  --out "$out/b.pcd"
check "same cloud for 1 and 2 threads" 0 cmp "$out/a.pcd" "$out/b.pcd"
check "PCD fields" 0 grep -a -q '^FIELDS x y z vp_x vp_y vp_z label$' "$out/a.pcd"
# A symlink planted where a writer with a predictable temporary writes (OUT.tmp), or at OUT
# itself, is never written through: the victim keeps its bytes, OUT is the same cloud.
echo precious >"$out/victim"
ln -s "$out/victim" "$out/l.pcd.tmp"
check "scan with a symlink at OUT.tmp" 0 "$vantage" scan --scene "$scene" --view 0.3,0.1 --threads 1 \
  --out "$out/l.pcd"
check "... does not write through it" 0 test "$(cat "$out/victim")" = precious
check "... and writes the cloud" 0 cmp "$out/a.pcd" "$out/l.pcd"
rm "$out/l.pcd"
ln -s "$out/victim" "$out/l.pcd"
check "scan with a symlink at OUT" 0 "$vantage" scan --scene "$scene" --view 0.3,0.1 --threads 1 \
  --out "$out/l.pcd"
check "... replaces the link, not its target" 0 test "$(cat "$out/victim")" = precious -a ! -L "$out/l.pcd"
rm -f "$out/l.pcd.tmp" "$out/l.pcd" "$out/victim"
check "scan utm30lx, bullet backend" 0 "$vantage" scan --scene "$scene" --preset utm30lx \
  --lines 40 --backend bullet --out "$out/c.pcd"
# Bad input: exit 1, a 'vantage: error:' line naming the option and value, and no output file.
check "view outside the torso range" 1 "$vantage" scan --scene "$scene" --view 0,0.9 --out "$out/x.pcd"
expect_in_output "names the torso range" '^vantage: error: --view: torso height 0.9 m is outside the torso range'
check "view below the torso range" 1 "$vantage" scan --scene "$scene" --view 0,-0.1 --out "$out/x.pcd"
expect_in_output "names the low torso height" '^vantage: error: --view: torso height -0.1 m'
check "tilt below the joint limits" 1 "$vantage" scan --scene "$scene" --tilt -1.0,0.5 --out "$out/x.pcd"
expect_in_output "names the tilt field" '^vantage: error: laser parameter tilt_min_rad = -1'
check "tilt above the joint limits" 1 "$vantage" scan --scene "$scene" --tilt 0,1.6 --out "$out/x.pcd"
expect_in_output "names tilt_max_rad and the limits" 'tilt_max_rad = 1.6: .*1.483530\] rad'
check "tilt range reversed" 1 "$vantage" scan --scene "$scene" --tilt 0.5,0.2 --out "$out/x.pcd"
check "zero scan lines" 1 "$vantage" scan --scene "$scene" --lines 0 --out "$out/x.pcd"
expect_in_output "names the lines field" 'lines = 0'
check "unknown preset" 1 "$vantage" scan --scene "$scene" --preset velodyne --out "$out/x.pcd"
expect_in_output "names the preset and the known ones" "unknown laser preset 'velodyne' \\(known: pr2, utm30lx\\)"
check "unknown backend" 1 "$vantage" scan --scene "$scene" --backend embree --out "$out/x.pcd"
check "unwritable output" 1 "$vantage" scan --scene "$scene" --out "$out/missing/x.pcd"
expect_in_output "names the path" 'cannot write .*missing/x.pcd'
check "output under a file" 1 "$vantage" scan --scene "$scene" --out "$out/a.pcd/x.pcd"
expect_in_output "says the parent is not a directory" 'a.pcd is not a directory'
check "no output file after the errors" 0 test ! -e "$out/x.pcd"
check "no temporary file left" 0 bash -c "! ls '$out' | grep -q tmp"
check "render: view outside the torso range" 1 "$vantage" render --scene "$scene" --view 0,0.5 \
  --out "$out/x.png"
expect_in_output "render names the torso range" 'torso range'
check "scan without --out is a usage error" 2 "$vantage" scan --scene "$scene"

check "render overview with the cloud" 0 "$vantage" render --scene "$scene" --view 0.3,0.1 \
  --cloud "$out/a.pcd" --out "$out/a.png"
expect_in_output "render logs the GL renderer" 'GL renderer: '
check "render again" 0 "$vantage" render --scene "$scene" --view 0.3,0.1 --cloud "$out/a.pcd" \
  --out "$out/b.png"
check "same PNG bytes" 0 cmp "$out/a.png" "$out/b.png"
check "render robot camera, small" 0 "$vantage" render --scene "$scene" --camera robot \
  --size 160x120 --out "$out/c.png"
check "PNG signature" 0 bash -c "head -c 8 '$out/c.png' | od -An -tx1 | grep -q '89 50 4e 47'"
check "unknown camera" 1 "$vantage" render --scene "$scene" --camera top --out "$out/x.png"
check "bad size" 1 "$vantage" render --scene "$scene" --size 0x10 --out "$out/x.png"
check "unwritable PNG" 1 "$vantage" render --scene "$scene" --out "$out/missing/x.png"

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
