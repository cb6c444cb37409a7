#!/usr/bin/env bash
# Sets up a Debian 12 machine for motiond and builds it into ./build:
# installs the Debian packages (only those missing, so running it again is cheap), configures
# with CMake and builds every target. Environment: MOTION_STRICT=ON turns warnings into errors,
# MOTION_BUILD_DIR (default build) and MOTION_CMAKE_ARGS add to the configure step.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libyaml-cpp-dev libspdlog-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libfastrtps-dev libfastcdr-dev fastddsgen openssl
  liborocos-kdl-dev liburdfdom-dev libsystemd-dev systemd
  rt-tests can-utils user-mode-linux kmod iproute2 gnuplot-nox tshark
  clang-14 libclang-rt-14-dev
)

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
# shellcheck disable=SC2086 # MOTION_CMAKE_ARGS is a list of arguments on purpose
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMOTION_STRICT="${MOTION_STRICT:-OFF}" ${MOTION_CMAKE_ARGS:-}
cmake --build "$build_dir" -j "$(nproc)"
