#!/usr/bin/env bash
# Sets up, builds and renders the default demo; prints where the images went.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh release
source scripts/env.sh
out="${1:-out/demo}"
mkdir -p "$out"
bin=build/release/wrinkle
"$bin" render --scene torus --mode fragment --brdf cook-torrance --size 768x512 --msaa 4 \
  --eye 0,2.1,2.6 --base-color 0.75,0.32,0.12 --roughness 0.3 -o "$out/torus-fragment-cook-torrance.png"
"$bin" render --scene sphere --mode vertex --brdf blinn-phong --tessellation 8 --size 512x512 \
  -o "$out/sphere-vertex-8.png"
"$bin" render --scene sphere --mode fragment --brdf blinn-phong --tessellation 8 --size 512x512 \
  -o "$out/sphere-fragment-8.png"
echo "demo images are in $(cd "$out" && pwd)"
