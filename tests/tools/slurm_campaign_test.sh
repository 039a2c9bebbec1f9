#!/usr/bin/env bash
# `vantage campaign --slurm` against a real Slurm: starts munged, slurmctld and slurmd on this
# machine (one node, everything in a private directory, ports of its own), submits a small
# campaign array with the stand-in worker, checks the merged result files (never exit codes
# alone: a drained node "completes" a job having run nothing) and stops every daemon it started
# by its PID. Exits 77 (skipped) only when the Slurm or munge binaries are absent.
set -uo pipefail
vantage=$1
fake=$2

for program in munged slurmctld slurmd sbatch squeue sinfo scancel; do
  if ! command -v "$program" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$program" ]; then
    echo "SKIP: $program not found (tools/setup.sh installs slurmctld slurmd slurm-client munge)"
    exit 77
  fi
done
PATH=$PATH:/usr/sbin

tmp=$(mktemp -d /tmp/vantage-slurm-test.XXXXXX)
chmod 755 "$tmp"
pids=()
job=
keep_logs=${VANTAGE_TEST_VERBOSE:-0}  # 1: print the daemons' and tasks' logs at the end
cleanup() {
  # Cancel what is left and let slurmd's step daemons end before slurmd goes (a slurmstepd
  # whose slurmd is gone would linger).
  if [ -n "${SLURM_CONF:-}" ]; then
    local jobs_left
    jobs_left=$(squeue --noheader --format %F 2>/dev/null | sort -u)
    [ -n "$jobs_left" ] && scancel $jobs_left >/dev/null 2>&1
    drain_queue
  fi
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  if [ "${keep_logs:-0}" = 1 ]; then
    for f in "$tmp"/log/* "$tmp"/campaign/slurm/*.log "$tmp"/*.err "$tmp"/*.out; do
      [ -f "$f" ] && { echo "== $f"; tail -n 20 "$f"; }
    done
  fi
  rm -rf "$tmp"
}
# drain_queue: wait (up to 15 s) until no job is queued, running or completing.
drain_queue() {
  for _ in $(seq 150); do
    [ -z "$(squeue --noheader --states all --format '%T' 2>/dev/null | grep -vE 'COMPLETED|CANCELLED|FAILED|TIMEOUT|PREEMPTED|NODE_FAIL|OUT_OF_MEMORY|DEADLINE|BOOT_FAIL')" ] && return 0
    sleep 0.1
  done
  return 1
}
trap cleanup EXIT
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/campaign_lib.sh"  # lines, same_results
fail() { echo "FAIL $1"; failures=$((failures + 1)); keep_logs=1; }
ok() { echo "ok   $1"; }

# Two free TCP ports for slurmctld and slurmd, so the test never meets another Slurm.
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')

mkdir -m 755 "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/log"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
munged --foreground --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" \
  --log-file="$tmp/log/munged.log" >"$tmp/log/munged.out" 2>&1 &
pids+=($!)

host=$(hostname -s)
cat >"$tmp/slurm.conf" <<EOF
ClusterName=vantagetest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$tmp/slurm.conf  # without it the clients look the controller up in DNS

for _ in $(seq 50); do [ -S "$tmp/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$tmp/munge/munge.socket" ] || fail "munged did not create its socket"
since() { python3 -c "import sys,time; print(f'{time.time() - float(sys.argv[1]):.1f}')" "$1"; }
t_start=$(date +%s.%N)
slurmctld -D -f "$SLURM_CONF" >"$tmp/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >"$tmp/log/slurmd.out" 2>&1 &
pids+=($!)
state=
for _ in $(seq 100); do
  state=$(sinfo --noheader --format %T 2>/dev/null)
  [ "$state" = idle ] && break
  sleep 0.2
done
if [ "$state" = idle ]; then ok "single-node Slurm up in $(since "$t_start") s (node $host idle)"; else
  fail "the node is '$state', not idle, after 20 s"
  exit 1
fi

# The campaign: 12 seeds x 2 policies in 3 array tasks (8 episodes each), merged when done.
export VANTAGE_CAMPAIGN_WORKER=$fake
t_start=$(date +%s.%N)
out=$("$vantage" campaign --seeds 0..11 --policies greedy,bfs --slurm --array-tasks 3 --jobs 1 \
  --wait --progress-every 1 --out "$tmp/campaign" 2>"$tmp/wait.err")
status=$?
t_array=$(since "$t_start")
job=$(sed -n 's/^submitted Slurm job \([0-9]*\):.*/\1/p' <<<"$out")
if [ "$status" = 0 ] && [ -n "$job" ]; then ok "submitted job $job, waited, merged in $t_array s"; else
  fail "campaign --slurm --wait: exit $status"; printf '%s\n' "$out" | sed 's/^/     /'
  sed 's/^/     /' "$tmp/wait.err"
fi
for i in 0 1 2; do
  n=$(lines "$tmp/campaign/shards/shard-$i/results.jsonl")
  if [ "$n" = 8 ]; then ok "array task $i wrote its 8 results"; else fail "shard $i has $n results, not 8"; fi
  if grep -q "array task $i on " "$tmp/campaign/slurm/task-$i.log" 2>/dev/null; then
    ok "array task $i ran under Slurm (its log)"
  else
    fail "no log of array task $i"
  fi
done
n=$(lines "$tmp/campaign/results.jsonl")
if [ "$n" = 24 ]; then ok "merged results.jsonl holds 24 lines"; else fail "merged results hold $n lines"; fi

# The same campaign run locally, unsharded: the merged Slurm results must equal it.
"$vantage" campaign --seeds 0..11 --policies greedy,bfs --jobs 2 --out "$tmp/local" >/dev/null 2>&1 ||
  fail "the local reference campaign"
"$vantage" campaign merge --out "$tmp/merged" "$tmp"/campaign/shards/shard-* >/dev/null 2>&1 ||
  fail "vantage campaign merge of the shards"
for dir in campaign merged; do
  same_results "$dir/results.jsonl equals the local unsharded run" "$tmp/$dir" "$tmp/local"
done
if [ -s "$tmp/campaign/summary.json" ] && grep -q '"bfs"' "$tmp/campaign/summary.json"; then
  ok "summary.json of the merged campaign"
else
  fail "no summary.json in the Slurm campaign directory"
fi
if grep -qE "^slurm job $job: [0-9]+/24 episodes done" "$tmp/wait.err"; then
  ok "--wait reports progress"
else
  fail "no progress lines while waiting"
fi
out=$("$vantage" campaign --seeds 0..11 --policies greedy,bfs --slurm --resume \
  --out "$tmp/campaign" 2>&1)
if grep -q 'every shard .* is complete; nothing to submit' <<<"$out"; then
  ok "--resume of a finished array submits nothing"
else
  fail "--resume of a finished array: $out"
fi
job=

# Commands sbatch refuses leave no campaign.json behind: the corrected command is not refused.
for bad in "--partition nosuchpartition" "--slurm-arg=--nosuchoption=1"; do
  out=$("$vantage" campaign --seeds 0..1 --policies greedy --slurm --array-tasks 1 $bad \
    --out "$tmp/refused" 2>&1)
  status=$?
  if [ "$status" = 1 ] && grep -q '^vantage: error: sbatch .* failed' <<<"$out"; then
    ok "sbatch refuses $bad: exit 1 with its message"
  else
    fail "sbatch refusing $bad: exit $status: $out"
  fi
  if [ -e "$tmp/refused/campaign.json" ]; then fail "campaign.json left behind by $bad"; else
    ok "no campaign.json left behind by $bad"
  fi
done
out=$("$vantage" campaign --seeds 0..1 --policies greedy --slurm --array-tasks 1 --jobs 1 --wait \
  --out "$tmp/refused" 2>&1)
if [ $? = 0 ] && [ "$(lines "$tmp/refused/results.jsonl")" = 2 ]; then
  ok "the corrected command runs"
else
  fail "the corrected command: $out"
fi
# An --out with a space: #SBATCH --output is quoted.
out=$("$vantage" campaign --seeds 0..1 --policies greedy --slurm --array-tasks 1 --jobs 1 --wait \
  --out "$tmp/with space/c" 2>&1)
if [ $? = 0 ] && [ "$(lines "$tmp/with space/c/results.jsonl")" = 2 ] &&
  grep -q 'array task 0 on ' "$tmp/with space/c/slurm/task-0.log"; then
  ok "an --out with a space runs, its task log where it belongs"
else
  fail "--out with a space: $out"
fi
job=

# A task cancelled mid-way: the job leaves the queue "done", --wait must not merge.
"$vantage" campaign --seeds 0..3 --policies greedy,bfs --slurm --array-tasks 2 --jobs 1 --wait \
  --episode-timeout 60 --episode-arg=--hang-seed --episode-arg=0 --out "$tmp/cancel" \
  >"$tmp/cancel.out" 2>"$tmp/cancel.err" &
waiter=$!
for _ in $(seq 150); do
  job=$(sed -n 's/^submitted Slurm job \([0-9]*\):.*/\1/p' "$tmp/cancel.out")
  [ -n "$job" ] && [ "$(lines "$tmp/cancel/shards/shard-1/results.jsonl")" = 4 ] &&
    pgrep -f -- "--out $tmp/cancel/shards/shard-0/" >/dev/null && break
  sleep 0.1
done
out=$("$vantage" campaign --seeds 0..3 --policies greedy,bfs --slurm --resume \
  --episode-arg=--hang-seed --episode-arg=0 --out "$tmp/cancel" 2>&1)
if [ $? = 1 ] && grep -q 'cancel/slurm is in use by another vantage campaign' <<<"$out"; then
  ok "a second submitter is refused while --wait holds the directory"
else
  fail "second submitter: $out"
fi
if [ -n "$job" ]; then scancel "$job"; else fail "the second array was not submitted"; fi
wait "$waiter"
status=$?
if [ "$status" = 1 ] && grep -q 'array task 0: 0 of 4 episodes' "$tmp/cancel.err"; then
  ok "a cancelled task is reported, not merged (exit 1)"
else
  fail "cancelled task: exit $status"; sed 's/^/     /' "$tmp/cancel.out" "$tmp/cancel.err"
fi
if [ -e "$tmp/cancel/results.jsonl" ]; then fail "merged despite the cancelled task"; else
  ok "nothing merged"
fi
for _ in $(seq 50); do pgrep -f -- "--out $tmp/cancel/" >/dev/null || break; sleep 0.1; done
if pgrep -f -- "--out $tmp/cancel/" >/dev/null; then fail "a worker outlived scancel"; else
  ok "scancel leaves no worker behind"
fi
out=$("$vantage" campaign --seeds 0..3 --policies greedy,bfs --slurm --resume --no-submit \
  --episode-arg=--hang-seed --episode-arg=0 --out "$tmp/cancel" 2>&1)
if grep -q '(1 of 2 array tasks)' <<<"$out"; then ok "--resume would resubmit task 0 only"; else
  fail "--resume after the cancel: $out"
fi
job=

# --resume while the campaign's job is still in the queue: refused, never a second array over
# running shards.
out=$("$vantage" campaign --seeds 0..1 --policies greedy --slurm --array-tasks 1 \
  --episode-arg=--hang-seed --episode-arg=0 --out "$tmp/busy" 2>&1)
job=$(sed -n 's/^submitted Slurm job \([0-9]*\):.*/\1/p' <<<"$out")
out=$("$vantage" campaign --seeds 0..1 --policies greedy --slurm --resume \
  --episode-arg=--hang-seed --episode-arg=0 --out "$tmp/busy" 2>&1)
if [ $? = 1 ] && grep -q "Slurm job $job of .* is still queued or running" <<<"$out"; then
  ok "--resume refused while job $job is queued or running"
else
  fail "--resume during a running job: $out"
fi
[ -n "$job" ] && scancel "$job"
job=
drain_queue || fail "jobs still in the queue 15 s after scancel"

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "Slurm campaign test passed"
