#!/usr/bin/env bash
# Every kind of bad input the readers and options refuse (issue 21), as a user gives it: exit 1,
# one line "vantage: error: ..." naming the file and field (or option) and the allowed range,
# nothing written, no hang (each command runs under a 60 s timeout). README "Bad input" lists
# the same cases. Tests that need ../shared (the milk carton cloud) skip without it.
set -uo pipefail
vantage=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"
scene1=$root/assets/scenes/paper_scene_1.yaml

# refused NAME PATTERN OUTPUT COMMAND...: exit 1 within 60 s, exactly one "vantage: error:" line
# matching PATTERN, and OUTPUT (a path, or "-") does not exist afterwards.
refused() {
  local name=$1 pattern=$2 output=$3
  shift 3
  local status
  LAST_OUT=$(timeout 60 "$@" 2>&1)
  status=$?
  local errors
  errors=$(grep -c '^vantage: error: ' <<<"$LAST_OUT")
  if [ "$status" != 1 ]; then
    _fail "$name: exit $status (expected 1)"
  elif [ "$errors" != 1 ]; then
    _fail "$name: $errors 'vantage: error:' lines (expected 1)"
  elif ! grep -E '^vantage: error: ' <<<"$LAST_OUT" | grep -qE -- "$pattern"; then
    _fail "$name: the error lacks /$pattern/"
  elif [ "$output" != - ] && [ -e "$output" ]; then
    _fail "$name: $output was written"
  else
    echo "ok   $name"
  fi
}

# --- files that are not what they claim ------------------------------------------------------
mkfifo "$tmp/fifo.yaml"
refused "a FIFO as --scene" "fifo.yaml: scene file: is a FIFO" "$tmp/s.pcd" \
  "$vantage" scan --scene "$tmp/fifo.yaml" --out "$tmp/s.pcd"
refused "a directory as --scene" "$tmp: scene file: is a directory" "$tmp/s.pcd" \
  "$vantage" scan --scene "$tmp" --out "$tmp/s.pcd"
refused "a device as --params" "/dev/zero: params file: is a device" "$tmp/e" \
  "$vantage" episode --scene "$scene1" --params /dev/zero --out "$tmp/e"
refused "a README as a PCD" "README.md:[0-9]+: not a valid PCD file: unexpected header line" \
  "$tmp/p.json" "$vantage" perceive --cloud "$root/README.md" --hint 0,0,0 --out "$tmp/p.json"
printf 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 5\nPOINTS -5\nDATA ascii\n' \
  >"$tmp/negative.pcd"
refused "POINTS -5" "negative.pcd:6: .*POINTS: one integer in \[0, 20000000\]" "$tmp/p.json" \
  "$vantage" perceive --cloud "$tmp/negative.pcd" --hint 0,0,0 --out "$tmp/p.json"
printf 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 4000000000\nDATA binary\n' \
  >"$tmp/huge.pcd"
refused "POINTS 4e9" "huge.pcd:6: .*POINTS: one integer in \[0, 20000000\]" "$tmp/p.json" \
  "$vantage" perceive --cloud "$tmp/huge.pcd" --hint 0,0,0 --out "$tmp/p.json"
printf 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1000\nPOINTS 1000\nDATA binary\n0123' \
  >"$tmp/short.pcd"
refused "binary data shorter than POINTS" "short.pcd: .*needs 12000 bytes, the file holds 4" \
  "$tmp/p.json" "$vantage" perceive --cloud "$tmp/short.pcd" --hint 0,0,0 --out "$tmp/p.json"
refused "a directory as --cloud" "is a directory" "$tmp/p.json" \
  "$vantage" perceive --cloud "$tmp" --hint 0,0,0 --out "$tmp/p.json"
printf 'VERSION 0.7\nFIELDS x y z vp_x vp_y vp_z label\nSIZE 4 4 4 4 4 4 4\nTYPE F F F F F F U\nWIDTH 1\nPOINTS 1\nDATA ascii\nnan 0 0.8 1 0 1 2\n' \
  >"$tmp/nan.pcd"
