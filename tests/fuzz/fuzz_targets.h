// libFuzzer targets for every parser a hostile file reaches (issue 13, "Fuzzing"): glTF (JSON and GLB, read and
// rewritten by `wrinkle tangents`), PNG and
// JPEG decoding, the height map path of `wrinkle height2normal` and the two inputs of `wrinkle compare`. Each
// target writes the bytes where a file would be and runs wrinkle's real reader on them, then checks what the
// reader promises of what it returns (sizes that match the buffers, indices that name vertices, two PNG decoders
// that agree); a broken promise aborts, as a crash would. It returns "" when the input was read, or the one-line
// error it was refused with. fuzz_main.cpp runs one target under libFuzzer (scripts/fuzz.sh); the regression
// test tests/badinput/test_fuzz_regressions.cpp runs every input the fuzzers ever found through the same target
// and pins what each answer must be.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/image_io.h"

namespace wrinkle::fuzz {

// The readers' own limits, lowered so that the fuzzer spends its time parsing rather than decoding large legal
// images (a 16384² texture is legal and takes seconds under ASan); every check they make is still reached.
inline io::ImageLimits fuzzImageLimits() {
    io::ImageLimits limits;
    limits.maxSide = 1024;
    limits.maxPixels = 1 << 18;
    limits.maxFileBytes = 1 << 22;
    return limits;
}

using Target = std::string (*)(const std::uint8_t* data, std::size_t size);

std::string gltfTarget(const std::uint8_t* data, std::size_t size);
// `wrinkle tangents`: the model rewritten with MikkTSpace tangents (io::writeGltfWithTangents), which must load.
std::string tangentsTarget(const std::uint8_t* data, std::size_t size);
std::string pngTarget(const std::uint8_t* data, std::size_t size);
std::string jpegTarget(const std::uint8_t* data, std::size_t size);
std::string heightMapTarget(const std::uint8_t* data, std::size_t size);
// The input holds two images: a 4-byte little-endian length n, then n bytes of EXPECTED, the rest ACTUAL.
std::string compareTarget(const std::uint8_t* data, std::size_t size);

struct NamedTarget {
    const char* name; // the fuzzer's name (fuzz_<name>) and its folder under tests/fuzz/regressions
    Target run;
};
const std::vector<NamedTarget>& allTargets();

// A folder of this process's own under $TMPDIR, removed at exit; `write` puts the bytes into a file in it.
std::filesystem::path scratchFolder();
std::filesystem::path writeScratch(const std::string& name, const std::uint8_t* data, std::size_t size);
// An error message with the scratch folder's path taken out (what the regression list pins).
std::string withoutScratch(std::string message);

// PNG bytes with every chunk's CRC recomputed (other bytes returned as they are): a mutated chunk would almost
// always fail its CRC and stop the reader at its first check. A stored input reproduces, the repair being the same.
std::vector<std::uint8_t> withPngCrcsRepaired(const std::uint8_t* data, std::size_t size);

// A violated promise: prints what and aborts (libFuzzer records the input; a regression test dies).
[[noreturn]] void broken(const std::string& what);

} // namespace wrinkle::fuzz
