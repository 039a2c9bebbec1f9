#!/usr/bin/env bash
# `vantage scan` and `vantage render` as a user calls them, on a shipped scene.
set -uo pipefail
vantage=$1
root=$2
scene="$root/assets/scenes/paper_scene_1.yaml"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
failures=0
check() {  # check NAME EXPECTED_STATUS COMMAND...
  local name=$1 expected=$2
  shift 2
  local status
  LAST_OUT=$("$@" 2>&1)
  status=$?
  if [ "$expected" = nonzero ] && [ "$status" -ne 0 ] || [ "$status" = "$expected" ]; then
    echo "ok   $name"
  else
    echo "FAIL $name: exit $status (expected $expected)"
    printf '%s\n' "$LAST_OUT" | sed 's/^/     /'
    failures=$((failures + 1))
  fi
}
expect_in_output() {  # expect_in_output NAME PATTERN
  if grep -qE "$2" <<<"$LAST_OUT"; then echo "ok   $1"; else
    echo "FAIL $1: output lacks /$2/"; printf '%s\n' "$LAST_OUT" | sed 's/^/     /'
    failures=$((failures + 1))
  fi
}

check "scan" 0 "$vantage" scan --scene "$scene" --view 0.3,0.1 --threads 1 --out "$out/a.pcd"
expect_in_output "scan sees the target" "[1-9][0-9]* on the target 'target_mug'"
check "scan on 2 threads" 0 "$vantage" scan --scene "$scene" --view 0.3,0.1 --threads 2 \
  --out "$out/b.pcd"
check "same cloud for 1 and 2 threads" 0 cmp "$out/a.pcd" "$out/b.pcd"
check "PCD fields" 0 grep -a -q '^FIELDS x y z vp_x vp_y vp_z label$' "$out/a.pcd"
check "scan utm30lx, bullet backend" 0 "$vantage" scan --scene "$scene" --preset utm30lx \
  --lines 40 --backend bullet --out "$out/c.pcd"
check "view outside the torso range" 1 "$vantage" scan --scene "$scene" --view 0,0.9 --out "$out/x.pcd"
expect_in_output "names the torso range" 'torso range'
check "tilt outside the joint limits" 1 "$vantage" scan --scene "$scene" --tilt -1.0,0.5 --out "$out/x.pcd"
expect_in_output "names the tilt field" 'tilt_min_rad'
check "unknown preset" 1 "$vantage" scan --scene "$scene" --preset velodyne --out "$out/x.pcd"
check "unwritable output" 1 "$vantage" scan --scene "$scene" --out "$out/missing/x.pcd"
expect_in_output "names the path" 'missing/x.pcd'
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
