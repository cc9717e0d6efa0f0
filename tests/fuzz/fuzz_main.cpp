// One libFuzzer binary per target: CMake compiles this file with WRINKLE_FUZZ_TARGET set to the target's function
// (tests/fuzz/CMakeLists.txt); scripts/fuzz.sh runs them.
#include "fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    (void)wrinkle::fuzz::WRINKLE_FUZZ_TARGET(data, size);
    return 0;
}
