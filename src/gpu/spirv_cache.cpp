#include "gpu/spirv_cache.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <system_error>
#include <unistd.h>

namespace wrinkle::gpu {

namespace {
constexpr std::uint32_t kSpirvMagic = 0x07230203u;
constexpr std::uint64_t kFnvPrime = 0x100000001b3ull;

std::string readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
} // namespace

void Digest::add(const std::string& bytes) {
    for (unsigned char c : bytes) {
        a_ = (a_ ^ c) * kFnvPrime;
        b_ = (b_ ^ c) * kFnvPrime;
    }
    // A separator, so ("ab", "c") and ("a", "bc") differ.
    a_ = (a_ ^ 0xffu) * kFnvPrime;
    b_ = (b_ ^ 0xfeu) * kFnvPrime;
}

std::string Digest::hex() const {
    static const char* digits = "0123456789abcdef";
    std::string out;
    for (std::uint64_t word : {a_, b_})
        for (int shift = 60; shift >= 0; shift -= 4) out += digits[(word >> shift) & 15u];
    return out;
}

namespace {
std::vector<std::filesystem::path> filesBelow(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> files;
    std::error_code error;
    for (auto it = std::filesystem::recursive_directory_iterator(dir, error);
         !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error))
        if (it->is_regular_file(error)) files.push_back(it->path());
    std::sort(files.begin(), files.end());
    return files;
}
} // namespace

std::string shaderFolderStamp(const std::filesystem::path& dir) {
    std::string stamp;
    std::error_code error;
    for (const auto& file : filesBelow(dir)) {
        auto size = std::filesystem::file_size(file, error);
        auto time = std::filesystem::last_write_time(file, error).time_since_epoch().count();
        stamp += file.generic_string() + "|" + std::to_string(size) + "|" + std::to_string(time) + "\n";
    }
    return stamp;
}

std::string shaderFolderDigest(const std::filesystem::path& dir) {
    std::error_code error;
    std::vector<std::filesystem::path> files = filesBelow(dir);
    Digest digest;
    for (const auto& file : files) {
        digest.add(std::filesystem::relative(file, dir, error).generic_string());
        digest.add(readBytes(file));
    }
    return digest.hex();
}

std::optional<std::vector<std::uint32_t>> SpirvCache::load(const std::string& key) const {
    if (!dir_) return std::nullopt;
    std::string bytes = readBytes(*dir_ / (key + ".spv"));
    if (bytes.size() < 20 || bytes.size() % 4 != 0) return std::nullopt; // absent, torn or not SPIR-V
    std::vector<std::uint32_t> words(bytes.size() / 4);
    std::copy(bytes.begin(), bytes.end(), reinterpret_cast<char*>(words.data()));
    if (words[0] != kSpirvMagic) return std::nullopt;
    return words;
}

void SpirvCache::store(const std::string& key, const std::vector<std::uint32_t>& spirv) const {
    if (!dir_) return;
    std::error_code error;
    std::filesystem::create_directories(*dir_, error);
    std::filesystem::path file = *dir_ / (key + ".spv");
    std::filesystem::path temporary = file.string() + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(spirv.data()), std::streamsize(spirv.size() * 4));
        if (!out) error = std::make_error_code(std::errc::io_error);
    }
    if (!error) std::filesystem::rename(temporary, file, error);
    if (error) std::filesystem::remove(temporary, error);
}

} // namespace wrinkle::gpu
