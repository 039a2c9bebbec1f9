#!/usr/bin/env bash
# `vantage objects generate|import|list|show` as a user calls them: a box imported end to end (4-fold
# symmetry found by `auto`, usable grasps per stable pose), and every bad input giving exit 1
# with a message naming the file and the field, and nothing half-written.
set -uo pipefail
vantage=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"
check() { check_output "$@"; }  # NAME STATUS PATTERN COMMAND...
absent() {  # absent NAME PATH...
  local name=$1
  shift
  local p
  for p in "$@"; do
    if [ -e "$p" ]; then echo "FAIL $name: $p exists"; failures=$((failures + 1)); return; fi
  done
  echo "ok   $name"
}
db=$tmp/db
mkdir -p "$db"

# A closed 0.1 x 0.1 x 0.06 m box (outward triangles), an open one and one with a fin.
box_vertices='v -0.05 -0.05 0
v 0.05 -0.05 0
v 0.05 0.05 0
v -0.05 0.05 0
v -0.05 -0.05 0.06
v 0.05 -0.05 0.06
v 0.05 0.05 0.06
v -0.05 0.05 0.06'
box_sides='f 1 3 2
f 1 4 3
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8'
printf '%s\n%s\nf 5 6 7\nf 5 7 8\n' "$box_vertices" "$box_sides" >"$tmp/box.obj"
printf '%s\n%s\n' "$box_vertices" "$box_sides" >"$tmp/open.obj"
printf '%s\nv 0 -0.2 0\n%s\nf 5 6 7\nf 5 7 8\nf 1 2 9\n' "$box_vertices" "$box_sides" >"$tmp/fin.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\n' >"$tmp/points.obj"
printf 'ply\nthis is not a mesh at all\n' >"$tmp/garbage.ply"

check "import a box" 0 'box: [0-9]+ template points, [0-9]+ stable poses, [0-9]+ grasps' \
  "$vantage" objects import "$tmp/box.obj" --name box --db "$db"
check "list shows its 4-fold symmetry" 0 '^box .* 0:n-fold\(4\)' "$vantage" objects list --db "$db"
check "show lists usable grasps per pose" 0 'pose 0 .* of [0-9]+ grasps usable' \
  "$vantage" objects show box --db "$db"
absent "no staging folder left" "$db/.staging-box"
cp -r "$db/box" "$tmp/box_before"

# Bad meshes: exit 1, the file named, nothing written.
check "missing mesh" 1 "vantage: error: $tmp/none.obj: mesh file: file not found" \
  "$vantage" objects import "$tmp/none.obj" --name x --db "$db"
check "unreadable mesh" 1 "vantage: error: cannot read mesh $tmp/garbage.ply" \
  "$vantage" objects import "$tmp/garbage.ply" --name x --db "$db"
check "empty mesh" 1 "vantage: error: .*$tmp/points.obj" \
  "$vantage" objects import "$tmp/points.obj" --name x --db "$db"
check "open mesh is not manifold" 1 "vantage: error: .*$tmp/open.obj.*not a closed manifold" \
  "$vantage" objects import "$tmp/open.obj" --name x --db "$db"
check "edge of three triangles" 1 "vantage: error: .*$tmp/fin.obj.*not a closed manifold" \
  "$vantage" objects import "$tmp/fin.obj" --name x --db "$db"
check "unknown symmetry" 1 "vantage: error: --symmetry: unknown symmetry 'spiral'" \
  "$vantage" objects import "$tmp/box.obj" --name x --symmetry spiral --db "$db"
check "n-fold of order 1" 1 "vantage: error: --symmetry: unknown symmetry 'n-fold:1'" \
  "$vantage" objects import "$tmp/box.obj" --name x --symmetry n-fold:1 --db "$db"
check "bad class name" 1 "vantage: error: --name: 'Bad Name' is not a class name" \
  "$vantage" objects import "$tmp/box.obj" --name 'Bad Name' --db "$db"
check "--db is a file" 1 "vantage: error: .*$tmp/box.obj.*not a directory" \
  "$vantage" objects import "$tmp/box.obj" --name box --db "$tmp/box.obj"
absent "nothing written by failed imports" "$db/x" "$db/.staging-x" "$db/Bad Name"
check "the earlier class is untouched" 0 '' diff -r "$tmp/box_before" "$db/box"

