#!/usr/bin/env bash
# Installs what is missing (Debian 12, as root), builds artiplan, and runs the end-to-end demo on bundled data.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DARTIPLAN_BUILD_TESTS=OFF
cmake --build build -j"$(nproc)" --target plan-solve
bash tools/demo.sh build/tools/plan-solve
