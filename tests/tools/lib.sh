# Shared helpers of the command-line test scripts: `source "$(dirname "$0")/lib.sh"`.
# Each check prints "ok   NAME" or "FAIL NAME: why" with the command's output indented, counts
# failures in $failures and leaves the output in $LAST_OUT; `finish` exits 1 if any failed.
failures=0
LAST_OUT=

_fail() {  # _fail MESSAGE: one failure with the last command's output
  echo "FAIL $1"
  printf '%s\n' "$LAST_OUT" | sed 's/^/     /'
  failures=$((failures + 1))
}

check() {  # check NAME EXPECTED_STATUS COMMAND...   (EXPECTED_STATUS may be "nonzero")
  local name=$1 expected=$2
  shift 2
  local status
  LAST_OUT=$("$@" 2>&1)
  status=$?
  if [ "$expected" = nonzero ] && [ "$status" -ne 0 ] || [ "$status" = "$expected" ]; then
    echo "ok   $name"
  else
    _fail "$name: exit $status (expected $expected)"
  fi
}

check_output() {  # check_output NAME EXPECTED_STATUS PATTERN COMMAND...  ("" matches anything)
  local name=$1 expected=$2 pattern=$3
  shift 3
  local status
  LAST_OUT=$("$@" 2>&1)
  status=$?
  if [ "$status" != "$expected" ]; then
    _fail "$name: exit $status (expected $expected)"
  elif [ -n "$pattern" ] && ! grep -qE -- "$pattern" <<<"$LAST_OUT"; then
    _fail "$name: output lacks /$pattern/"
  else
    echo "ok   $name"
  fi
}

expect_in_output() {  # expect_in_output NAME PATTERN: the last command's output matches
  if grep -qE -- "$2" <<<"$LAST_OUT"; then echo "ok   $1"; else _fail "$1: output lacks /$2/"; fi
}
