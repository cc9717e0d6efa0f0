// The scratch folder every fuzz target writes its input into (wrinkle's readers take paths), and the list of
// targets (see fuzz_targets.h).
#include "fuzz/fuzz_targets.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>
#include <unistd.h>

#include <libdeflate.h>

#include "io/png_codec.h"

namespace wrinkle::fuzz {

namespace fs = std::filesystem;

namespace {
struct Scratch {
    fs::path folder;
    Scratch() {
        const char* tmp = std::getenv("TMPDIR");
        std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/wrinkle-fuzz-XXXXXX";
        if (!mkdtemp(pattern.data())) broken("cannot make a scratch folder from " + pattern);
        folder = pattern;
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(folder, ec);
    }
};
} // namespace

fs::path scratchFolder() {
    static Scratch scratch; // destroyed at exit: the folder goes with the process
    return scratch.folder;
}

fs::path writeScratch(const std::string& name, const std::uint8_t* data, std::size_t size) {
    const fs::path path = scratchFolder() / name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    if (!out) broken("cannot write " + path.string());
    return path;
}

std::string withoutScratch(std::string message) {
    const std::string prefix = scratchFolder().string() + "/";
    for (std::size_t at; (at = message.find(prefix)) != std::string::npos;) message.erase(at, prefix.size());
    return message;
}

std::vector<std::uint8_t> withPngCrcsRepaired(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> bytes(data, data + size);
    if (!io::png::hasPngSignature(data, size)) return bytes;
    for (std::size_t at = 8; size - at >= 12;) {
        const std::size_t length = std::size_t(data[at]) << 24 | std::size_t(data[at + 1]) << 16 |
                                   std::size_t(data[at + 2]) << 8 | data[at + 3];
        if (length > size - at - 12) break;
        const std::uint32_t crc = libdeflate_crc32(0, data + at + 4, length + 4);
        for (int i = 0; i < 4; ++i) bytes[at + 8 + length + std::size_t(i)] = std::uint8_t(crc >> (24 - 8 * i));
        at += 12 + length;
    }
    return bytes;
}

void broken(const std::string& what) {
    std::fprintf(stderr, "wrinkle fuzz: broken promise: %s\n", what.c_str());
    std::abort();
}

const std::vector<NamedTarget>& allTargets() {
    static const std::vector<NamedTarget> targets = {{"gltf", gltfTarget},
                                                     {"tangents", tangentsTarget},
                                                     {"png", pngTarget},
                                                     {"jpeg", jpegTarget},
                                                     {"heightmap", heightMapTarget},
                                                     {"compare", compareTarget}};
    return targets;
}

} // namespace wrinkle::fuzz
