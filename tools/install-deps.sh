#!/usr/bin/env bash
# Installs artiplan's build and test dependencies from Debian 12 packages (run as root; no-op when present).
set -euo pipefail
packages=(cmake g++ make pkg-config libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev
          libeigen3-dev liburdfdom-dev libopencv-dev libapriltag-dev libfcl-dev libompl-dev
          # ROS 1 for artiplan::ros / artiplan_node (docs/ros.md): client libraries, message headers and .msg files,
          # Debian's message generators, and rosmaster for the tests
          libroscpp-dev libactionlib-dev libactionlib-msgs-dev libstd-msgs-dev libgeometry-msgs-dev
          libsensor-msgs-dev libtrajectory-msgs-dev ros-std-msgs ros-geometry-msgs ros-sensor-msgs
          ros-trajectory-msgs ros-actionlib-msgs python3-genmsg python3-gencpp python3-empy python3-rosmaster)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y --no-install-recommends "${missing[@]}"
fi
