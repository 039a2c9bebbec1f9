#!/usr/bin/env bash
# `vantage campaign` as a user calls it, with the stand-in worker (tests/sim/campaign/
# fake_episode.cc) in place of `vantage episode` (VANTAGE_CAMPAIGN_WORKER): plain progress lines
# when stderr is not a terminal, kill -9 then --resume, a crashing and a hanging worker, shards
# merged, the Slurm array script run task by task without Slurm, and every bad input giving a
# clear message and a non-zero exit.
set -uo pipefail
vantage=$1
fake=$2
export VANTAGE_CAMPAIGN_WORKER=$fake
source "$(dirname "$0")/lib.sh"
check() { check_output "$@"; }  # NAME STATUS PATTERN COMMAND...
source "$(dirname "$0")/campaign_lib.sh"  # with_scratch_dir, fail, lines, same_results, workers_left
with_scratch_dir

# --- a whole campaign; progress on a pipe is plain lines ------------------------------------------
check "campaign of 12 seeds x 2 policies" 0 '24 ran, 0 already done, of 24' \
  "$vantage" campaign --seeds 0..11 --policies greedy,bfs --jobs 2 --out "$tmp/ref"
"$vantage" campaign --seeds 0..11 --policies greedy,bfs --jobs 2 --out "$tmp/progress" \
  --progress-every 0.05 --episode-arg=--sleep-ms --episode-arg=40 >/dev/null 2>"$tmp/progress.err"
check "results.jsonl has 24 lines" 0 '' test "$(lines "$tmp/ref/results.jsonl")" = 24
check "summary.json and summary.md written" 0 '' test -s "$tmp/ref/summary.json" -a -s "$tmp/ref/summary.md"
check "summary counts both policies" 0 '"greedy"' cat "$tmp/ref/summary.json"
check "progress: no carriage return when not a TTY" 1 '' grep -q $'\r' "$tmp/progress.err"
check "progress: no bar when not a TTY" 1 '' grep -qF '[#' "$tmp/progress.err"
check "progress: periodic plain lines" 0 '' test "$(grep -cE '^[0-9]+/24  ' "$tmp/progress.err")" -ge 3
check "progress: success so far per policy" 0 '^[0-9]+/24  bfs [0-9]+%  greedy [0-9]+%' cat "$tmp/progress.err"
check "progress: the last line is 24/24" 0 '^24/24 ' tail -n 1 "$tmp/progress.err"
check "progress: an ETA while running" 0 'ETA [0-9]+ s' cat "$tmp/progress.err"
check "--threads-per-episode" 0 '1 ran' "$vantage" campaign --seeds 0..0 --policies greedy \
  --jobs 2 --threads-per-episode 3 --out "$tmp/tpe"
check "... reaches the episode's --threads" 0 ' --threads 3( |$)' cat "$tmp/tpe/episodes/seed-0-greedy/worker.log"
check "--failure-snapshots at the end of a campaign" 0 're-running seed-3-greedy \(gave_up\) with snapshots' \
  "$vantage" campaign --seeds 0..3 --policies greedy --jobs 2 --failure-snapshots 1 --out "$tmp/fsnap"
check "... writes the failure's snapshot" 0 '' test -s "$tmp/fsnap/failures/seed-3-greedy/step_0.png"
check "... and lists it" 0 '"reproduced": true' cat "$tmp/fsnap/failures/index.json"
check "... but not its campaign episode" 0 '' test ! -e "$tmp/fsnap/episodes/seed-3-greedy/step_0.png"
check "--failure-snapshots with --slurm is a usage error" 2 '' "$vantage" campaign --seeds 0..3 \
  --policies greedy --slurm --no-submit --failure-snapshots 1 --out "$tmp/fsnap-slurm"
check "without it: the cores / --jobs, at least 1" 0 ' --threads [0-9]+( |$)' \
  cat "$tmp/ref/episodes/seed-0-greedy/worker.log"
# On a terminal (script(1) from util-linux gives the campaign a pseudo-terminal): a bar redrawn
# in place.
if command -v script >/dev/null 2>&1; then
  script -qec "$(printf '%q ' "$vantage" campaign --seeds 0..3 --policies greedy,bfs --jobs 1 \
    --out "$tmp/tty" --episode-arg=--sleep-ms --episode-arg=30)" /dev/null </dev/null >"$tmp/tty.out"
  check "TTY: a bar redrawn with carriage returns" 0 $'\r\\[#+\\.+\\] [0-9]/8  ' cat "$tmp/tty.out"
  check "TTY: the full bar at the end" 0 '\[#{24}\] 8/8  bfs 75%  greedy 75%' cat "$tmp/tty.out"
  check "TTY: the campaign ran" 0 '8 ran, 0 already done, of 8' cat "$tmp/tty.out"
