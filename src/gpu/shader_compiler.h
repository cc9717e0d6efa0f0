// GLSL -> SPIR-V at run time with the glslang library: #include, per-variant defines, messages with
// file:line, and a per-process cache (what lets the viewer hot-reload shaders).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/spirv_cache.h"

namespace wrinkle::gpu {

// Where the shaders are: `explicitDir` (--shader-dir), $WRINKLE_SHADER_DIR, next to the executable
// (build tree), <prefix>/share/wrinkle/shaders (installed), then the source tree. Throws an Error listing
// every place it looked.
std::filesystem::path findShaderDir(const std::optional<std::filesystem::path>& explicitDir);

class ShaderCompiler {
  public:
    // `spirvCacheDir`: where compiled modules are kept between runs (gpu/spirv_cache.h); nullopt: nowhere.
    explicit ShaderCompiler(std::filesystem::path shaderDir,
                            std::optional<std::filesystem::path> spirvCacheDir = std::nullopt);

    // `file` is relative to the shader folder; `defines` are "NAME" or "NAME=VALUE".
    // Throws wrinkle::Error with glslang's messages (file:line) on failure.
    const std::vector<uint32_t>& compile(const std::string& file, VkShaderStageFlagBits stage,
                                         const std::vector<std::string>& defines);
    // Forgets what was compiled in this process (hot reload); the disk cache's keys follow the new sources.
    void clearCache() { cache_.clear(); }
    int compilations() const { return compilations_; } // glslang runs, not counting disk-cache hits
    const std::filesystem::path& shaderDir() const { return shaderDir_; }
    std::size_t cacheSize() const { return cache_.size(); }

  private:
    std::filesystem::path shaderDir_;
    std::map<std::string, std::vector<uint32_t>> cache_;
    SpirvCache disk_;
    // The shader folder's digest, taken again whenever its stamp (names, sizes, times) changed: an edit made
    // while the process runs (the viewer's hot reload) never files new SPIR-V under the old sources' key.
    std::string folderStamp_, folderDigest_;
    int compilations_ = 0;
};

} // namespace wrinkle::gpu
