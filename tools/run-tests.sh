#!/usr/bin/env bash
# Installs what is missing (Debian 12, as root), builds artiplan, and runs the whole test suite through CTest;
# then the same suite in an AddressSanitizer + UndefinedBehaviorSanitizer build.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
jobs=$(nproc)
# Tests on (run-demo.sh configures this directory without them); the benchmark tools off, as no test runs them
# (docs/benchmarks.md builds them).
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DARTIPLAN_BUILD_TESTS=ON -DARTIPLAN_BUILD_BENCHMARKS=OFF
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 600
if [ "${ARTIPLAN_SKIP_SANITIZERS:-0}" != 1 ]; then
  # -O1 with line tables only: about half the compile time of -O2 -g, asserts on, stack traces still name lines.
  # Without ROS (docs/ros.md): Debian's ROS libraries are not instrumented and its heavy headers would cost CI
  # minutes a second time; the ROS tests run in the Release build above.
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DARTIPLAN_SANITIZE=ON \
    -DARTIPLAN_BUILD_BENCHMARKS=OFF -DARTIPLAN_WITH_ROS=OFF
  cmake --build build-asan -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 900 -LE install
fi