refused "a NaN point in a laser cloud" "nan.pcd: point 0 has a non-finite coordinate" \
  "$tmp/r.png" "$vantage" render --scene "$scene1" --cloud "$tmp/nan.pcd" --out "$tmp/r.png"

# --- sizes beyond their bounds ---------------------------------------------------------------
refused "scan --lines 10000000" "laser parameter lines = 10000000: must lie in \[1, 10000\]" \
  "$tmp/s.pcd" "$vantage" scan --scene "$scene1" --lines 10000000 --out "$tmp/s.pcd"
refused "scan rays beyond 4 million" "more than the 4000000 a sweep may cast" "$tmp/s.pcd" \
  "$vantage" scan --scene "$scene1" --lines 9000 --out "$tmp/s.pcd"
refused "episode --objects 100000" "--objects: 100000 is not a finite number in \[1, 100\]" \
  "$tmp/e" "$vantage" episode --seed 1 --objects 100000 --out "$tmp/e"
refused "render --size 100000x100000" "--size: .*must lie in \[1, 8192\]" "$tmp/r.png" \
  "$vantage" render --scene "$scene1" --size 100000x100000 --out "$tmp/r.png"

for option in --jobs --threads-per-episode; do
  refused "campaign $option 0" "$option: 0 is not a finite number in \[1, " "$tmp/c" \
    "$vantage" campaign --seeds 0..1 "$option" 0 --out "$tmp/c"
done
refused "campaign --array-tasks 0" "--array-tasks: 0 is not a finite number in \[1, 10000\]" \
  "$tmp/c" "$vantage" campaign --seeds 0..1 --slurm --no-submit --array-tasks 0 --out "$tmp/c"
refused "campaign --objects 100000..100001" "--objects: 100000..100001 goes beyond the 100" \
  "$tmp/c" "$vantage" campaign --seeds 0..1 --objects 100000..100001 --out "$tmp/c"

# --- numbers that are not finite or out of range ---------------------------------------------
for value in nan inf -1 0 601; do
  refused "--settle-timeout $value" "--settle-timeout: .* is not a finite number in \(0, 600\]" \
    "$tmp/e" "$vantage" episode --scene "$scene1" --settle-timeout "$value" --out "$tmp/e"
done
params() {  # params NAME YAML PATTERN
  printf '%s\n' "$2" >"$tmp/params.yaml"
  refused "$1" "$3" "$tmp/e" "$vantage" episode --scene "$scene1" --params "$tmp/params.yaml" \
    --out "$tmp/e"
}
params "perception voxel_m: .nan" "perception: {voxel_m: .nan}" \
  "params.yaml: perception: field 'voxel_m': bad value '.nan': must be finite and lie in \[0, 1\]"
params "perception RANSAC iterations 1e9" "perception: {table_ransac_iterations: 1000000000}" \
  "field 'table_ransac_iterations': .*\(0, 100000\]"
params "perception symmetric_poses 2e9" "perception: {symmetric_poses: 2000000000}" \
  "field 'symmetric_poses': .*\(0, 360\]"
params "decision .inf" "decision: {refine_max_move_m: .inf}" \
  "params.yaml: decision.refine_max_move_m: '.inf' is not finite"
params "decision grid too large" "decision: {grid: {base_steps_each_side: 100000}}" \
  "grid.base_steps_each_side = 100000 is outside \[0, 100\]"

# --- scene files ----------------------------------------------------------------------------
cat >"$tmp/below.yaml" <<'YAML'
objects:
  - {name: cup_0, class: cup, pose: {position: [0.0, 0.0, -0.3], quaternion_wxyz: [1, 0, 0, 0]}}
target: cup_0
YAML
refused "an object below the floor" "below.yaml:2: objects\[0\].pose.position\[2\]: must lie in \[0, 5\], got -0.3" \
  "$tmp/s.pcd" "$vantage" scan --scene "$tmp/below.yaml" --out "$tmp/s.pcd"
