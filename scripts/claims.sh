#!/usr/bin/env bash
# Measures the lecture's claims with wrinkle itself and writes docs/claims.md and docs/*.png (gnuplot).
# Usage: scripts/claims.sh [build-dir]   (default build/release; builds it when missing)
# Every number is a median or a mean from this run, on this machine's device; costs are ratios against a
# floor measured in the same `wrinkle bench` run.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >/dev/null
command -v gnuplot >/dev/null || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends gnuplot-nox >/dev/null; }
source scripts/env.sh
build="${1:-build/release}"
[ -x "$build/wrinkle" ] || scripts/build.sh release
bin="$build/wrinkle"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p docs
size=384x384
frames="${WRINKLE_CLAIMS_FRAMES:-60}"

mean_of() { # compare A B -> mean abs difference (8-bit units), from --json
  { "$bin" compare "$1" "$2" --json || true; } | sed -n 's/.*"mean_abs": \([0-9.eE+-]*\).*/\1/p'
}
median_of() { # bench json, mode, brdf -> median ms
  python3 -c "import json,sys; d=json.load(open('$1')); print([r['median_ms'] for r in d['results'] if r['mode']=='$2' and r['brdf'] in ('$3','-')][0])"
}
ratio() { python3 -c "print(f'{$1/$2:.2f}')"; }

echo "claims: per-vertex error against tessellation"
"$bin" render --scene sphere --mode fragment --tessellation 512 --size $size -o "$work/exact.png" >/dev/null
: > "$work/tessellation.dat"
for t in 8 16 32 64 128; do
  "$bin" render --scene sphere --mode vertex --tessellation $t --size $size -o "$work/v$t.png" >/dev/null
  "$bin" bench --modes vertex,fragment --tessellation $t --size $size --frames "$frames" --json "$work/b$t.json" >/dev/null
  err=$(mean_of "$work/exact.png" "$work/v$t.png")
  echo "$t $err $(median_of "$work/b$t.json" vertex blinn-phong) $(median_of "$work/b$t.json" fragment blinn-phong)" >> "$work/tessellation.dat"
done
gnuplot <<GP
set terminal pngcairo size 720,420 font "DejaVu Sans,11"
set output "docs/tessellation.png"
set title "Per-vertex lighting: error against the per-fragment sphere"
set xlabel "sphere rings (tessellation)"; set ylabel "mean |error| (8-bit units)"
set logscale xy; set grid; set key off
plot "$work/tessellation.dat" using 1:2 with linespoints lw 2 pt 7
GP

echo "claims: cost of each mode (1024x1024, ratio to flat)"
"$bin" bench --size 1024x1024 --frames "$frames" --brdf both --json "$work/bench.json" > "$work/bench.txt"
flat=$(median_of "$work/bench.json" flat -)
vertex=$(median_of "$work/bench.json" vertex blinn-phong)
fragment=$(median_of "$work/bench.json" fragment blinn-phong)
object=$(median_of "$work/bench.json" normalmap-object blinn-phong)
tangent=$(median_of "$work/bench.json" normalmap-tangent blinn-phong)
bump=$(median_of "$work/bench.json" bump blinn-phong)

echo "claims: the wrong ways, with a close light"
# A light close to a coarse plane (per-vertex normalisation errs most across big triangles); mirrored uvs
# (Khronos' NormalTangentMirrorTest) for the handedness.
close="--scene plane --tessellation 3 --eye 0,0,3 --light 0.2,0.1,0.3 --texture sine --size $size"
mirror="--scene ../shared/assets/NormalTangentMirrorTest/NormalTangentMirrorTest.glb --size $size"
: > "$work/variants.txt"
for pair in "fragment normalize-per-vertex" "fragment no-fragment-normalize" "normalmap-tangent srgb-normalmap" \
            "normalmap-tangent flip-green" "normalmap-tangent ignore-handedness"; do
  set -- $pair
  scene=$close; [ "$2" = ignore-handedness ] && scene=$mirror
  "$bin" render $scene --mode "$1" -o "$work/right.png" 2>/dev/null >/dev/null
  "$bin" render $scene --mode "$1" --variant "$2" -o "$work/wrong.png" 2>/dev/null >/dev/null
  echo "| \`$2\` ($1) | $(mean_of "$work/right.png" "$work/wrong.png") |" >> "$work/variants.txt"
done

