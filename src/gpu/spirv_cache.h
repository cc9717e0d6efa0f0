// Compiled SPIR-V kept on disk between runs: glslang's compile is the largest part of a short render's start
// (about half of `render --mode fragment` at 512x512). An entry's name is a digest of everything its bytes
// depend on: the glslang version, the stage, the defines, the file asked for and the contents of every file
// in the shader folder (includes may come from anywhere in it), so an edited shader never meets a stale one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace wrinkle::gpu {

// 128 bits of two FNV-1a runs with different offsets, as 32 hex digits: a cache key, not a security hash.
class Digest {
  public:
    void add(const std::string& bytes);
    std::string hex() const;

  private:
    std::uint64_t a_ = 0xcbf29ce484222325ull, b_ = 0x84222325cbf29ce4ull;
};

// Every regular file below `dir`, sorted, name and bytes: what the compile of any shader there can read.
std::string shaderFolderDigest(const std::filesystem::path& dir);
// Names, sizes and modification times of the same files: cheap to take before every compile, and it changes
// whenever an edit could have changed the digest (which is then taken again).
std::string shaderFolderStamp(const std::filesystem::path& dir);

class SpirvCache {
  public:
    // `dir`: where the .spv files live; nullopt keeps nothing on disk.
    explicit SpirvCache(std::optional<std::filesystem::path> dir) : dir_(std::move(dir)) {}
    bool enabled() const { return dir_.has_value(); }
    // A stored module, or nullopt when absent or not SPIR-V (a torn or foreign file is ignored).
    std::optional<std::vector<std::uint32_t>> load(const std::string& key) const;
    // Temporary file + rename; a cache that cannot be written only costs the next run a compile.
    void store(const std::string& key, const std::vector<std::uint32_t>& spirv) const;

  private:
    std::optional<std::filesystem::path> dir_;
};

} // namespace wrinkle::gpu
