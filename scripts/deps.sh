#!/usr/bin/env bash
# Installs the Debian packages soft9 needs that are missing (as root, or with
# sudo). Usage: scripts/deps.sh build|test|fuzz
set -euo pipefail

# libsdl2-dev: SDL2's headers, for presenting to SDL windows (SDL2 is loaded
# at run time by the programs that use it, never linked into libsoft9);
# libstb-dev: the image decoders of D3DX's texture files; libfreetype-dev
# and fonts-dejavu-core: ID3DXFont's rasterizer and its fonts; libimgui-dev:
# Dear ImGui and its backends' sources (samples/imgui_demo); llvm-15-dev:
# LLVM's ORC JIT (the shared libLLVM-15), which compiles shaders
# (src/core/shader/shader_jit*; without it the interpreter runs them).
build_packages="cmake ninja-build g++ gcc pkg-config libpng-dev zlib1g-dev libsdl2-dev libstb-dev libfreetype-dev fonts-dejavu-core libimgui-dev llvm-15-dev"
# The tests also need GoogleTest, clang (warning checks of the headers),
# python3, mingw-w64's headers and compilers (the ABI oracle; the samples
# built for Windows), and an X server with libX11 for the SDL window test
# (xvfb, xauth for xvfb-run), and Mesa's OSMesa (llvmpipe) for the reference
# images of the ImGui client test (tests/clients/imgui).
test_packages="$build_packages libgtest-dev clang python3 valgrind gcc-mingw-w64-x86-64 g++-mingw-w64-x86-64 mingw-w64-x86-64-dev xvfb xauth libx11-dev libosmesa6-dev"
# The fuzzers (scripts/fuzz.sh): clang and its sanitizer and libFuzzer
# runtimes (libclang-rt-dev).
fuzz_packages="$build_packages clang libclang-rt-dev"

case "${1:-build}" in
  build) wanted=$build_packages ;;
  test) wanted=$test_packages ;;
  fuzz) wanted=$fuzz_packages ;;
  *) echo "usage: $0 build|test|fuzz" >&2; exit 2 ;;
esac

missing=""
for pkg in $wanted; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $pkg"
  fi
done
[ -z "$missing" ] && exit 0

echo "installing:$missing"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
# shellcheck disable=SC2086
$sudo apt-get install -y -qq --no-install-recommends $missing