fi

# --- kill -9 in the middle, then --resume -------------------------------------------------------
"$vantage" campaign --seeds 0..11 --policies greedy,bfs --jobs 2 --out "$tmp/killed" \
  --episode-arg=--sleep-ms --episode-arg=150 >/dev/null 2>&1 &
bg_pid=$!
for _ in $(seq 300); do
  [ "$(lines "$tmp/killed/results.jsonl")" -ge 6 ] && break
  sleep 0.02
done
kill -9 "$bg_pid"
wait "$bg_pid" 2>/dev/null
bg_pid=
before=$(lines "$tmp/killed/results.jsonl")
check "killed mid-way ($before of 24 written)" 0 '' test "$before" -ge 6 -a "$before" -lt 24
sleep 0.2
check "no worker outlives the killed campaign" 0 '' test "$(workers_left "$tmp/killed")" = 0
printf '{"seed":11,"policy":"gr' >>"$tmp/killed/results.jsonl"  # a torn last line
"$vantage" campaign --seeds 0..11 --policies greedy,bfs --jobs 2 --out "$tmp/killed" --resume \
  --episode-arg=--sleep-ms --episode-arg=150 >"$tmp/resume.out" 2>"$tmp/resume.err"
check "--resume exits 0" 0 '' test $? = 0
check "--resume runs only what is missing" 0 "$((24 - before)) ran, $before already done, of 24" \
  cat "$tmp/resume.out"
check "resumed progress counts the earlier results too" 0 '' \
  test "$(tail -n 1 "$tmp/resume.err")" = "$(tail -n 1 "$tmp/progress.err")"
check "progress: the final line once" 0 '' test "$(grep -c '^24/24' "$tmp/resume.err")" = 1
check "exactly 24 lines after the resume (torn line dropped)" 0 '' \
  test "$(lines "$tmp/killed/results.jsonl")" = 24
same_results "killed + resumed equals the uninterrupted run" "$tmp/killed" "$tmp/ref"
check "a second --resume has nothing to do" 0 '0 ran, 24 already done' \
  "$vantage" campaign --seeds 0..11 --policies greedy,bfs --out "$tmp/killed" --resume \
  --episode-arg=--sleep-ms --episode-arg=150

# --- SIGINT and SIGTERM: workers stopped, summary and run record written, exit 128 + N ----------
# (set -m: a background job of a script would otherwise start with SIGINT ignored.)
for sig in INT TERM; do
  set -m
  "$vantage" campaign --seeds 0..11 --policies greedy,bfs --jobs 2 --out "$tmp/sig$sig" \
    --episode-arg=--sleep-ms --episode-arg=150 >"$tmp/sig$sig.out" 2>"$tmp/sig$sig.err" &
  bg_pid=$!
  set +m
  for _ in $(seq 300); do [ "$(lines "$tmp/sig$sig/results.jsonl")" -ge 4 ] && break; sleep 0.02; done
  kill -"$sig" "$bg_pid"
  wait "$bg_pid"
  status=$?
  bg_pid=
  done_lines=$(lines "$tmp/sig$sig/results.jsonl")
  expected=$((128 + $(kill -l "$sig")))
  check "SIG$sig: exit $expected" 0 '' test "$status" = "$expected"
  check "SIG$sig: one line naming the signal" 0 "^vantage: error: campaign .*sig$sig stopped by SIG$sig with [0-9]+ episodes not done" \
    tail -n 1 "$tmp/sig$sig.err"
  check "SIG$sig: stopped mid-way ($done_lines of 24)" 0 '' test "$done_lines" -ge 4 -a "$done_lines" -lt 24
  check "SIG$sig: the summary counts what is done" 0 "\"episodes\": $done_lines," cat "$tmp/sig$sig/summary.json"
  check "SIG$sig: the run record counts it too" 0 "^\\{\"ran\":$done_lines," cat "$tmp/sig$sig/runs.jsonl"
  check "SIG$sig: no worker is left" 0 '' test "$(workers_left "$tmp/sig$sig")" = 0
  check "SIG$sig: no stopped worker recorded as an error" 1 '' grep -q '"result":"error"' "$tmp/sig$sig/results.jsonl"
  check "SIG$sig: --resume finishes it" 0 "$((24 - done_lines)) ran, $done_lines already done" \
    "$vantage" campaign --seeds 0..11 --policies greedy,bfs --jobs 2 --out "$tmp/sig$sig" --resume \
    --episode-arg=--sleep-ms --episode-arg=150
  same_results "SIG$sig + --resume equals the uninterrupted run" "$tmp/sig$sig" "$tmp/ref"
