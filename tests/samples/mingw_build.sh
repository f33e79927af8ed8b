#!/usr/bin/env bash
# The samples are plain D3D9 programs: each compiles and links for Windows
# with mingw-w64's g++ against mingw's own d3d9.h / d3dx9.h and import
# libraries (no soft9 header involved).
# Usage: mingw_build.sh <mingw g++> <samples source dir> <work dir>
set -euo pipefail
cxx=$1 samples=$2 work=$3
mkdir -p "$work"
for dir in "$samples"/*/; do
  name=$(basename "$dir")
  [ "$name" = common ] && continue
  # imgui_demo links Debian's libimgui.a, which has no Windows build.
  [ "$name" = imgui_demo ] && continue
  libs="-ld3d9"
  grep -q "d3dx9" "$dir"/*.cpp && libs="$libs -ld3dx9"
  # shellcheck disable=SC2086
  "$cxx" -std=c++17 -Wall -Werror -I"$samples/common" "$dir"/*.cpp "$samples/common/sample_window.cpp" \
    -o "$work/$name.exe" $libs -static-libgcc -static-libstdc++
  echo "built $name.exe"
done
