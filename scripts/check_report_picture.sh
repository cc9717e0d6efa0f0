#!/usr/bin/env bash
# Makes docs/check-report.png, the README's picture of a `wrinkle check` report: wrinkle's own golden suite in a
# scratch folder with one golden made the wrong way (torus-nm-tangent-sine-ct drawn with --variant flip-green,
# the mistake its twin stands for), so the report shows a failure first; `--sheet` draws the report's six worst
# cases, expected | actual | diff | FLIP map each. Usage: scripts/check_report_picture.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
build="${1:-build/release}"
wrinkle="${WRINKLE:-$build/wrinkle}"
scratch="$(mktemp -d)"
cp tests/golden/suite.toml tests/golden/*.png "$scratch/"
"$wrinkle" render --scene torus --mode normalmap-tangent --brdf cook-torrance --texture sine --size 160x112 \
  --variant flip-green -o "$scratch/torus-nm-tangent-sine-ct.png" >/dev/null
status=0
"$wrinkle" check "$scratch/suite.toml" --report "$scratch/report" --sheet docs/check-report.png || status=$?
[ "$status" -eq 1 ] || { echo "expected exit 1 (one failing case), got $status" >&2; exit 1; }
echo "wrote docs/check-report.png (the report itself: $scratch/report/index.html)"
