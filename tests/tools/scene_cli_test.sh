#!/usr/bin/env bash
# `vantage scene` as a user calls it: a settled scene from a seed, determinism, reloading, and
# every bad input giving exit 1 with a clear message and no half-written output.
set -uo pipefail
vantage=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"
check() { check_output "$@"; }  # NAME STATUS PATTERN COMMAND...
absent() {  # absent NAME FILE
  if [ -e "$2" ]; then echo "FAIL $1: $2 exists"; failures=$((failures + 1)); else echo "ok   $1"; fi
}

check "settle 6 test shapes" 0 'settled 6 objects' \
  "$vantage" scene --seed 3 --objects 6 --test-shapes --out "$tmp/a.yaml"
check "the file has 6 posed objects" 0 '' test "$(grep -c quaternion_wxyz "$tmp/a.yaml")" = 6
check "same seed, same bytes" 0 '' \
  "$vantage" scene --seed 3 --objects 6 --test-shapes --out "$tmp/b.yaml"
check "files identical" 0 '' cmp "$tmp/a.yaml" "$tmp/b.yaml"
check "other seed, other poses" 0 '' \
  "$vantage" scene --seed 4 --objects 6 --test-shapes --out "$tmp/c.yaml"
check "files differ" 1 '' cmp -s "$tmp/a.yaml" "$tmp/c.yaml"
check "a settled scene reloads at rest" 0 'settled 6 objects in 0 s' \
  "$vantage" scene --in "$tmp/a.yaml" --test-shapes --out "$tmp/d.yaml"
check "the reloaded scene keeps its target" 0 '' \
  test "$(grep '^target:' "$tmp/a.yaml")" = "$(grep '^target:' "$tmp/d.yaml")"
printf 'drop: {orientation: random}\n' >"$tmp/random.yaml"
check "random orientations on request" 0 'settled 6 objects' \
  "$vantage" scene --in "$tmp/random.yaml" --seed 3 --objects 6 --test-shapes --out "$tmp/r.yaml"
check "the file says how it was dropped" 0 '' grep -q 'orientation: random' "$tmp/r.yaml"
if [ -d "$root/assets/objects" ]; then
  check "database classes" 0 'settled 3 objects' \
    "$vantage" scene --seed 1 --objects 3 --out "$tmp/db.yaml"
fi

# Every bad input: exit 1, a message that names the problem, and no output file (a file
# already there is left as it was).
check "unknown class" 1 "vantage: error: unknown object class 'teapot'" \
  "$vantage" scene --objects 2 --classes teapot --test-shapes --out "$tmp/e.yaml"
absent "no output after an unknown class" "$tmp/e.yaml"
printf 'objects:\n  - {class: teapot, drop: {}}\n' >"$tmp/teapot.yaml"
check "unknown class in a scene file" 1 "vantage: error: unknown object class 'teapot' \(known: test_box" \
  "$vantage" scene --in "$tmp/teapot.yaml" --test-shapes --out "$tmp/e2.yaml"
absent "no output after an unknown class in a file" "$tmp/e2.yaml"
printf 'seed: 1\ntabel: {shape: round}\n' >"$tmp/typo.yaml"
check "unknown scene key" 1 'vantage: error: .*typo.yaml:2: tabel: unknown key' \
  "$vantage" scene --in "$tmp/typo.yaml" --test-shapes --out "$tmp/f.yaml"
absent "no output after a bad scene" "$tmp/f.yaml"
printf 'drop: {orientation: sideways}\n' >"$tmp/orient.yaml"
check "bad drop orientation" 1 'orient.yaml:1: drop.orientation: must be stable or random, got sideways' \
  "$vantage" scene --in "$tmp/orient.yaml" --test-shapes --out "$tmp/f2.yaml"
absent "no output after a bad drop orientation" "$tmp/f2.yaml"
printf 'drop: {region_radius_m: 0.01, height_range_m: 0.0}\n' >"$tmp/tight.yaml"
check "drop region too small" 1 'vantage: error: drop region too small for 10 objects' \
  "$vantage" scene --in "$tmp/tight.yaml" --objects 10 --test-shapes --out "$tmp/g.yaml"
absent "no output after a drop region too small" "$tmp/g.yaml"
printf 'drop: {orientation: random, region_radius_m: 0.01, height_range_m: 0.0}\n' >"$tmp/tight2.yaml"
check "drop region too small (random orientations)" 1 'drop region too small for 10 objects' \
  "$vantage" scene --in "$tmp/tight2.yaml" --objects 10 --test-shapes --out "$tmp/g2.yaml"
absent "no output after a drop region too small (random)" "$tmp/g2.yaml"
check "did not settle" 1 'vantage: error: .*did not settle within 0.01 s' \
  "$vantage" scene --objects 5 --test-shapes --timeout 0.01 --out "$tmp/h.yaml"
absent "no output after a failed settle" "$tmp/h.yaml"
cp "$tmp/a.yaml" "$tmp/keep.yaml"
check "a failed run leaves an existing file alone" 1 'did not settle' \
  "$vantage" scene --objects 5 --test-shapes --timeout 0.01 --out "$tmp/keep.yaml"
check "the existing file is unchanged" 0 '' cmp "$tmp/a.yaml" "$tmp/keep.yaml"
check "missing output directory" 1 'missing' \
  "$vantage" scene --objects 1 --test-shapes --out "$tmp/missing/x.yaml"
absent "no output directory made" "$tmp/missing"

printf '<robot name="r">\n  <link name="a">\n</robot>\n' >"$tmp/bad.urdf"
check "malformed URDF names the line" 1 'vantage: error: .*bad.urdf:[0-9]+:[0-9]+: malformed XML' \
  "$vantage" scene --urdf "$tmp/bad.urdf" --test-shapes --out "$tmp/i1.yaml"
absent "no output after a malformed URDF" "$tmp/i1.yaml"
printf '<robot name="r">\n<link name="a"/>\n<joint name="j" type="fixed">\n<parent link="a"/>\n<child link="ghost"/>\n</joint>\n</robot>\n' >"$tmp/ghost.urdf"
check "joint naming a missing link" 1 "vantage: error: .*ghost.urdf:5: joint 'j' names child link 'ghost'" \
  "$vantage" scene --urdf "$tmp/ghost.urdf" --test-shapes --out "$tmp/i2.yaml"
absent "no output after a joint naming a missing link" "$tmp/i2.yaml"
printf '<robot name="r"><link name="a"><visual><geometry><mesh filename="package://kit/m.stl"/></geometry></visual></link></robot>\n' >"$tmp/mesh.urdf"
check "mesh not found names URI and path" 1 "vantage: error: .*mesh 'package://kit/m.stl' resolved to $tmp/kit/m.stl, which does not exist" \
  "$vantage" scene --urdf "$tmp/mesh.urdf" --package-path "kit=$tmp/kit" --test-shapes --out "$tmp/i3.yaml"
absent "no output after a missing mesh" "$tmp/i3.yaml"
check "package path from the environment" 1 "resolved to $tmp/envkit/m.stl" \
  env VANTAGE_PACKAGE_PATH="kit=$tmp/envkit" "$vantage" scene --urdf "$tmp/mesh.urdf" --test-shapes --out "$tmp/i4.yaml"
absent "no output after a missing mesh (environment path)" "$tmp/i4.yaml"

check "negative object count is a usage error" 2 '' "$vantage" scene --objects -1 --out "$tmp/j.yaml"
check "missing --out is a usage error" 2 '' "$vantage" scene --objects 1

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
