#!/usr/bin/env bash
# Beyond the lecture: the parallax modes' error against the exact displaced surface over view angle and layer
# count (tests/gpu/test_parallax_curve.cpp), written to docs/parallax.png (gnuplot) and docs/parallax.md.
# Usage: scripts/parallax_curve.sh [build-dir]   (default build/release; builds it when missing)
set -euo pipefail
cd "$(dirname "$0")/.."
command -v gnuplot >/dev/null || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends gnuplot-nox >/dev/null; }
source scripts/gpu_measurement.sh
run_gpu_measurement "${1:-build/release}" 'ParallaxCurve.*'
csv="$out/ParallaxCurve/parallax_error.csv"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for mode in normalmap-tangent parallax parallax-steep parallax-occlusion; do
  awk -F, -v m="$mode" '$1 == "plane" && $3 == m && $4 == "8-32" { print $2, $5 }' "$csv" > "$work/$mode.dat"
done
gnuplot <<GP
set terminal pngcairo size 720,420 font "DejaVu Sans,11"
set output "docs/parallax.png"
set title "Error against the exact displaced plane (rivets, height 4 % of the side)"
set xlabel "view angle from the normal (degrees)"; set ylabel "mean |error| (8-bit units)"
set grid; set key top left
plot "$work/normalmap-tangent.dat" using 1:2 with linespoints lw 2 pt 7 title "normalmap-tangent", \
     "$work/parallax.dat" using 1:2 with linespoints lw 2 pt 5 title "parallax (offset limited)", \
     "$work/parallax-steep.dat" using 1:2 with linespoints lw 2 pt 9 title "parallax-steep", \
     "$work/parallax-occlusion.dat" using 1:2 with linespoints lw 2 pt 13 title "parallax-occlusion"
GP
{
  echo "| view angle | normalmap-tangent | parallax | parallax-steep | parallax-occlusion |"
  echo "| --- | --- | --- | --- | --- |"
  awk -F, '$1 == "plane" && $4 == "8-32" { e[$2, $3] = $5; a[$2] = 1 }
    END { for (d in a) printf "| %s° | %.2f | %.2f | %.2f | %.2f |\n", d, e[d, "normalmap-tangent"], e[d, "parallax"],
          e[d, "parallax-steep"], e[d, "parallax-occlusion"] }' "$csv" | sort -t'|' -k2 -n
  echo
  echo "| layers (parallax-occlusion) | 70° | 80° |"
  echo "| --- | --- | --- |"
  awk -F, '$1 == "plane" && $3 == "parallax-occlusion" && $4 != "8-32" { e[$4, $2] = $5; n[$4] = 1 }
    END { for (s in n) printf "| %s | %.2f | %.2f |\n", s, e[s, 70], e[s, 80] }' "$csv" | sort -t'|' -k2 -n
  echo
  echo "| sphere | mean error |"
  echo "| --- | --- |"
  awk -F, 'NR > 1 { printf "| %s | %.2f |\n", $2, $3 }' "$out/ParallaxCurveSphere/parallax_error_sphere.csv"
} > docs/parallax.md
echo "wrote docs/parallax.png and docs/parallax.md"
