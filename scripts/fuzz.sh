#!/usr/bin/env bash
# Slower check, not part of CI: builds one libFuzzer target (fuzz/NAME_fuzzer.cpp)
# with clang, AddressSanitizer and UndefinedBehaviorSanitizer in its own
# build directory (build-fuzz/, or $SOFT9_FUZZ_BUILD_DIR) and runs it for
# SECONDS (default 600) on a copy of its seed corpus (fuzz/corpus/NAME, kept
# in the repository; new inputs go to build-fuzz/corpus/NAME), on
# $SOFT9_FUZZ_JOBS processes (default 1: one process, in the foreground).
# A crash, an out-of-bounds access, undefined behaviour, a leak, an input
# that runs longer than 10 s or makes it use more than 2 GiB stops it and
# leaves the input in build-fuzz/artifacts/. Extra arguments go to
# libFuzzer. libFuzzer's runtime comes with clang (libclang-rt-dev).
# Usage: scripts/fuzz.sh NAME [SECONDS] [libFuzzer flags], NAME one of
#   shader_bytecode vertex_declaration_draw d3dx_image d3dx_assemble_shader state_sequence
set -euo pipefail
cd "$(dirname "$0")/.."
name="${1:?usage: $0 NAME [SECONDS] (NAME: one of fuzz/*_fuzzer.cpp without _fuzzer.cpp)}"
seconds="${2:-600}"
shift $(( $# >= 2 ? 2 : 1 ))
[ -f "fuzz/${name}_fuzzer.cpp" ] || { echo "no fuzzer fuzz/${name}_fuzzer.cpp" >&2; exit 2; }
bash scripts/deps.sh fuzz
build="${SOFT9_FUZZ_BUILD_DIR:-build-fuzz}"
flags="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize=vptr,enum -fno-sanitize-recover=undefined -fno-omit-frame-pointer -O1 -g"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=None -DSOFT9_BUILD_TESTS=OFF -DSOFT9_BUILD_SAMPLES=OFF \
  -DSOFT9_BUILD_FUZZERS=ON -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" > /dev/null
cmake --build "$build" --target "${name}_fuzzer" ${SOFT9_BUILD_JOBS:+-j "$SOFT9_BUILD_JOBS"}
corpus="$build/corpus/$name"
mkdir -p "$corpus" "$build/artifacts"
cp -n "fuzz/corpus/$name"/* "$corpus"/ 2>/dev/null || true
export ASAN_OPTIONS="detect_leaks=1 allocator_may_return_null=1 ${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1 halt_on_error=1 ${UBSAN_OPTIONS:-}"
# SOFT9_SHADER_JIT=0 by default: the documented runs (docs/robustness.md)
# fuzz the interpreter, which is the reference; the JIT compiles each new
# program with LLVM (10-30 ms), which would cut the executions a hundredfold.
# SOFT9_SHADER_JIT=1 fuzzes the JIT's translation instead.
export SOFT9_SHADER_JIT="${SOFT9_SHADER_JIT:-0}"
# SOFT9_THREADS=1: one rendering thread, so a finding replays exactly.
# More than one job: libFuzzer's fork mode, logs in fuzz-N.log.
jobs=()
[ "${SOFT9_FUZZ_JOBS:-1}" -gt 1 ] && jobs=(-jobs="$SOFT9_FUZZ_JOBS" -workers="$SOFT9_FUZZ_JOBS")
SOFT9_THREADS="${SOFT9_THREADS:-1}" "$build/fuzz/${name}_fuzzer" -max_total_time="$seconds" -rss_limit_mb=2048 \
  -timeout=10 -print_final_stats=1 "${jobs[@]}" -artifact_prefix="$build/artifacts/${name}-" "$@" "$corpus"
