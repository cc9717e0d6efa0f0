#!/usr/bin/env bash
# Re-renders every golden image of tests/golden/cases.txt. Look at each one before committing it.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
scripts/build.sh release >/dev/null
WRINKLE_UPDATE_GOLDENS=1 WRINKLE_SHADER_DIR="$PWD/shaders" WRINKLE_TEST_OUTPUT="$PWD/build/release/test-output" \
  build/release/tests/wrinkle_gpu_tests --gtest_filter='Cases/Golden.*' | grep '^wrote'
echo "goldens written to tests/golden/ — inspect them (git diff --stat tests/golden) before committing"
