# Sourced by the measurement scripts (parallax_curve.sh, specular_aa.sh): builds BUILD when its GPU test binary is
# missing and runs the DISABLED_ measurement tests matching FILTER as ctest would (validation on, the shared
# assets, this checkout's shaders). Sets `out` to the tests' output folder.
# Usage: run_gpu_measurement BUILD FILTER
run_gpu_measurement() {
  local build="$1" filter="$2"
  source scripts/env.sh
  [ -x "$build/tests/wrinkle_gpu_tests" ] || scripts/build.sh "$(basename "$build")"
  out="$(cd "$build" && pwd)/test-output"
  WRINKLE_VALIDATION=1 WRINKLE_UNDER_CTEST=1 WRINKLE_SHARED_ASSETS="$(cd .. && pwd)/shared/assets" \
    WRINKLE_SHADER_DIR="$PWD/shaders" WRINKLE_BINARY="$build/wrinkle" WRINKLE_SOURCE_DIR="$PWD" \
    WRINKLE_TEST_OUTPUT="$out" "$build/tests/wrinkle_gpu_tests" --gtest_also_run_disabled_tests --gtest_filter="$filter"
}