echo "claims: object vs tangent space, bump vs baked map"
for m in normalmap-object normalmap-tangent bump; do
  "$bin" render --scene torus --mode "$m" --texture rivets --size $size -o "$work/$m.png" >/dev/null
done
obj_tan=$(mean_of "$work/normalmap-object.png" "$work/normalmap-tangent.png")
bump_baked=$(mean_of "$work/bump.png" "$work/normalmap-tangent.png")

echo "claims: tangent frames on the CPU"
mverts="n/a" mikk="n/a"
if [ -x "$build/tests/bench_tangent_frames" ]; then
  tangents_json=$("$build/tests/bench_tangent_frames" --benchmark_filter='(TangentFrames|MikkTSpace)_UvSphere1M$' \
    --benchmark_repetitions=5 --benchmark_report_aggregates_only=true --benchmark_format=json 2>/dev/null)
  median_mverts() { # the named benchmark's median, in Mverts/s
    python3 -c "import json,sys; d=json.loads(sys.argv[1]); print([f\"{b['items_per_second']/1e6:.1f}\" for b in d['benchmarks'] if b['name'] == sys.argv[2] + '_median'][0])" "$tangents_json" "$1"
  }
  mverts=$(median_mverts BM_TangentFrames_UvSphere1M)
  mikk=$(median_mverts BM_MikkTSpace_UvSphere1M)
fi

echo "claims: beyond the lecture (the parallax curve, specular anti-aliasing against supersampling)"
scripts/parallax_curve.sh "$build" >/dev/null
scripts/specular_aa.sh "$build" >/dev/null

{
  echo "# The lecture's claims, measured"
  echo
  echo "Made by \`scripts/claims.sh\` on $(date -u +%Y-%m-%d), device: $(python3 -c "import json; print(json.load(open('$work/bench.json'))['device'])")."
  echo "Costs are GPU-timestamp medians of $frames frames after warm-up, as ratios to \`flat\` in the same run."
  echo
  echo "## Per-vertex lighting: fast but inaccurate, needs finer tessellation"
  echo
  echo "| rings | mean error (8-bit) | vertex ms | fragment ms | fragment / vertex |"
  echo "| --- | --- | --- | --- | --- |"
  while read -r t e v f; do echo "| $t | $e | $v | $f | $(ratio "$f" "$v") |"; done < "$work/tessellation.dat"
  echo
  echo "![error against tessellation](tessellation.png)"
  echo
  echo "## Cost at 1024x1024 (Blinn-Phong)"
  echo
  echo "| mode | median ms | vs flat |"
  echo "| --- | --- | --- |"
  for m in flat vertex fragment bump normalmap-object normalmap-tangent; do
    v=$(median_of "$work/bench.json" $m blinn-phong); echo "| $m | $v | $(ratio "$v" "$flat") |"
  done
  echo
  echo "fragment / vertex: $(ratio "$fragment" "$vertex"); normalmap-object / normalmap-tangent: $(ratio "$object" "$tangent"); bump / normalmap-tangent: $(ratio "$bump" "$tangent")"
  echo
  echo "## The wrong ways (mean |difference| from the right way, 8-bit units)"
  echo
  echo "| variant | mean |"
  echo "| --- | --- |"
  cat "$work/variants.txt"
  echo
  echo "## Spaces and maps"
  echo
  echo "- object-space vs tangent-space normal mapping (torus, rivets): mean $obj_tan"
  echo "- bump mapping vs the baked normal map of the same height field: mean $bump_baked"
  echo "- tangent frames, 1M-vertex UV sphere, one thread: MikkTSpace (glTF) $mikk Mverts/s, per-vertex average (procedural scenes) $mverts Mverts/s"
  echo
  echo '```'
  cat "$work/bench.txt"
  echo '```'
  echo
  echo "## Beyond the lecture: parallax modes against the exact displaced surface"
  echo
  cat docs/parallax.md
  echo
  echo "![error over the view angle](parallax.png)"
  echo
  echo "## Beyond the lecture: specular anti-aliasing against 16x16 supersampling"
  echo
  cat docs/specular-aa.md
  echo
  echo "![supersampled, none, toksvig, kaplanyan, renormalised mips](specular-aa.png)"
} > docs/claims.md.tmp
mv docs/claims.md.tmp docs/claims.md
echo "claims: wrote docs/claims.md, docs/tessellation.png, docs/parallax.png and docs/specular-aa.png"
