#!/usr/bin/env bash
# Set up traitbench on a fresh Debian 12 machine: install the Debian packages
# that are missing (apt-get as root, sudo otherwise), configure and build,
# then either run the main job on the built-in data (--run) or run the whole
# test suite (--test). --run builds only the CLI (the target `traitbench`),
# --test (and no argument) everything: tests, benchmarks. Safe to re-run:
# installed packages and an existing build are reused (ccache makes rebuilds
# cheap).
#
#   scripts/setup.sh --run    # install, build, run the main job, print its summary
#   scripts/setup.sh --test   # install, build, run every test
#   scripts/setup.sh          # install and build only
#
# Environment: BUILD_DIR (default: build), JOBS (default: all cores).
set -euo pipefail

mode="${1:-}"
case "$mode" in
  --run|--test|"") ;;
  *) echo "usage: $0 [--run|--test]" >&2; exit 2 ;;
esac

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"
jobs="${JOBS:-$(nproc)}"

# Every package the build uses (see CMakeLists.txt). --no-install-recommends
# keeps the install at about 1.4 GiB.
packages=(
  build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev libfmt-dev libtbb-dev libnanoflann-dev libcli11-dev nlohmann-json3-dev libyaml-cpp-dev
  libboost-dev libgmp-dev libmpfr-dev
  libpcl-dev libcgal-dev libopenmesh-dev libopencv-dev libembree-dev libpng-dev
  libgtest-dev libgmock-dev libbenchmark-dev
)
# Only for --test: the tests' own tools (tests/cluster/slurm_test.sh starts a
# single-node Slurm; tests/harness/report_html_test.cpp draws report.html in
# headless Chromium; each skips without them).
test_packages=(slurm-wlm munge chromium)
[ "$mode" != --test ] || packages+=("${test_packages[@]}")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  if [ "$(id -u)" -eq 0 ]; then
    as_root=()
  elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    as_root=(sudo)
  else
    echo "setup: cannot install packages: not root and no password-less sudo." >&2
    echo "setup: ask an administrator to run:" >&2
    echo "  apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
  # Another process may hold the dpkg lock (unattended upgrades): wait for it.
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=300 update -q
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=300 install -y -q \
    --no-install-recommends "${missing[@]}"
fi

# The main job needs only the CLI; the tests and benchmarks are most of the
# build (README: both times measured).
targets=()
[ "$mode" != --run ] || targets=(--target traitbench)
echo "setup: configuring and building ${targets[1]:-everything} in $build with $jobs jobs"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$jobs" "${targets[@]}"

case "$mode" in
  --run)
    # The main job: `run` with no arguments, built-in data, ./traitbench-out.
    cd "$here"
    "$build/harness/traitbench" run
    ;;
  --test)
    ctest --test-dir "$build" --output-on-failure -j "$jobs"
    ;;
esac