done

# --- environmental failures (disk full, a worker killed from outside) are redone by --resume ---
check "a full disk and a kill: exit 1, named" 1 \
  'vantage: error: campaign .*env: 6 episodes failed for an environmental reason' \
  env FAKE_EPISODE_NOSPACE=3 FAKE_EPISODE_NOSPACE_TEXT=5 FAKE_EPISODE_SIGTERM=7 \
  "$vantage" campaign --seeds 0..11 --policies greedy,bfs --jobs 2 --out "$tmp/env"
check "... every result line is written" 0 '' test "$(lines "$tmp/env/results.jsonl")" = 24
check "... marked environmental" 0 '' test "$(grep -c '"environmental":true' "$tmp/env/results.jsonl")" = 6
check "... the disk-full reason kept" 0 '"seed":3,"policy":"greedy","result":"error","reason":"worker exited with status 75: vantage: error: cannot write .*No space left on device' \
  cat "$tmp/env/results.jsonl"
check "... left out of the summary" 0 '"to_redo": 6' cat "$tmp/env/summary.json"
check "--resume redoes them" 0 '6 ran, 18 already done, of 24' \
  "$vantage" campaign --seeds 0..11 --policies greedy,bfs --jobs 2 --out "$tmp/env" --resume
same_results "redone environmental failures equal the undisturbed run" "$tmp/env" "$tmp/ref"

# --- results.jsonl lines that cannot count: refused with their line, or --repair ----------------
cp -r "$tmp/ref" "$tmp/bad"
rm -f "$tmp/bad/.lock"
head -n 20 "$tmp/ref/results.jsonl" >"$tmp/bad/results.jsonl"
sed -n 3p "$tmp/ref/results.jsonl" >>"$tmp/bad/results.jsonl"                           # line 21: repeat
printf 'garbage\n' >>"$tmp/bad/results.jsonl"                                            # line 22
head -c 64 /bin/sh | tr '\n' ' ' >>"$tmp/bad/results.jsonl"; echo >>"$tmp/bad/results.jsonl"  # line 23: binary
sed -n 1p "$tmp/ref/results.jsonl" | sed 's/"seed":[0-9]*/"seed":57/' >>"$tmp/bad/results.jsonl"  # line 24
cp "$tmp/bad/results.jsonl" "$tmp/bad-results.before"
check "--resume over bad lines is refused, naming the first line" 1 \
  "vantage: error: .*bad/results.jsonl: line 21: repeats line 3 .*\(and 3 more bad lines: 22, 23, 24\); nothing was run: .*--repair" \
  "$vantage" campaign --seeds 0..11 --policies greedy,bfs --out "$tmp/bad" --resume
check "... results.jsonl untouched" 0 '' cmp "$tmp/bad/results.jsonl" "$tmp/bad-results.before"
check "an empty --out is refused" 1 'vantage: error: --out: empty path' \
  "$vantage" campaign --seeds 0..1 --policies greedy --out ''
check "a shard count past int is refused, not wrapped" 1 "--shard: '0/4294967297' has more than 10000000 shards" \
  "$vantage" campaign --seeds 0..1 --policies greedy --shard 0/4294967297 --out "$tmp/x7"
mkdir -p "$tmp/cj" && cp "$tmp/ref/campaign.json" "$tmp/cj/" && : >"$tmp/cj/episodes"
check "a file where episodes/ goes: named, no library text" 1 \
  "^vantage: error: cannot make directory .*cj/episodes: (File exists|Not a directory|a file is in the way)\$" \
  "$vantage" campaign --seeds 0..11 --policies greedy,bfs --out "$tmp/cj" --resume
printf 'garbage' >"$tmp/cj/campaign.json"
check "a campaign.json that is no JSON" 1 '^vantage: error: .*cj/campaign.json: not JSON \(byte 1\): not a campaign.json$' \
  "$vantage" campaign --seeds 0..11 --policies greedy,bfs --out "$tmp/cj" --resume
