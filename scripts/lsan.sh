#!/usr/bin/env bash
# Slower check, not part of CI: the whole test suite built with the
# standalone LeakSanitizer (gcc -fsanitize=leak: no shadow memory, so it runs
# near full speed) in its own build directory (build-lsan/, or
# $SOFT9_LSAN_BUILD_DIR), then run with CTest; any leak at a program's exit
# fails its test. scripts/asan.sh runs the same leak check on top of
# AddressSanitizer. The valgrind tests and the tests that build other
# programs are left out, as in scripts/asan.sh. Extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh test
build="${SOFT9_LSAN_BUILD_DIR:-build-lsan}"
flags="-fsanitize=leak -fno-omit-frame-pointer -O1 -g"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=None -DSOFT9_BUILD_TESTS=ON -DSOFT9_BUILD_SAMPLES=OFF \
  -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=leak -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=leak > /dev/null
cmake --build "$build" ${SOFT9_BUILD_JOBS:+-j "$SOFT9_BUILD_JOBS"}
# Leaks kept by system libraries (tests/sanitizers/lsan_suppressions.txt:
# libdbus, which SDL's video start-up uses).
# allocator_may_return_null: soft9 answers a failed allocation with
# E_OUTOFMEMORY (the resource limit tests ask for terabytes on purpose).
export LSAN_OPTIONS="exitcode=68 allocator_may_return_null=1 suppressions=$PWD/tests/sanitizers/lsan_suppressions.txt ${LSAN_OPTIONS:-}"
# SDL's window surface without its OpenGL-backed framebuffer: on X11 SDL
# otherwise backs SDL_GetWindowSurface with a GL renderer, and Mesa's driver
# leaves allocations at exit in libraries SDL unloads (LeakSanitizer can
# then name neither them nor their caller). soft9's present path is the
# same either way: SDL_GetWindowSurface, SDL_UpdateWindowSurface.
export SDL_FRAMEBUFFER_ACCELERATION=0
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" \
  -E 'no_leaks|^install\.|^headers\.|^samples\.build_for_windows' "$@"
