#!/usr/bin/env bash
# `vantage report` on a small campaign of real episodes with a failure: the campaign runs without
# snapshots; the report re-runs the failure with --snapshots into DIR/failures/seed-S-P, finds it
# reproduces the recorded result (episodes are deterministic), and report.html shows its step
# PNGs (valid PNG files). Also: --failure-snapshots 0 re-runs nothing; a bad value, a directory
# that is no campaign.
set -uo pipefail
vantage=$1
unset VANTAGE_CAMPAIGN_WORKER
source "$(dirname "$0")/lib.sh"
check() { check_output "$@"; }  # NAME STATUS PATTERN COMMAND...
source "$(dirname "$0")/campaign_lib.sh"  # with_scratch_dir, fail, lines
with_scratch_dir

# One observation each: an episode that does not grasp at its first view fails (budget_exhausted
# or gave_up), so the two seeds give at least one failure whatever the planner does.
check "a small campaign" 0 '2 ran' "$vantage" campaign --seeds 0..1 --policies greedy \
  --objects 5..5 --episode-arg=--max-observations=1 --jobs 1 --out "$tmp/c"
failure=$(python3 -c '
import json, sys
for line in open(sys.argv[1]):
    r = json.loads(line)
    if r["result"] not in ("success", "error", "timeout"):
        print("seed-%d-%s" % (r["seed"], r["policy"])); break' "$tmp/c/results.jsonl")
if [ -z "$failure" ]; then
  fail "the campaign holds a failure to snapshot: $(cat "$tmp/c/results.jsonl")"
  exit 1
fi
check "no campaign episode wrote a snapshot" 0 '' test ! -e "$tmp/c/episodes/$failure/step_0.png"
check "report re-runs the failure" 0 "re-running $failure .* with snapshots" \
  "$vantage" report "$tmp/c" --failure-snapshots 1
check "its step PNG is written" 0 '' test -s "$tmp/c/failures/$failure/step_0.png"
check "a valid PNG" 0 '^89504e470d0a1a0a$' sh -c "head -c 8 '$tmp/c/failures/$failure/step_0.png' | od -An -tx1 | tr -d ' \n'; echo"
check "the re-run reproduced the recorded result" 0 '"reproduced": true' cat "$tmp/c/failures/index.json"
check "report.html embeds it" 0 "<img src=\"failures/$failure/step_0.png\"" cat "$tmp/c/report.html"
check "report.html groups failures by kind" 0 '<h2>Failures by kind</h2>' cat "$tmp/c/report.html"
check "summary.md groups failures by kind" 0 '^\| kind \| all \| greedy \| example \|$' cat "$tmp/c/summary.md"
before=$(stat -c %Y "$tmp/c/failures/$failure/episode.json")
sleep 1
check "a second report re-runs nothing" 0 '' sh -c "! '$vantage' report '$tmp/c' --failure-snapshots 1 | grep re-running"
check "... and keeps the pictures" 0 '' test "$(stat -c %Y "$tmp/c/failures/$failure/episode.json")" = "$before"
check "--failure-snapshots 0 runs no episode" 0 'report.html' "$vantage" report "$tmp/c" --failure-snapshots 0
check "... and the pictures stay listed" 0 "<img src=\"failures/$failure/step_0.png\"" cat "$tmp/c/report.html"
check "negative --failure-snapshots" 1 'failure-snapshots must be' "$vantage" report "$tmp/c" --failure-snapshots -1
check "not a campaign directory" 1 'vantage: error: .* is not a campaign directory' "$vantage" report "$tmp"
if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all campaign report checks passed"
