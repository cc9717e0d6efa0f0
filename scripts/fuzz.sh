#!/usr/bin/env bash
# Builds the libFuzzer harnesses (preset `fuzz`: clang, ASan + UBSan) and runs each for SECONDS (default 60),
# niced, seeded from ../shared/assets (the glTF-Validator corpus and the sample models), tests/io/data,
# tests/golden and every stored regression (tests/fuzz/regressions). The corpus each run grows is kept in
# build/fuzz/corpus/<target>; what a fuzzer finds lands in build/fuzz/artifacts/<target>/. A finding becomes a
# regression: fix the code, copy the input to tests/fuzz/regressions/<target>/ and pin its answer in
# tests/fuzz/regressions/outcomes.txt (tests/badinput/test_fuzz_regressions.cpp). Not part of scripts/test.sh.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET ...]  targets: gltf tangents png jpeg heightmap compare (default: all)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(gltf tangents png jpeg heightmap compare)
assets="$(cd .. && pwd)/shared/assets"
[ -d "$assets" ] || { echo "fuzz.sh: $assets is missing (the seeds)" >&2; exit 2; }

nice -n 5 cmake --preset fuzz >/dev/null
nice -n 5 cmake --build --preset fuzz -j "$(nproc)"

out=build/fuzz
seeds="$out/seeds"
rm -rf "$seeds"
mkdir -p "$seeds"/{gltf,tangents,png,jpeg,heightmap,compare}
for f in $(find "$assets" -type f \( -name '*.gltf' -o -name '*.glb' \) -size -256k); do
  cp "$f" "$seeds/gltf/$(echo "${f#"$assets"/}" | tr '/' '_')"
done
cp "$seeds"/gltf/* "$seeds/tangents/"
images=$(find "$assets" tests/io/data tests/golden -type f \( -name '*.png' -o -name '*.jpg' \) -size -64k)
for f in $images; do
  name="$(echo "$f" | tr '/' '_')"
  case "$f" in *.png) cp "$f" "$seeds/png/$name" ;; *.jpg) cp "$f" "$seeds/jpeg/$name" ;; esac
  cp "$f" "$seeds/heightmap/$name"
done
# compare's input: a 4-byte little-endian length, EXPECTED, then ACTUAL. Each image with itself and with the
# next one of the list (sizes differ mostly: that path is an input too).
python3 - "$seeds/compare" $images <<'PY'
import struct, sys
out, files = sys.argv[1], sys.argv[2:]
data = [open(f, 'rb').read() for f in files]
for i, a in enumerate(data):
    for j, b in ((i, a), ((i + 1) % len(data), data[(i + 1) % len(data)])):
        open(f"{out}/pair_{i}_{j}", 'wb').write(struct.pack('<I', len(a)) + a + b)
PY

export TMPDIR=/dev/shm # the targets write each input to a file
status=0
for t in "${targets[@]}"; do
  mkdir -p "$out/corpus/$t" "$out/artifacts/$t"
  regressions=tests/fuzz/regressions/$t
  [ -d "$regressions" ] || regressions=
  dict=tests/fuzz/dict/images.dict
  case "$t" in gltf|tangents) dict=tests/fuzz/dict/gltf.dict ;; png) dict=tests/fuzz/dict/png.dict ;;
               jpeg) dict=tests/fuzz/dict/jpeg.dict ;; esac
  case "$t" in gltf|tangents) max_len=262144 ;; compare) max_len=131072 ;; *) max_len=65536 ;; esac
  echo "== fuzz_$t for ${seconds}s (dictionary $dict)"
  # -timeout: an input that takes 10 s is a hang; -rss_limit_mb: 2 GiB, libFuzzer's default, said out loud.
  nice -n 10 "$out/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=$max_len \
    -dict="$dict" -print_final_stats=1 -artifact_prefix="$out/artifacts/$t/" \
    "$out/corpus/$t" "$seeds/$t" $regressions 2>&1 | tee "$out/fuzz_$t.log" | grep -E '^#[0-9]+.*(INITED|DONE)|ERROR|SUMMARY|stat::' || true
  found=$(find "$out/artifacts/$t" -type f | wc -l)
  echo "== fuzz_$t: $found finding(s) in $out/artifacts/$t"
  [ "$found" -eq 0 ] || status=1
done
exit $status
