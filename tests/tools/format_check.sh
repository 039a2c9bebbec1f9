#!/usr/bin/env bash
# Fails when any C++ file of the project differs from what clang-format makes of it.
set -euo pipefail
root=$1
cd "$root"
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.cc' '*.h' | sort)
else
  mapfile -t files < <(find planner sim tools tests -name '*.cc' -o -name '*.h' | sort)
fi
existing=()
for f in "${files[@]}"; do [ -f "$f" ] && existing+=("$f"); done
if [ ${#existing[@]} -eq 0 ]; then
  echo "format_check: no C++ files found under $root" >&2
  exit 1
fi
if ! clang-format --dry-run --Werror "${existing[@]}"; then
  echo "format_check: run 'tools/run.sh format' to apply .clang-format" >&2
  exit 1
fi
echo "format_check: ${#existing[@]} files formatted"
