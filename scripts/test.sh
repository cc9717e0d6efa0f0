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
  # The asan test preset sets ASAN_OPTIONS=intercept_tls_get_addr=0: GCC 12's LeakSanitizer otherwise reads a
  # garbage dynamic-TLS range once glibc resizes the DTV for the OpenImageIO module and crashes at exit.
  ctest --preset asan -j "$jobs" -L 'core|io|badinput|compare'
fi
