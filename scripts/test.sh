#!/usr/bin/env bash
# Quick start, command 2: install what is missing, build, and run the test suite in parallel.
# Extra arguments go to cmake's configure step (e.g. -DGEODE_SANITIZE=ON -B build-asan).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
BUILD=${GEODE_BUILD_DIR:-build}
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$BUILD" -j"$(nproc)"
ctest --test-dir "$BUILD" -j"$(nproc)" --output-on-failure --timeout 900