sed 's/"shard": \[/"shard": [7, 0, /' "$tmp/ref/campaign.json" >"$tmp/cj/campaign.json"
check "a campaign.json with shard 7/0" 1 "^vantage: error: .*cj/campaign.json: field 'shard': out of range\$" \
  "$vantage" campaign --seeds 0..11 --policies greedy,bfs --out "$tmp/cj" --resume
check "--repair without --resume is a usage error" 2 '' \
  "$vantage" campaign --seeds 0..11 --policies greedy,bfs --out "$tmp/bad" --repair
check "--resume --repair moves them aside and runs the rest" 0 '4 ran, 20 already done, of 24' \
  "$vantage" campaign --seeds 0..11 --policies greedy,bfs --out "$tmp/bad" --resume --repair
expect_in_output "... with a note per line" \
  'vantage: note: .*bad/results.jsonl: line 24: seed 57 is outside the campaign.s seeds 0..11: moved to results.rejected.jsonl'
check "... the rejected lines kept with their numbers" 0 '' test "$(grep -c '"line":2[1-4],' "$tmp/bad/results.rejected.jsonl")" = 4
same_results "repaired equals the uninterrupted run" "$tmp/bad" "$tmp/ref"

# --- one directory, one run at a time (a lock the kernel drops even after kill -9) ---------------
"$vantage" campaign --seeds 0..11 --policies greedy --jobs 1 --out "$tmp/busy" \
  --episode-arg=--sleep-ms --episode-arg=400 >/dev/null 2>&1 &
bg_pid=$!
# 12 x 400 ms: still running when the second run has waited its 2 s for the lock and gives up.
for _ in $(seq 200); do [ -s "$tmp/busy/.lock" ] && break; sleep 0.02; done
check "a second run on a directory in use is refused, naming the holder" 1 \
  "busy is in use by another vantage campaign \(pid $bg_pid\)" \
  "$vantage" campaign --seeds 0..11 --policies greedy --out "$tmp/busy" --resume \
  --episode-arg=--sleep-ms --episode-arg=400
kill -9 "$bg_pid"
check "right after kill -9 (not yet waited for) the directory is free again" 0 ' already done, of 12' \
  "$vantage" campaign --seeds 0..11 --policies greedy --out "$tmp/busy" --resume \
  --episode-arg=--sleep-ms --episode-arg=400
wait "$bg_pid" 2>/dev/null
bg_pid=
check "each item once after all that" 0 '' test "$(lines "$tmp/busy/results.jsonl")" = 12

# --- a crashing and a hanging worker ------------------------------------------------------------
check "crash and hang: the campaign finishes" 0 '12 ran' \
  "$vantage" campaign --seeds 0..5 --policies greedy,bfs --jobs 2 --out "$tmp/faults" \
  --episode-timeout 1 --episode-arg=--crash-seed --episode-arg=2 \
  --episode-arg=--hang-seed --episode-arg=4
check "every item recorded once" 0 '' test "$(lines "$tmp/faults/results.jsonl")" = 12
check "the crash is an error with its signal" 0 \
  '"seed":2,"policy":"greedy","result":"error","reason":"worker killed by signal 6' \
  cat "$tmp/faults/results.jsonl"
check "the hang is a timeout" 0 '"seed":4,"policy":"bfs","result":"timeout","reason":"worker exceeded the episode timeout of 1 s' \
  cat "$tmp/faults/results.jsonl"
check "the others finish" 0 '"seed":5,"policy":"bfs","result":"success"' cat "$tmp/faults/results.jsonl"
check "no hung worker is left" 0 '' test "$(workers_left "$tmp/faults")" = 0
check "the summary counts the failures" 0 '"timeout"' cat "$tmp/faults/summary.json"

# --- shards 0/2 and 1/2, merged ------------------------------------------------------------------
check "shard 0/2" 0 '12 ran, 0 already done, of 12' \
  "$vantage" campaign --seeds 0..11 --policies greedy,bfs --jobs 2 --shard 0/2 --out "$tmp/s0"
check "shard 1/2" 0 '12 ran' \
  "$vantage" campaign --seeds 0..11 --policies greedy,bfs --jobs 1 --shard 1/2 --out "$tmp/s1"
check "merge" 0 'merged 24 results' \
  "$vantage" campaign merge --out "$tmp/merged" "$tmp/s0" "$tmp/s1"