sed 's/\[0.0, 0.0, -0.3\]/[1e5, 0.0, 0.8]/' "$tmp/below.yaml" >"$tmp/far.yaml"
refused "an object 100 km out" "far.yaml:2: objects\[0\].pose.position\[0\]: must lie in \[-20, 20\]" \
  "$tmp/s.pcd" "$vantage" scan --scene "$tmp/far.yaml" --out "$tmp/s.pcd"

# --- object databases -----------------------------------------------------------------------
cp -r "$root/assets/objects/mug" "$tmp/db_key_mug"
mkdir -p "$tmp/db_key" && mv "$tmp/db_key_mug" "$tmp/db_key/mug"
sed -i 's/^mass_kg:/mas_kg: 1\nmass_kg:/' "$tmp/db_key/mug/object.yaml"
refused "an unknown key in object.yaml" "db_key/mug/object.yaml: field 'mas_kg': unknown key" - \
  "$vantage" objects list --db "$tmp/db_key"
mkdir -p "$tmp/db_up" && cp -r "$root/assets/objects/mug" "$tmp/db_up/mug"
cp "$tmp/db_up/mug/mesh.obj" "$tmp/db_up/outside.obj"
sed -i 's|^mesh: mesh.obj|mesh: ../outside.obj|' "$tmp/db_up/mug/object.yaml"
refused "a mesh path leaving the class folder" "field 'mesh': '../outside.obj' leaves the class folder" - \
  "$vantage" objects list --db "$tmp/db_up"

# --- the importer ---------------------------------------------------------------------------
cat >"$tmp/box.obj" <<'OBJ'
v -0.03 -0.03 0
v 0.03 -0.03 0
v 0.03 0.03 0
v -0.03 0.03 0
v -0.03 -0.03 0.05
v 0.03 -0.03 0.05
v 0.03 0.03 0.05
v -0.03 0.03 0.05
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8
OBJ
db=$tmp/db_import
for mass in nan 0 -1 100; do
  refused "import --mass $mass" "--mass: .* kg is not a finite number in \(0, 50\]" "$db/box" \
    "$vantage" objects import "$tmp/box.obj" --name box --mass "$mass" --db "$db"
done
refused "import --scale 0" "--scale: 0 is not a finite number in \(0, 1000\]" "$db/box" \
  "$vantage" objects import "$tmp/box.obj" --name box --scale 0 --db "$db"
refused "import a mesh in mm without --scale" "box.obj: its largest extent is 60 m .*tabletop range" \
  "$db/box" "$vantage" objects import "$tmp/box.obj" --name box --scale 1000 --db "$db"
sed 's/^v -0.03 -0.03 0$/v nan -0.03 0/' "$tmp/box.obj" >"$tmp/nan.obj"
refused "import a NaN vertex" "nan.obj: vertex [0-9]+ is not finite" "$db/box" \
  "$vantage" objects import "$tmp/nan.obj" --name box --db "$db"
refused "import --up w" "--up: unknown axis 'w'" "$db/box" \
  "$vantage" objects import "$tmp/box.obj" --name box --up w --db "$db"
check_output "import reports progress on stderr" 0 "^import: read 12 triangles" \
  timeout 120 "$vantage" objects import "$tmp/box.obj" --name box --fill shell --db "$db"
expect_in_output "progress reaches the last stage" "^import: stable poses, template cloud and grasps"

# --- perception statuses on real clouds (../shared) ------------------------------------------
milk=$root/../shared/data/pcl/milk.pcd
if [ -f "$milk" ]; then
  # An isolated milk carton: its face was taken for the table (status ok, zero hypotheses).
  check_output "a carton alone has no table" 1 "no_table_plane: the plane below the target .* too small to be a table" \
    "$vantage" perceive --cloud "$milk" --hint -0.0562,-0.1368,0.7742 --out "$tmp/milk.json"
  expect_in_output "the status is written" "status written to"
  grep -q '"status": "no_table_plane"' "$tmp/milk.json" && echo "ok   milk.json says no_table_plane" \
    || { echo "FAIL milk.json says no_table_plane"; failures=$((failures + 1)); }
else
  echo "skip the milk carton cloud: ../shared is absent"
fi

[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "all bad inputs refused"
