#!/usr/bin/env bash
# Sets up a Debian 12 machine for motiond and builds into ./build. The argument says what for:
#   run   (the default) the packages motiond needs, and motiond with the libraries it links;
#   test  every package, and everything else too: test suites, tools, benchmarks.
# Only missing packages are installed, and a second run rebuilds only what changed, so both are
# cheap to repeat; `test` after `run` builds only what `run` left out. Environment: MOTION_STRICT=ON
# turns warnings into errors, MOTION_BUILD_DIR (default build) and MOTION_CMAKE_ARGS add to the
# configure step.
set -euo pipefail
cd "$(dirname "$0")/.."

what=${1:-run}
run_packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libyaml-cpp-dev libspdlog-dev libcli11-dev nlohmann-json3-dev
  libfastrtps-dev libfastcdr-dev fastddsgen openssl
  liburdfdom-dev libsystemd-dev
)
# What the suites, the tools and the CI stages need beyond that.
test_packages=(
  git systemd libgtest-dev libgmock-dev libbenchmark-dev liborocos-kdl-dev
  rt-tests can-utils user-mode-linux kmod iproute2 gnuplot-nox tshark valgrind
  clang-14 libclang-rt-14-dev
)
case "$what" in
  run) packages=("${run_packages[@]}") ;;
  test) packages=("${run_packages[@]}" "${test_packages[@]}") ;;
  *)
    echo "usage: $0 [run|test]   run: build motiond (default); test: build everything" >&2
    exit 2
    ;;
esac

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "installing: ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build_dir="${MOTION_BUILD_DIR:-build}"
# `run` configures a fresh build without the suites and benchmarks (their packages may be
# missing) and leaves an existing configuration as it is; `test` turns them on.
suites=()
if [ "$what" = test ]; then
  suites=(-DMOTION_BUILD_TESTS=ON -DMOTION_BUILD_BENCHMARKS=ON)
elif [ ! -f "$build_dir/CMakeCache.txt" ]; then
  suites=(-DMOTION_BUILD_TESTS=OFF -DMOTION_BUILD_BENCHMARKS=OFF)
fi
# shellcheck disable=SC2086 # MOTION_CMAKE_ARGS is a list of arguments on purpose
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMOTION_STRICT="${MOTION_STRICT:-OFF}" "${suites[@]}" ${MOTION_CMAKE_ARGS:-}
if [ "$what" = run ]; then
  cmake --build "$build_dir" -j "$(nproc)" --target motiond
else
  cmake --build "$build_dir" -j "$(nproc)"
fi
