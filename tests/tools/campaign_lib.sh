# Helpers of the campaign CLI tests (campaign_cli_test.sh, campaign_episodes_test.sh,
# slurm_campaign_test.sh): `source "$(dirname "$0")/campaign_lib.sh"` after lib.sh. They report
# through `fail NAME` (which the script may redefine) and print "ok   NAME".
fail() { echo "FAIL $1"; failures=$((failures + 1)); }

# with_scratch_dir: $tmp, a fresh directory removed on exit, and $bg_pid, a background campaign
# that the exit kills (-9) if it is still set.
with_scratch_dir() {
  tmp=$(mktemp -d)
  bg_pid=
  trap '[ -n "$bg_pid" ] && kill -9 "$bg_pid" 2>/dev/null; rm -rf "$tmp"' EXIT
}

# lines FILE: its line count (0 when missing).
lines() { if [ -f "$1" ]; then grep -c '' "$1"; else echo 0; fi; }

# same_results NAME DIR_A DIR_B: the same (seed, policy) set in both results.jsonl, each once,
# with the same results (the worker's wall time aside).
same_results() {
  local out
  if out=$(python3 - "$2/results.jsonl" "$3/results.jsonl" 2>&1 <<'PY'
import json, sys
def load(path):
    rows = {}
    for line in open(path):
        r = json.loads(line)
        key = (r["seed"], r["policy"])
        if key in rows:
            sys.exit(f"{path}: {key} appears twice")
        r.pop("wall_s")
        rows[key] = r
    return rows
a, b = load(sys.argv[1]), load(sys.argv[2])
if a != b:
    sys.exit(f"{len(a)} vs {len(b)} results; differing: "
             f"{sorted(k for k in a.keys() | b.keys() if a.get(k) != b.get(k))[:5]}")
print(len(a))
PY
  ); then
    echo "ok   $1 ($out results)"
  else
    fail "$1: $out"
  fi
}

# Workers are found by a tag in their environment, which exec'd and forked workers alike
# inherit (a forked worker's command line is its campaign's).
export VANTAGE_TEST_TAG="campaign-test-$$-$RANDOM"
# tagged_pids: the processes of this test still running (this shell and its subshells aside).
tagged_pids() {
  local f pid
  for f in /proc/[0-9]*/environ; do
    pid=${f#/proc/}
    pid=${pid%/environ}
    [ "$pid" = $$ ] || [ "$pid" = "$BASHPID" ] && continue
    case "$(cat "/proc/$pid/comm" 2>/dev/null)" in bash | grep | cat | tr | sleep) continue ;; esac
    grep -qsz "^VANTAGE_TEST_TAG=$VANTAGE_TEST_TAG\$" "$f" && echo "$pid"
  done
}
# workers_left DIR: worker processes still running for the campaign in DIR.
workers_left() {
  local pid n=0
  for pid in $(tagged_pids); do
    tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null | grep -qF -- "--out $1" && n=$((n + 1))
  done
  echo "$n"
}
