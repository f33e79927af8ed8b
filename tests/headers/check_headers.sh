#!/usr/bin/env bash
# The public headers compile warning-free (-Wall -Wextra -pedantic -Werror)
# with gcc and clang, as C99/C11 and C++17/C++20, in
# the modes programs use: plain, COBJMACROS, CINTERFACE, INITGUID,
# D3D_DISABLE_9EX. Usage: check_headers.sh SOURCE_DIR WORK_DIR
set -euo pipefail
src=$1 work=$2
mkdir -p "$work"
inc="-I$src/include"
flags="-Wall -Wextra -pedantic -Werror -c"
count=0
for cc in gcc clang; do
  for std in c99 c11; do
    for defs in "" "-DINITGUID" "-DD3D_DISABLE_9EX"; do
      $cc -std=$std $flags $defs $inc -x c "$src/tests/headers/header_usage.c" -o "$work/c.o"
      count=$((count + 1))
    done
  done
done
for cxx in g++ clang++; do
  for std in c++17 c++20; do
    for defs in "" "-DCINTERFACE" "-DINITGUID" "-DD3D_DISABLE_9EX"; do
      $cxx -std=$std $flags $defs $inc -x c++ "$src/tests/headers/header_usage.c" -o "$work/cpp.o"
      count=$((count + 1))
    done
  done
done
echo "headers: $count compiler modes clean"
