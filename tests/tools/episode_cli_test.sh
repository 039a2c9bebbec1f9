#!/usr/bin/env bash
# `vantage episode` as a user calls it: bad input fails with a clear message, a non-zero exit
# and no episode.json; a finished episode exits 0; the same scene and options give the same
# episode.json (apart from the `timings` object) for 1 and 2 threads.
set -uo pipefail
vantage=$1
root=$2
fixtures=$root/tests/tools/fixtures/episode
scene1=$root/assets/scenes/paper_scene_1.yaml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/lib.sh"
expect_no_json() {  # expect_no_json NAME DIR
  if [ -e "$2/episode.json" ] || compgen -G "$2/.episode.json*" >/dev/null; then
    echo "FAIL $1: $2 holds an episode.json"
    failures=$((failures + 1))
  else
    echo "ok   $1"
  fi
}

# --- bad input ------------------------------------------------------------------------------
check "unknown policy" 1 "$vantage" episode --scene "$scene1" --policy nope --out "$tmp/a"
expect_in_output "unknown policy is named" "nope"
expect_no_json "unknown policy writes no episode.json" "$tmp/a"

check "unknown ablation" 1 "$vantage" episode --scene "$scene1" --ablate nope --out "$tmp/b"
expect_in_output "unknown ablation is named" "nope"
expect_no_json "unknown ablation writes no episode.json" "$tmp/b"

check "unknown scene key" 1 "$vantage" episode --scene "$fixtures/unknown_key.yaml" --out "$tmp/c"
expect_in_output "the scene file and key are named" "unknown_key.yaml.*tabel"
expect_no_json "scene error writes no episode.json" "$tmp/c"

check "missing scene file" 1 "$vantage" episode --scene "$tmp/none.yaml" --out "$tmp/d"
expect_in_output "the missing file is named" "none.yaml"

check "target hidden completely" 1 "$vantage" episode --scene "$fixtures/hidden_target.yaml" \
  --out "$tmp/e"
expect_in_output "hidden target is reported" "hidden completely"
expect_no_json "hidden target writes no episode.json" "$tmp/e"

check "clutter that does not settle" 1 "$vantage" episode --scene "$fixtures/dropped.yaml" \
  --settle-timeout 0.05 --out "$tmp/f"
expect_in_output "not settling is reported" "did not settle"
expect_no_json "not settling writes no episode.json" "$tmp/f"

touch "$tmp/file"
check "unwritable output directory" 1 "$vantage" episode --scene "$scene1" --out "$tmp/file/out"
expect_in_output "the directory is named" "file/out"

printf 'decision:\n  belief: {fitness_threshold_m: -1}\n' >"$tmp/bad_params.yaml"
check "invalid parameter" 1 "$vantage" episode --scene "$scene1" --params "$tmp/bad_params.yaml" \
  --out "$tmp/g"
expect_in_output "the parameter is named" "bad_params.yaml.*fitness_threshold_m"
expect_no_json "invalid parameter writes no episode.json" "$tmp/g"

check "no scene and no seed is an error" 1 "$vantage" episode --out "$tmp/h"
check "--graspable without --seed is an error" 1 "$vantage" episode --scene "$scene1" \
  --graspable --out "$tmp/i"
expect_in_output "--graspable names --seed" "give it with --seed"
expect_no_json "--graspable with --scene writes no episode.json" "$tmp/i"

# --- --graspable: seed 4's first target (a bowl) cannot be grasped even knowing its pose ----
check "seed 4" 0 "$vantage" episode --seed 4 --policy bfs --max-observations 1 --out "$tmp/s4"
check "seed 4 --graspable" 0 "$vantage" episode --seed 4 --graspable --policy bfs \
  --max-observations 1 --out "$tmp/s4g"
check "--graspable picks another target of the same scene" 0 python3 - "$tmp/s4/episode.json" \
  "$tmp/s4g/episode.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["truth"]["oracle_graspable"] is False and a["truth"]["oracle_grasp"] is None, a["truth"]
assert b["truth"]["oracle_graspable"] is True and b["truth"]["oracle_grasp"], b["truth"]
assert a["truth"]["target"] != b["truth"]["target"]
assert a["inputs"]["scene"] == "seed-4" and b["inputs"]["scene"] == "seed-4-graspable"
PY

# --- a finished episode, twice: 1 and 2 threads ----------------------------------------------
check "episode, 1 thread" 0 "$vantage" episode --scene "$scene1" --max-observations 2 \
  --threads 1 --out "$tmp/t1"
expect_in_output "prints a result line" "^result (success|wrong_class|wrong_pose|infeasible_grasp|gave_up|budget_exhausted) "
check "episode, 2 threads" 0 "$vantage" episode --scene "$scene1" --max-observations 2 \
  --threads 2 --out "$tmp/t2"
check "episode.json is identical apart from timings" 0 python3 - "$tmp/t1/episode.json" \
  "$tmp/t2/episode.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for d in (a, b):
    assert d["schema"] == "vantage.episode/3", d["schema"]
    assert d["timings"]["threads"] in (1, 2)
    del d["timings"]
if a != b:
    for key in a:
        if a[key] != b.get(key):
            print("differs in", key)
    sys.exit(1)
PY

# --- the plots the default episode writes (tools/plot_episode.py reads this episode.json) --------
check "an episode with --plots" 0 "$vantage" episode --scene "$root/assets/scenes/paper_scene_4.yaml" \
  --max-observations 1 --plots --out "$tmp/plots"
for png in utility.png probabilities.png; do
  if [ -s "$tmp/plots/$png" ]; then echo "ok   --plots wrote $png"; else
    echo "FAIL --plots wrote no $png"
    failures=$((failures + 1))
  fi
done

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all episode CLI checks passed"
