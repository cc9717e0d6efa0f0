#!/usr/bin/env bash
# Sets up, builds (warnings as errors) and runs the whole test suite; then the CPU tests and the
# bad-input corpus again under AddressSanitizer + UBSan.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
source scripts/env.sh
jobs="$(nproc)"

scripts/build.sh ci
ctest --preset ci -j "$jobs"

if [ "${WRINKLE_SKIP_ASAN:-0}" != "1" ]; then
  scripts/build.sh asan
  # GPU tests run on lavapipe, whose LLVM JIT is not instrumented: ASan covers the CPU layers and the
  # bad-input corpus, where hostile files are parsed, and the image metrics (FLIP's SIMD row buffers).
  scripts/ctest_asan.sh 'core|io|badinput|compare'
fi
