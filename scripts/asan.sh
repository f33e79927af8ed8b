#!/usr/bin/env bash
# Slower check, not part of CI: the whole test suite built with
# AddressSanitizer + UndefinedBehaviorSanitizer (gcc; any UB report is fatal)
# in its own build directory (build-asan/, or $SOFT9_ASAN_BUILD_DIR), then run
# with CTest. LeakSanitizer runs too (detect_leaks=1): a leak at exit fails a
# test. The valgrind tests (*_no_leaks) are left out (valgrind cannot run
# sanitized programs) and so are the tests that build other programs against
# an install or with other compilers (install.*, headers.*, the mingw build
# of the samples): they check the build, not soft9's memory accesses.
# Extra arguments go to ctest (e.g. -R soft9_unit to run the unit suite only).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh test
build="${SOFT9_ASAN_BUILD_DIR:-build-asan}"
# Not UBSan's vptr and enum checks: COM interfaces may be implemented in C
# with hand-built vtables (the tests do, as C programs do), which vptr
# reports; and the SDK's sentinels (D3DFMT_FROM_FILE, D3DX_DEFAULT cast to
# D3DFORMAT) lie outside the enums' ranges, which enum reports.
sanitize="-fsanitize=address,undefined -fno-sanitize=vptr,enum -fno-sanitize-recover=undefined"
flags="$sanitize -fno-omit-frame-pointer -O1 -g"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=None -DSOFT9_BUILD_TESTS=ON -DSOFT9_BUILD_SAMPLES=OFF \
  -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="$sanitize" -DCMAKE_SHARED_LINKER_FLAGS="$sanitize" > /dev/null
cmake --build "$build" ${SOFT9_BUILD_JOBS:+-j "$SOFT9_BUILD_JOBS"}
# allocator_may_return_null: soft9 answers a failed allocation with
# E_OUTOFMEMORY (the resource limit tests ask for terabytes on purpose).
export ASAN_OPTIONS="detect_leaks=1 allocator_may_return_null=1 abort_on_error=0 halt_on_error=1 exitcode=66 detect_stack_use_after_return=1 ${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1 halt_on_error=1 exitcode=67 ${UBSAN_OPTIONS:-}"
# Leaks kept by system libraries (tests/sanitizers/lsan_suppressions.txt:
# libdbus, which SDL's video start-up uses).
export LSAN_OPTIONS="exitcode=68 suppressions=$PWD/tests/sanitizers/lsan_suppressions.txt ${LSAN_OPTIONS:-}"
# SDL's window surface without its OpenGL-backed framebuffer: on X11 SDL
# otherwise backs SDL_GetWindowSurface with a GL renderer, and Mesa's driver
# leaves allocations at exit in libraries SDL unloads (LeakSanitizer can
# then name neither them nor their caller). soft9's present path is the
# same either way: SDL_GetWindowSurface, SDL_UpdateWindowSurface.
export SDL_FRAMEBUFFER_ACCELERATION=0
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" \
  -E 'no_leaks|^install\.|^headers\.|^samples\.build_for_windows' "$@"