same_results "merged shards equal the unsharded run" "$tmp/merged" "$tmp/ref"
check "merged summary equals the unsharded one (throughput aside)" 0 '' python3 -c '
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
for j in (a, b): j.pop("throughput", None)
sys.exit(a != b)' "$tmp/merged/summary.json" "$tmp/ref/summary.json"
check "merged summary: throughput of the 2 shards" 0 '"shards": 2' cat "$tmp/merged/summary.json"
check "merged summary: Σ episodes / Σ shard wall times" 0 \
  'Throughput: [0-9.]+ episodes/hour per shard process \(Σ episodes / Σ shard wall times: 24 episodes in [0-9.]+ s over 2 shards' \
  cat "$tmp/merged/summary.md"
check "each shard's run recorded" 0 '"ran":12,' cat "$tmp/s0/runs.jsonl"
check "merge without --out is a usage error" 2 'out is required' \
  "$vantage" campaign merge "$tmp/s0" "$tmp/s1"
check "merge of one shard is refused as incomplete" 1 '12 of 24 \(seed/policy\) results are missing \(1/greedy, 1/bfs' \
  "$vantage" campaign merge --out "$tmp/half" "$tmp/s0"
check "nothing written by the refused merge" 1 '' test -e "$tmp/half/results.jsonl"
check "merge --partial takes it" 0 'merged 12 results .*\(12 missing\)' \
  "$vantage" campaign merge --partial --out "$tmp/half" "$tmp/s0"
check "merging campaigns with other options is refused" 1 'was made with other options: --seeds: 0..5 vs 0..11' \
  "$vantage" campaign merge --out "$tmp/m2" "$tmp/s0" "$tmp/faults"
check "merging a directory that is no campaign" 1 'is not a campaign directory' \
  "$vantage" campaign merge --out "$tmp/m3" "$tmp/s0" "$tmp"

# --- the Slurm array script, run task by task without Slurm -------------------------------------
check "--slurm --no-submit writes the script" 0 'wrote .*campaign.sbatch \(4 of 4 array tasks\)' \
  "$vantage" campaign --seeds 0..11 --policies greedy,bfs --out "$tmp/sl" --slurm --no-submit \
  --array-tasks 4 --partition short --slurm-arg=--time=00:10:00 --jobs 2
script=$tmp/sl/slurm/campaign.sbatch
check "script: array of 4 tasks" 0 '^#SBATCH --array=0-3$' cat "$script"
check "script: partition" 0 '^#SBATCH --partition=short$' cat "$script"
check "script: extra sbatch option" 0 '^#SBATCH --time=00:10:00$' cat "$script"
check "script: cpus per task" 0 '^#SBATCH --cpus-per-task=2$' cat "$script"
check "script: task i runs shard i/4 and resumes" 0 '--shard "\$shard/4" --resume --out' cat "$script"
check "script: bash syntax" 0 '' bash -n "$script"
for i in 0 1 2; do
  SLURM_ARRAY_TASK_ID=$i bash "$script" >"$tmp/sl-task-$i.log" 2>&1 || fail "script task $i"
done
check "--resume --no-submit: only the unfinished task is left" 0 '\(1 of 4 array tasks\)' \
  "$vantage" campaign --seeds 0..11 --policies greedy,bfs --out "$tmp/sl" --slurm --no-submit --resume
check "script: only task 3" 0 '^#SBATCH --array=3$' cat "$script"
check "merging 3 of 4 shards is refused" 1 '6 of 24 \(seed/policy\) results are missing' \
  "$vantage" campaign merge --out "$tmp/sl" "$tmp"/sl/shards/shard-*
SLURM_ARRAY_TASK_ID=3 bash "$script" >"$tmp/sl-task-3.log" 2>&1 || fail "script task 3"
check "--resume after the last task merges the shards" 0 'every shard .* is complete; nothing to submit' \
  "$vantage" campaign --seeds 0..11 --policies greedy,bfs --out "$tmp/sl" --slurm --resume
same_results "the script's 4 shards merged equal the unsharded run" "$tmp/sl" "$tmp/ref"
# vantage report on the merged Slurm directory finds a failure's snapshot in its shard.
: >"$tmp/sl/shards/shard-3/episodes/seed-3-greedy/step_0.png"
check "report of a Slurm campaign" 0 'report.html' "$vantage" report "$tmp/sl"
check "report: plots written" 0 '' test -s "$tmp/sl/report/success.png" -a -s "$tmp/sl/report/cost.png"
check "report: the failure's snapshot from its shard" 0 \
  '<img src="shards/shard-3/episodes/seed-3-greedy/step_0.png"' cat "$tmp/sl/report.html"

# --- benchmark suites and --db -------------------------------------------------------------------
check "--suite occluded, 2 of its dev seeds" 0 '4 ran, 0 already done, of 4' \
  "$vantage" campaign --suite occluded --seeds 0..1 --jobs 2 --out "$tmp/suite"
