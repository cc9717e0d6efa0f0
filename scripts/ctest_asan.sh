#!/usr/bin/env bash
# Runs the sanitizer suite. LeakSanitizer's stop-the-world tracer itself sometimes segfaults at process exit
# ("Tracer caught signal 11", google/sanitizers#1353) after a test has passed; that is not a finding. A run
# whose only failures carry that signature — no failed assertion, no ASan/UBSan report, no leak report — has
# those tests run once more; anything else fails as it is. The deterministic form of that crash (GCC 12's
# LeakSanitizer reading a garbage dynamic-TLS range once glibc has resized the DTV for the OpenImageIO module's
# libraries: "DTLS 15 at 0x2d25-0x800003e27") is avoided by the asan test preset's
# ASAN_OPTIONS=intercept_tls_get_addr=0 (dynamic TLS is then not scanned; leak detection stays on).
set -euo pipefail
cd "$(dirname "$0")/.."
labels="$1"
log="build/asan/ctest-output.log"
mkdir -p build/asan
if ctest --preset asan -j "$(nproc)" -L "$labels" 2>&1 | tee "$log"; then
  exit 0
fi
if ! grep -q "LeakSanitizer has encountered a fatal error" "$log" ||
   grep -Eq "\[  FAILED  \]|ERROR: AddressSanitizer|ERROR: LeakSanitizer: detected|runtime error:|Timeout|Not Run" "$log"; then
  exit 1
fi
echo "Only LeakSanitizer tracer crashes after passing tests: running those tests once more"
ctest --preset asan --rerun-failed