# Bad database entries: list and show fail naming object.yaml and the field.
bad=$tmp/bad
edit() {  # edit SED_EXPRESSION: a fresh copy of the committed mug, object.yaml edited
  rm -rf "$bad"
  mkdir -p "$bad"
  cp -r "$root/assets/objects/mug" "$bad/mug"
  sed -i -E "$1" "$bad/mug/object.yaml"
}
edit '0,/opening_m: [0-9.]+/s//opening_m: 0.1200/'
check "grasp wider than the gripper (list)" 1 \
  "vantage: error: $bad/mug/object.yaml: field 'grasps\[0\].opening_m': opening 0.12 m is outside" \
  "$vantage" objects list --db "$bad"
check "grasp wider than the gripper (show)" 1 "$bad/mug/object.yaml: field 'grasps\[0\].opening_m'" \
  "$vantage" objects show mug --db "$bad"
edit 's/^name: mug$/name: [mug/'
check "malformed object.yaml" 1 "vantage: error: $bad/mug/object.yaml: malformed YAML" \
  "$vantage" objects list --db "$bad"
edit '0,/type: revolution/s//type: spiral/'
check "unknown symmetry type in object.yaml" 1 \
  "$bad/mug/object.yaml: field 'symmetry\[0\].type': unknown symmetry type 'spiral'" \
  "$vantage" objects show mug --db "$bad"
edit '0,/usable_grasps: \[g[0-9]+/s//usable_grasps: [g99/'
check "usable grasp that does not exist" 1 \
  "$bad/mug/object.yaml: field 'stable_poses\[0\].usable_grasps\[0\]': no grasp named 'g99'" \
  "$vantage" objects list --db "$bad"
edit '/usable_grasps/d'
check "stable pose without usable_grasps" 1 \
  "$bad/mug/object.yaml: field 'stable_poses\[0\].usable_grasps': missing" \
  "$vantage" objects list --db "$bad"
edit 's/^format_version: [0-9]+/format_version: 1/'
check "old format version" 1 "$bad/mug/object.yaml: field 'format_version': unsupported version 1" \
  "$vantage" objects list --db "$bad"
edit 's/^mesh: mesh.obj/mesh: nothing.obj/'
check "missing mesh file" 1 "$bad/mug/object.yaml: field 'mesh': file not found" \
  "$vantage" objects show mug --db "$bad"
check "unknown class" 1 "vantage: error: no object class 'teapot'" \
  "$vantage" objects show teapot --db "$root/assets/objects"
check "missing database" 1 "vantage: error: object database $tmp/nowhere: not a directory" \
  "$vantage" objects list --db "$tmp/nowhere"

# The class catalog `generate` reads: the shipped one regenerates the committed class byte for
# byte; a malformed entry exits 1 naming the file, line and field, and nothing is written.
check "generate a class from the shipped catalog" 0 '^cup: [0-9]+ template points' \
  "$vantage" objects generate --only cup --db "$tmp/gen"
check "it equals the committed class" 0 '' diff -r "$root/assets/objects/cup" "$tmp/gen/cup"
sed 's/reach_m: 0.032/reach_m: -0.032/' "$root/assets/classes/kitchen.yaml" >"$tmp/catalog.yaml"
check "malformed catalog entry" 1 \
  "vantage: error: $tmp/catalog.yaml:[0-9]+: mug.handles\[0\].reach_m: bad value '-0.032'" \
  "$vantage" objects generate --catalog "$tmp/catalog.yaml" --db "$tmp/gen_bad"
absent "nothing generated from a malformed catalog" "$tmp/gen_bad"
check "unknown --only class" 1 "vantage: error: --only: no class named 'teapot' in" \
  "$vantage" objects generate --only teapot --db "$tmp/gen_bad"
check "missing catalog" 1 "vantage: error: $tmp/none.yaml: class catalog: file not found" \
  "$vantage" objects generate --catalog "$tmp/none.yaml" --db "$tmp/gen_bad"

# Usage errors.
check "import without --name" 2 '' "$vantage" objects import "$tmp/box.obj" --db "$db"
check "objects without a subcommand" 2 '' "$vantage" objects
check "show without a name" 2 '' "$vantage" objects show --db "$db"

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
