#!/usr/bin/env bash
# Slower check, not part of CI: the whole unit suite under valgrind memcheck
# (invalid accesses and definite/indirect leaks fail it). Builds with
# scripts/test.sh's configuration first.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh test
cmake -S . -B build-tests -G Ninja -DSOFT9_BUILD_TESTS=ON > /dev/null
cmake --build build-tests
valgrind --error-exitcode=9 --leak-check=full --errors-for-leak-kinds=definite,indirect -q \
  build-tests/tests/soft9_unit_tests