check "campaign.json records the suite and its version" 0 '"name": "occluded",' cat "$tmp/suite/campaign.json"
check "... version" 0 '"version": 1,' cat "$tmp/suite/campaign.json"
check "the suite's band and graspable reach the episodes" 0 ' --visible 0.2..0.7 --graspable ' \
  cat "$tmp/suite/episodes/seed-1-bfs/worker.log"
check "the suite's policies" 0 '' test -s "$tmp/suite/episodes/seed-0-greedy/worker.log" -a \
  -s "$tmp/suite/episodes/seed-0-bfs/worker.log"
check "--policies overrides the suite's" 0 '2 ran' \
  "$vantage" campaign --suite occluded --seeds 0..1 --policies greedy --out "$tmp/suite-greedy"
check "--resume without the suite names it" 1 '--suite: \(none\) vs occluded version 1' \
  "$vantage" campaign --seeds 0..1 --policies greedy,bfs --visible 0.2..0.7 --graspable \
  --out "$tmp/suite" --resume
check "--resume with the suite has nothing to do" 0 '0 ran, 4 already done' \
  "$vantage" campaign --suite occluded --seeds 0..1 --out "$tmp/suite" --resume
check "a suite fixes the scenes: --objects refused" 1 \
  "vantage: error: --objects: the suite 'occluded' fixes the scenes" \
  "$vantage" campaign --suite occluded --seeds 0..1 --objects 4..6 --out "$tmp/x-suite"
check "... --visible refused" 1 "--visible: the suite 'heavy' fixes the scenes" \
  "$vantage" campaign --suite heavy --visible 0.1..0.5 --out "$tmp/x-suite"
check "... --graspable refused" 1 "--graspable: the suite 'visible' fixes the scenes" \
  "$vantage" campaign --suite visible --graspable --out "$tmp/x-suite"
check "an unknown suite names the known ones" 1 \
  "--suite: no suite named 'nosuch' .*\(known: heavy, occluded, paper, visible\)" \
  "$vantage" campaign --suite nosuch --out "$tmp/x-suite"
printf 'suite: bad\nversion: 1\nseeds: 0..3\nobjects: 4..6\npolicies: [greedy]\nwidth: 3\n' >"$tmp/bad.yaml"
check "a bad suite file names its line and field" 1 "bad.yaml:6: width: unknown key" \
  "$vantage" campaign --suite "$tmp/bad.yaml" --out "$tmp/x-suite"
check "nothing written for a refused suite" 1 '' test -e "$tmp/x-suite"
check "--suite paper runs its four scene files" 0 '8 ran, 0 already done, of 8' \
  "$vantage" campaign --suite paper --jobs 2 --out "$tmp/paper"
check "... scene i as seed i, with --scene" 0 ' --scene [^ ]*/assets/scenes/paper_scene_3.yaml --policy bfs' \
  cat "$tmp/paper/episodes/seed-2-bfs/worker.log"
check "... results name the scene" 0 '"seed":2,"policy":"greedy".*"scene":"paper_scene_3"' \
  cat "$tmp/paper/results.jsonl"
check "... campaign.json lists the scene files" 0 'paper_scene_4.yaml' cat "$tmp/paper/campaign.json"
check "--seeds beyond the paper suite's scenes" 1 "--seeds: the suite 'paper' has 4 scene files" \
  "$vantage" campaign --suite paper --seeds 2..4 --out "$tmp/x-paper"
mkdir -p "$tmp/db"
check "--db passes the database to every episode" 0 '1 ran' \
  "$vantage" campaign --seeds 0..0 --policies greedy --db "$tmp/db" --out "$tmp/withdb"
check "... on its command line" 0 " --db $tmp/db " cat "$tmp/withdb/episodes/seed-0-greedy/worker.log"
check "... recorded in campaign.json" 0 "\"db\": \"$tmp/db\"" cat "$tmp/withdb/campaign.json"
check "--resume with another --db names it" 1 "--db: \(default\) vs $tmp/db" \
  "$vantage" campaign --seeds 0..0 --policies greedy --out "$tmp/withdb" --resume
check "--db that is not a directory" 1 "--db: $tmp/afile-db is not a directory" \
  "$vantage" campaign --seeds 0..0 --policies greedy --db "$tmp/afile-db" --out "$tmp/x-db"
