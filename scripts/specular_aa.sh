#!/usr/bin/env bash
# Beyond the lecture: specular anti-aliasing against 16x16 supersampling (tests/gpu/test_specular_aa_sweep.cpp):
# each method's error and temporal change on a distant noise-mapped sphere and plane, written to
# docs/specular-aa.md (the README's table) and docs/specular-aa.png (frame 0 of the fine map, Blinn-Phong).
# Usage: scripts/specular_aa.sh [build-dir]   (default build/release; builds it when missing)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/gpu_measurement.sh
run_gpu_measurement "${1:-build/release}" 'SpecularAaSweep.*'
csv="$out/SpecularAaSweep/specular_aa.csv"
tmp="$(mktemp docs/specular-aa.md.XXXXXX)"
trap 'rm -f "$tmp"' EXIT
{
  echo "| map, surface, BRDF | method | mean error | FLIP | change per frame (supersampled: its own) | off the supersampled change |"
  echo "| --- | --- | --- | --- | --- | --- |"
  awk -F, 'NR > 1 { printf "| %s | %s | %.2f | %.3f | %.2f (%.2f) | %.2f |\n", $1, $2, $3, $4, $5, $6, $7 }' "$csv"
} > "$tmp"
mv "$tmp" docs/specular-aa.md
cp "$out/SpecularAaSweep/specular-aa.png" docs/specular-aa.png
echo "wrote docs/specular-aa.md and docs/specular-aa.png"
