#!/usr/bin/env bash
# Slower check, not part of CI: soft9, the unit test suite and the
# multithreaded stress test (tests/stress, four threads on one
# D3DCREATE_MULTITHREADED device) built with ThreadSanitizer in their own
# build directory (build-tsan/, or $SOFT9_TSAN_BUILD_DIR), then run: the
# unit suite with two worker threads (SOFT9_THREADS=2, so clears, blits and
# large draws run on the worker pool), then the stress test. Any data race
# TSan reports fails it. SOFT9_STRESS_ROUNDS sets the stress rounds per
# thread (default 40); extra arguments go to the unit binary (for example
# --gtest_filter=...).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh test
build="${SOFT9_TSAN_BUILD_DIR:-build-tsan}"
flags="-fsanitize=thread -O1 -g"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=None -DSOFT9_BUILD_TESTS=ON -DSOFT9_BUILD_SAMPLES=OFF \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread > /dev/null
cmake --build "$build" --target soft9_unit_tests soft9_multithread_stress ${SOFT9_BUILD_JOBS:+-j "$SOFT9_BUILD_JOBS"}
# allocator_may_return_null: soft9 answers a failed allocation with
# E_OUTOFMEMORY (the resource limit tests ask for terabytes on purpose).
export TSAN_OPTIONS="halt_on_error=0 exitcode=66 allocator_may_return_null=1 ${TSAN_OPTIONS:-}"
SOFT9_THREADS=2 "$build/tests/soft9_unit_tests" --gtest_brief=1 "$@"
"$build/tests/soft9_multithread_stress"