check "--db twice (also as an episode argument)" 1 'give it once, as --db' \
  "$vantage" campaign --seeds 0..0 --policies greedy --db "$tmp/db" --episode-arg=--db=/x --out "$tmp/x-db"
check "an impossible visible band is refused before the campaign, naming the option" 1 \
  'vantage: error: --visible 0.2..0.7: with 1 object nothing can hide the target.*\(--objects 1..3 draws 1\)' \
  "$vantage" campaign --seeds 0..3 --policies greedy --objects 1..3 --visible 0.2..0.7 --out "$tmp/x-band"
check "... a band narrower than 0.05" 1 '--visible 0.5..0.51: the band 0.5..0.51 is narrower than 0.05' \
  "$vantage" campaign --seeds 0..3 --policies greedy --visible 0.5..0.51 --out "$tmp/x-band"
check "nothing written for the refused band" 1 '' test -e "$tmp/x-band"

# --- bad input ------------------------------------------------------------------------------------
c=("$vantage" campaign --policies greedy,bfs)
check "reversed seed range" 1 "vantage: error: --seeds: '5..2' is empty \(B < A\)" "${c[@]}" --seeds 5..2 --out "$tmp/x1"
check "letters as seeds" 1 "--seeds: 'a..b' is not an integer or a range A..B" "${c[@]}" --seeds a..b --out "$tmp/x1"
check "open seed range" 1 "--seeds: '1..' is not an integer" "${c[@]}" --seeds 1.. --out "$tmp/x1"
check "three-part seed range" 1 "--seeds: '1..2..3' is not an integer" "${c[@]}" --seeds 1..2..3 --out "$tmp/x1"
check "negative seeds" 1 'seeds must be ≥ 0' "${c[@]}" --seeds -3..2 --out "$tmp/x1"
check "no seeds" 1 '--seeds A..B is required' "${c[@]}" --out "$tmp/x1"
check "unknown policy" 1 "--policies: unknown policy 'bogus' \(known: " \
  "$vantage" campaign --seeds 0..1 --policies greedy,bogus --out "$tmp/x1"
check "negative --threads-per-episode" 1 'threads-per-episode: -1 is not a finite number in \[1, 256\]' \
  "${c[@]}" --seeds 0..1 --threads-per-episode -1 --out "$tmp/x1"
for opt in --jobs --threads-per-episode; do
  check "$opt 0 is refused, naming it" 1 "vantage: error: $opt: 0 is not a finite number in \\[1, " \
    "${c[@]}" --seeds 0..1 "$opt" 0 --out "$tmp/x1"
done
check "--array-tasks 0 is refused, naming it" 1 'vantage: error: --array-tasks: 0 is not a finite number in \[1, 10000\]' \
  "${c[@]}" --seeds 0..1 --slurm --no-submit --array-tasks 0 --out "$tmp/x1"
check "--jobs 0 with --slurm too" 1 'vantage: error: --jobs: 0 is not a finite number in \[1, 1024\]' \
  "${c[@]}" --seeds 0..1 --slurm --no-submit --jobs 0 --out "$tmp/x1"
check "policy listed twice" 1 "'greedy' is listed twice" \
  "$vantage" campaign --seeds 0..1 --policies greedy,greedy --out "$tmp/x1"
check "malformed object range" 1 "--objects: '4-10' is not an integer" "${c[@]}" --seeds 0..1 --objects 4-10 --out "$tmp/x1"
check "visible band outside 0..1" 1 '--visible: the band must lie within 0..1' "${c[@]}" --seeds 0..1 --visible 0.2..1.5 --out "$tmp/x1"
check "malformed shard" 1 "--shard: '2/2' needs 0 ≤ i < n" "${c[@]}" --seeds 0..1 --shard 2/2 --out "$tmp/x1"
check "zero episode timeout" 1 '--episode-timeout must be > 0' "${c[@]}" --seeds 0..1 --episode-timeout 0 --out "$tmp/x1"
check "nothing written after bad input" 1 '' test -e "$tmp/x1"
cp "$tmp/ref/results.jsonl" "$tmp/ref-results.before"
check "--resume with other policies names the option" 1 \
  "--resume: .*ref was made with other options; --policies: greedy,random vs greedy,bfs" \
  "$vantage" campaign --seeds 0..11 --policies greedy,random --out "$tmp/ref" --resume
check "--resume with other seeds names the option" 1 '--seeds: 0..12 vs 0..11' \
  "${c[@]}" --seeds 0..12 --out "$tmp/ref" --resume
