#!/usr/bin/env bash
# Installs the Debian packages picopilot needs (only those missing) and builds it (Release) in build/.
# Usage: scripts/setup.sh [--no-build]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config
  iceoryx libiceoryx-posh-dev libiceoryx-hoofs-dev libacl1-dev  # the iceoryx headers need acl
  libeigen3-dev libopencv-dev catch2 libyaml-cpp-dev nlohmann-json3-dev libsystemd-dev
  rt-tests stress-ng systemd
  clang-tidy clang-format  # scripts/check_tidy.sh and check_format.sh, part of the test command
  lintian  # the package test (tests/package) checks the .deb with it
  # ROS 1 for the robot interface (--base ros, ros-sim): roscpp, the message packages, and
  # ros-core for roscore, rostopic and rosbag (with the messages' Python side for rostopic echo).
  ros-core libroscpp-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev libstd-msgs-dev
  libtf2-msgs-dev python3-sensor-msgs python3-nav-msgs python3-geometry-msgs python3-tf2-msgs
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

[ "${1:-}" = "--no-build" ] && exit 0
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
