#!/usr/bin/env bash
# The single entry point: sets up what is missing, builds what changed, then runs.
#   tools/run.sh episode [ARGS]   a default closed-loop episode
#   tools/run.sh test [ARGS]      the whole test suite (ARGS go to ctest)
# See `tools/run.sh --help` for the rest.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [ "${VANTAGE_SANITIZE:-0}" = 1 ]; then
  build=${VANTAGE_BUILD_DIR:-$root/build-asan}
else
  build=${VANTAGE_BUILD_DIR:-$root/build}
fi
jobs=${VANTAGE_JOBS:-$(nproc)}

usage() {
  cat <<USAGE
usage: tools/run.sh COMMAND [ARGS...]

  episode [ARGS]     set up, build, then run 'vantage episode ARGS'
  test [ARGS]        set up, build, then run the whole test suite with ctest (ARGS go to ctest)
  bench [FILTER]     set up, build, then run every benchmark (tests/bench), optionally filtered
  results [--full]   set up, build, then run the benchmarks and the suites and write
                     docs/results.md (short sizes by default; --full: the published sizes)
  build              set up and build only
  setup              install the missing Debian packages only (tools/setup.sh)
  format             apply .clang-format to every C++ file
  SUBCOMMAND [ARGS]  any other 'vantage' subcommand, e.g. 'tools/run.sh info'

environment: VANTAGE_BUILD_DIR (default build/), VANTAGE_BUILD_TYPE (default Release),
             VANTAGE_SANITIZE=1 (ASan+UBSan build in build-asan/), VANTAGE_JOBS (default nproc),
             VANTAGE_CI_SANITIZE: 'test' without ARGS then also builds and runs the common,
             planner and campaign-runner tests under ASan+UBSan in build-asan/ (ctest label
             sanitizer_ci); 0 skips that, 1 runs it also with ARGS
USAGE
}

setup() { bash "$root/tools/setup.sh"; }

build() {
  setup
  if [ ! -f "$build/CMakeCache.txt" ]; then
    local sanitize=OFF
    [ "${VANTAGE_SANITIZE:-0}" = 1 ] && sanitize=ON
    # ccache, when the machine has it, lets several work trees share one object cache.
    local launcher=()
    command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
    cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${VANTAGE_BUILD_TYPE:-Release}" \
      -DVANTAGE_SANITIZE="$sanitize" "${launcher[@]}" >/dev/null
  fi
  cmake --build "$build" -j "$jobs"
}

vantage_bin() { echo "$build/tools/vantage"; }

sanitizer_ci_tests() {
  local asan=${VANTAGE_ASAN_BUILD_DIR:-$root/build-asan}
  local start=$SECONDS
  echo "== ASan + UBSan: the common, planner and campaign-runner tests ($asan)"
  if [ ! -f "$asan/CMakeCache.txt" ]; then
    local launcher=()
    command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
    cmake -S "$root" -B "$asan" -G Ninja -DCMAKE_BUILD_TYPE="${VANTAGE_BUILD_TYPE:-Release}" \
      -DVANTAGE_SANITIZE=ON "${launcher[@]}" >/dev/null
  fi
  cmake --build "$asan" -j "$jobs" --target sanitizer_ci_tests
  ctest --test-dir "$asan" --output-on-failure -j "$jobs" -L sanitizer_ci "$@"
  echo "== ASan + UBSan tests took $((SECONDS - start)) s"
}

cmd=${1:-}
[ $# -gt 0 ] && shift
case "$cmd" in
  -h | --help | help)
    usage
    ;;
  "")
    usage >&2
    exit 2
    ;;
  setup)
    setup
    ;;
  build)
    build
    ;;
  test)
    build
    ctest --test-dir "$build" --output-on-failure -j "$jobs" "$@"
    # Then the common, planner and campaign-runner tests under ASan + UBSan, in build-asan/:
    # only their targets are built (tests/CMakeLists.txt, label sanitizer_ci). CI runs this too
    # (.ci/run; its cost is in docs/cli.md). Skipped in a sanitized build (the whole suite is
    # sanitized there), with VANTAGE_CI_SANITIZE=0, and when ctest ARGS narrow the run, unless
    # VANTAGE_CI_SANITIZE=1.
    ci_sanitize=${VANTAGE_CI_SANITIZE:-}
    if [ -z "$ci_sanitize" ]; then
      if [ $# -eq 0 ]; then ci_sanitize=1; else ci_sanitize=0; fi
    fi
    if [ "${VANTAGE_SANITIZE:-0}" != 1 ] && [ "$ci_sanitize" = 1 ]; then
      sanitizer_ci_tests "$@"
    fi
    ;;
  bench)
    build
    filter=${1:-.}
    status=0
    for b in "$build"/bench/*; do
      [ -x "$b" ] || continue
      echo "== $(basename "$b")"
      "$b" --benchmark_filter="$filter" || status=1
    done
    exit $status
    ;;
  results)
    build
    exec /usr/bin/python3 "$root/tools/results.py" --build "$build" "$@"
    ;;
  format)
    cd "$root"
    git ls-files --cached --others --exclude-standard -- '*.cc' '*.h' | xargs -r clang-format -i
    ;;
  episode)
    build
    # Without arguments: the paper's scene 1 with the adaptive greedy policy, snapshots and plots.
    if [ $# -eq 0 ]; then
      set -- --scene "$root/assets/scenes/paper_scene_1.yaml" --policy greedy --snapshots --plots \
        --out "$root/runs/paper_scene_1-greedy"
    fi
    exec "$(vantage_bin)" episode "$@"
    ;;
  *)
    # Reject a typo before paying for a build when the program already exists.
    if [ ! -x "$(vantage_bin)" ]; then build; fi
    if ! "$(vantage_bin)" commands | grep -qxF -- "$cmd"; then
      echo "tools/run.sh: unknown command '$cmd'" >&2
      usage >&2
      exit 2
    fi
    build
    exec "$(vantage_bin)" "$cmd" "$@"
    ;;
esac