check "--resume with other object counts names the option" 1 '--objects: 3..5 vs 4..10' \
  "${c[@]}" --seeds 0..11 --objects 3..5 --out "$tmp/ref" --resume
check "--resume with other episode options names them" 1 "episode options: '--sleep-ms,5' vs ''" \
  "${c[@]}" --seeds 0..11 --out "$tmp/ref" --resume --episode-arg=--sleep-ms --episode-arg=5
check "refused resumes leave results.jsonl as it was" 0 '' cmp "$tmp/ref/results.jsonl" "$tmp/ref-results.before"
check "a campaign directory is not reused without --resume" 1 'already holds a campaign; pass --resume' \
  "${c[@]}" --seeds 0..11 --out "$tmp/ref"
check "unwritable directory (/proc)" 1 'vantage: error: cannot write to campaign directory /proc/vantage-campaign-test' \
  "${c[@]}" --seeds 0..1 --out /proc/vantage-campaign-test
touch "$tmp/afile"
check "directory under a file" 1 "cannot write to campaign directory $tmp/afile/sub: Not a directory" \
  "${c[@]}" --seeds 0..1 --out "$tmp/afile/sub"
if [ "$(id -u)" != 0 ]; then
  mkdir -m 555 "$tmp/readonly"
  check "read-only directory" 1 'cannot write to campaign directory' "${c[@]}" --seeds 0..1 --out "$tmp/readonly/c"
fi
check "a worker that is not executable" 1 'VANTAGE_CAMPAIGN_WORKER: .*afile is not an executable file' \
  env VANTAGE_CAMPAIGN_WORKER="$tmp/afile" "${c[@]}" --seeds 0..1 --out "$tmp/x2"
check "--slurm with --shard" 1 '--shard cannot be combined with --slurm' \
  "${c[@]}" --seeds 0..11 --shard 0/2 --slurm --no-submit --out "$tmp/x3"
check "more array tasks than seeds" 1 '--array-tasks 13 exceeds the 12 seeds' \
  "${c[@]}" --seeds 0..11 --slurm --no-submit --array-tasks 13 --out "$tmp/x3"
check "--resume --slurm with another task count" 1 '--array-tasks: 3 vs 4 \(this run vs the stored slurm/array.json\)' \
  "${c[@]}" --seeds 0..11 --slurm --no-submit --resume --array-tasks 3 --out "$tmp/sl"
check "--resume --slurm on a local campaign" 1 'holds a local campaign, not a Slurm one' \
  "${c[@]}" --seeds 0..11 --slurm --resume --out "$tmp/ref"
check "a --slurm-arg sbatch cannot take is refused" 1 "--slurm-arg: 'time=1' is not an sbatch option" \
  "${c[@]}" --seeds 0..3 --slurm --no-submit --slurm-arg=time=1 --out "$tmp/x6"
check "... leaving no campaign.json (nor directory) behind" 1 '' test -e "$tmp/x6"
check "a --partition with a space is refused" 1 "--partition: 'a b' is not a partition name" \
  "${c[@]}" --seeds 0..3 --slurm --no-submit --partition 'a b' --out "$tmp/x6"
check "... leaving nothing behind" 1 '' test -e "$tmp/x6"
check "the corrected command is not refused" 0 'wrote .*campaign.sbatch' \
  "${c[@]}" --seeds 0..3 --slurm --no-submit --slurm-arg=--time=1 --out "$tmp/x6"
mkdir -p "$tmp/with space"
check "--out with a space: the script" 0 '' \
  "${c[@]}" --seeds 0..3 --slurm --no-submit --out "$tmp/with space/c"
check "... quotes #SBATCH --output" 0 "^#SBATCH --output=\"$tmp/with space/c/slurm/task-%a.log\"\$" \
  cat "$tmp/with space/c/slurm/campaign.sbatch"
check "--slurm without sbatch on PATH" 1 "--slurm: sbatch is not on PATH" \
  env PATH=/nonexistent "$vantage" campaign --seeds 0..3 --slurm --out "$tmp/x4"
check "nothing written without sbatch" 1 '' test -e "$tmp/x4"
check "an unknown --worker is a usage error" 2 'worker' "${c[@]}" --seeds 0..1 --worker thread --out "$tmp/x5"
check "--partition without --slurm is a usage error" 2 '' "${c[@]}" --seeds 0..1 --partition p --out "$tmp/x5"
check "--wait with --no-submit is a usage error" 2 '' "${c[@]}" --seeds 0..1 --slurm --wait --no-submit --out "$tmp/x5"

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all campaign CLI checks passed"
