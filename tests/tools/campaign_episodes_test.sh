#!/usr/bin/env bash
# `vantage campaign` with real episodes (no stand-in): the forked workers (--worker fork, the
# default) give byte for byte the episode.json of `vantage episode` with the same seed and
# options (wall times aside), for 1 and 2 jobs and for --worker exec; a forked worker killed by
# a signal, one past --episode-timeout and a campaign killed with -9 (then --resume) behave as
# the runner promises. Real episodes take seconds each, so the campaigns are small.
set -uo pipefail
vantage=$1
unset VANTAGE_CAMPAIGN_WORKER
source "$(dirname "$0")/lib.sh"
check() { check_output "$@"; }  # NAME STATUS PATTERN COMMAND...
source "$(dirname "$0")/campaign_lib.sh"  # with_scratch_dir, fail, lines, same_results, workers_left
with_scratch_dir
# same_episode NAME A B: two episode.json files equal but for their wall times ("timings").
same_episode() {
  local out
  if out=$(python3 - "$2" "$3" 2>&1 <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
for j in (a, b): j.pop("timings")
if a != b:
    sys.exit("differ in: " + ", ".join(k for k in a.keys() | b.keys() if a.get(k) != b.get(k)))
PY
  ); then echo "ok   $1"; else fail "$1: $out"; fi
}
# worker_of CAMPAIGN_PID: the pid of a running worker of that campaign (its child), or nothing.
worker_of() { pgrep -P "$1" | head -n 1; }
# alive PID: the process runs (a zombie waiting for its reaper does not count).
alive() { [ -r "/proc/$1/stat" ] && ! grep -q '^[0-9]* ([^)]*) Z' "/proc/$1/stat" 2>/dev/null; }

# --- the same episodes: vantage episode, and campaigns with 1 and 2 jobs, forked and exec'd -----
c=("$vantage" campaign --seeds 0..1 --policies greedy --objects 4..4 --episode-timeout 300)
for s in 0 1; do
  "$vantage" episode --seed $s --objects 4 --policy greedy --out "$tmp/direct/$s" >/dev/null 2>&1 ||
    echo "note: vantage episode --seed $s exited $?"
done
check "campaign, 2 forked workers" 0 '2 ran' "${c[@]}" --jobs 2 --out "$tmp/j2"
check "campaign, 1 forked worker" 0 '2 ran' "${c[@]}" --jobs 1 --out "$tmp/j1"
check "campaign, 2 exec'd workers" 0 '2 ran' "${c[@]}" --jobs 2 --worker exec --out "$tmp/exec"
for s in 0 1; do
  for dir in j2 j1 exec; do
    same_episode "seed $s: $dir episode.json equals vantage episode's" \
      "$tmp/direct/$s/episode.json" "$tmp/$dir/episodes/seed-$s-greedy/episode.json"
  done
done
check "2 jobs ran each episode on 1 thread" 0 '"threads": 1' cat "$tmp/j2/episodes/seed-0-greedy/episode.json"
same_results "1 job equals 2 jobs" "$tmp/j1" "$tmp/j2"
same_results "forked equals exec'd" "$tmp/exec" "$tmp/j2"
check "throughput in the summary" 0 'Throughput: [0-9.]+ episodes/hour with 2 jobs' cat "$tmp/j2/summary.md"

# --- a forked worker killed by a signal mid-episode: an error with its signal, the rest runs ----
# (Under ASan, handle_segv=0: the sanitizer would otherwise catch the SIGSEGV this test sends and
# turn it into exit status 1, which is not what a crash of a plain build gives.)
ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}handle_segv=0 \
  "$vantage" campaign --seeds 0..1 --policies greedy --objects 4..4 --jobs 1 --out "$tmp/crash" \
  >/dev/null 2>&1 &
bg_pid=$!
worker=
for _ in $(seq 300); do worker=$(worker_of "$bg_pid"); [ -n "$worker" ] && break; sleep 0.02; done
sleep 0.3
[ -n "$worker" ] && kill -SEGV "$worker"
wait "$bg_pid"
status=$?
bg_pid=
check "a crashed worker does not stop the campaign" 0 '' test "$status" = 0
check "the crash is recorded with its signal" 0 \
  '"seed":0,"policy":"greedy","result":"error","reason":"worker killed by signal 11' cat "$tmp/crash/results.jsonl"
check "the next episode ran" 0 '' test "$(lines "$tmp/crash/results.jsonl")" = 2
check "...with the result of the undisturbed run" 0 '' \
  test "$(sed -n 2p "$tmp/crash/results.jsonl" | sed 's/"wall_s":.*//')" = \
  "$(grep '"seed":1,' "$tmp/j1/results.jsonl" | sed 's/"wall_s":.*//')"

# --- workers past --episode-timeout are killed and recorded; none is left -----------------------
check "timeouts: the campaign finishes" 0 '2 ran' \
  "$vantage" campaign --seeds 0..1 --policies greedy --objects 4..4 --jobs 2 --episode-timeout 0.3 \
  --out "$tmp/timeout"
check "both recorded as timeout" 0 '' test "$(grep -c '"result":"timeout","reason":"worker exceeded the episode timeout of 0.3 s"' "$tmp/timeout/results.jsonl")" = 2
check "no worker past its timeout is left" 0 '' test "$(workers_left "$tmp/timeout")" = 0

# --- kill -9 of the campaign while a forked worker runs, then --resume ---------------------------
"${c[@]}" --jobs 1 --out "$tmp/killed" >/dev/null 2>&1 &
bg_pid=$!
for _ in $(seq 1500); do [ "$(lines "$tmp/killed/results.jsonl")" -ge 1 ] && break; sleep 0.02; done
for _ in $(seq 300); do [ -n "$(worker_of "$bg_pid")" ] && break; sleep 0.02; done
worker=$(worker_of "$bg_pid")
kill -9 "$bg_pid"
wait "$bg_pid" 2>/dev/null
bg_pid=
check "killed with the second episode running (1 of 2 written)" 0 '' \
  test "$(lines "$tmp/killed/results.jsonl")" = 1 -a -n "$worker"
for _ in $(seq 50); do alive "$worker" || break; sleep 0.02; done
check "the forked worker died with its campaign" 1 '' alive "$worker"
check "--resume runs what is missing" 0 '1 ran, 1 already done, of 2' "${c[@]}" --jobs 1 --out "$tmp/killed" --resume
same_results "killed + resumed equals the uninterrupted run" "$tmp/killed" "$tmp/j1"

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all campaign episode checks passed"
