#!/usr/bin/env bash
# Builds soft9 with its tests and runs the whole default test suite with
# CTest (unit and conformance tests, C/C++ acceptance programs, the ABI check
# against the Windows SDK's values, the install test).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh test
cmake -S . -B build-tests -G Ninja -DSOFT9_BUILD_TESTS=ON > /dev/null
cmake --build build-tests
ctest --test-dir build-tests --output-on-failure -j "$(nproc)"
