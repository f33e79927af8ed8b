#!/usr/bin/env bash
# The main job: builds soft9 and its samples and renders every sample
# headless into out/<sample>.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh build
cmake -S . -B build -G Ninja -DSOFT9_BUILD_TESTS=OFF > /dev/null
cmake --build build
mkdir -p out
for sample in build/samples/sample_*; do
  name=$(basename "$sample")
  name=${name#sample_}
  "$sample" "out/$name.png"
  echo "rendered out/$name.png"
done
