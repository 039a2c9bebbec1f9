#!/usr/bin/env bash
# The `vantage` program and the tools/run.sh driver, as a user calls them.
set -uo pipefail
vantage=$1
root=$2
source "$(dirname "$0")/lib.sh"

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
