#!/usr/bin/env bash
# Sets up, builds and renders the default demo; prints where the images went.
# Usage: scripts/demo.sh [output-folder]   (default out/demo)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh release --target wrinkle wrinkle_oiio # the tests are scripts/test.sh's
source scripts/env.sh
out="${1:-out/demo}"
mkdir -p "$out"
bin=build/release/wrinkle
# Every mode x BRDF in one labelled sheet: the lecture on one page.
"$bin" render --all-modes --scene torus --size 192x192 -o "$out/all-modes.png"
# "Fast but inaccurate - needs finer tessellation": the same coarse sphere lit per vertex and per fragment.
"$bin" render --scene sphere --mode vertex --tessellation 8 --size 512x512 -o "$out/sphere-vertex-8.png"
"$bin" render --scene sphere --mode fragment --tessellation 8 --size 512x512 -o "$out/sphere-fragment-8.png"
"$bin" render --scene torus --mode normalmap-tangent --brdf cook-torrance --texture bricks --size 768x512 --msaa 4 \
  --eye 0,2.1,2.6 -o "$out/torus-normalmap-tangent-bricks.png"
model=../shared/assets/NormalTangentTest/NormalTangentTest.glb
if [ -f "$model" ]; then # Khronos sample model, CC-BY 4.0 Ed Mackey / Analytical Graphics, Inc.
  "$bin" render --scene "$model" --mode normalmap-tangent --size 768x768 --eye 0,-0.12,3.6 --target 0,-0.12,0 \
    -o "$out/NormalTangentTest.png"
fi
echo "demo images are in $(cd "$out" && pwd)"
