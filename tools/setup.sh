#!/usr/bin/env bash
# Installs the Debian packages vantage needs, and only those that are missing.
# Idempotent: when everything is present it does no apt work at all.
set -euo pipefail

packages=(
  cmake g++ ninja-build pkg-config
  libbullet-dev libpcl-dev libeigen3-dev libosmesa6-dev liburdfdom-dev libassimp-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libyaml-cpp-dev nlohmann-json3-dev
  libpng-dev python3 python3-matplotlib clang-format
  python3-jsonschema python3-pil  # the tests: episode.json / results.jsonl schemas, screenshots
  chromium  # the test that opens a campaign's report.html in a headless browser
  slurmctld slurmd slurm-client munge procps  # the campaign tests: a localhost Slurm; pgrep
  libembree-dev  # benchmark only: bench_laser_bench compares against Embree 3; the project builds without it
)

missing=()
for pkg in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$pkg")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "vantage setup: missing Debian packages: ${missing[*]}" >&2
  echo "vantage setup: run as root (or: sudo apt-get install --no-install-recommends ${missing[*]})" >&2
  exit 1
fi

echo "vantage setup: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
