#!/usr/bin/env bash
# Robust goldens: runs the golden suite (goldens made at lavapipe's defaults) under other llvmpipe settings —
# 128-bit vectors (what a CPU without AVX2 runs), one thread, both — and prints, per setting, each case that
# is not byte-identical with its mean / max / share over 1 step / FLIP, and the weakest twin of each metric.
# README.md "Robust goldens" quotes its output. Usage: scripts/check_robustness.sh [BUILD_DIR] [SUITE]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
build="${1:-build/release}"
wrinkle="${WRINKLE:-$build/wrinkle}"
suite="${2:-tests/golden/suite.toml}"
out="$(mktemp -d)"
run() { # name, then environment assignments
  local name="$1"; shift
  env "$@" "$wrinkle" check "$suite" --json "$out/$name.json" >"$out/$name.txt" 2>&1 || true
}
run default
run width128 LP_NATIVE_VECTOR_WIDTH=128
run threads1 LP_NUM_THREADS=1
run width128-threads1 LP_NATIVE_VECTOR_WIDTH=128 LP_NUM_THREADS=1
python3 - "$out" <<'PY'
import json, sys, os
out = sys.argv[1]
for name in ["default", "width128", "threads1", "width128-threads1"]:
    j = json.load(open(os.path.join(out, name + ".json")))
    differing = [c for c in j["cases"] if c.get("metrics", {}).get("max_abs", 0) > 0]
    print(f"{name}: {len(j['cases'])} cases, {len(differing)} not byte-identical, counts {j['counts']}")
    for c in differing:
        m = c["metrics"]
        print(f"  {c['name']:28} mean {m['mean_abs']:.4f} max {m['max_abs']:.0f} over {m['over_threshold']:.5f} "
              f"flip {m['flip']:.5f} ({c['status']})")
j = json.load(open(os.path.join(out, "default.json")))
for key in ["mean_abs", "over_threshold", "flip"]:
    twins = [(c["twin"]["metrics"][key], c["name"], c["twin"]["flags"]) for c in j["cases"] if "twin" in c]
    v, n, f = min(twins)
    print(f"weakest twin by {key}: {n} {{{f}}} {v:.4f}")
PY
rm -rf "$out"
