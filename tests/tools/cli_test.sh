#!/usr/bin/env bash
# The `vantage` program and the tools/run.sh driver, as a user calls them.
set -uo pipefail
vantage=$1
root=$2
failures=0
check() {  # check NAME EXPECTED_STATUS COMMAND...
  local name=$1 expected=$2
  shift 2
  local out status
  out=$("$@" 2>&1)
  status=$?
  if [ "$expected" = nonzero ] && [ "$status" -ne 0 ] || [ "$status" = "$expected" ]; then
    echo "ok   $name"
  else
    echo "FAIL $name: exit $status (expected $expected)"
    printf '%s\n' "$out" | sed 's/^/     /'
    failures=$((failures + 1))
  fi
  LAST_OUT=$out
}
expect_in_output() {  # expect_in_output NAME PATTERN
  if grep -qE "$2" <<<"$LAST_OUT"; then echo "ok   $1"; else
    echo "FAIL $1: output lacks /$2/"; printf '%s\n' "$LAST_OUT" | sed 's/^/     /'
    failures=$((failures + 1))
  fi
}

check "version" 0 "$vantage" --version
expect_in_output "version names the program" '^vantage [0-9]+\.[0-9]+\.[0-9]+$'

check "info" 0 "$vantage" info
for lib in Bullet PCL Eigen assimp urdfdom OSMesa; do
  expect_in_output "info lists $lib" "^$lib +[^ ]"
done
expect_in_output "info names the GL renderer" 'OSMesa +.*OpenGL'

check "no subcommand is a usage error" 2 "$vantage"
check "unknown subcommand is a usage error" 2 "$vantage" frobnicate

# tools/run.sh: an unknown subcommand prints the driver's usage and fails.
check "run.sh unknown subcommand" nonzero env VANTAGE_BUILD_DIR="$(dirname "$vantage")/.." \
  bash "$root/tools/run.sh" frobnicate
expect_in_output "run.sh prints usage" '^usage: tools/run.sh'
check "run.sh --help" 0 bash "$root/tools/run.sh" --help
expect_in_output "run.sh help lists test" 'test'

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
