#include "gpu/driver_environment.h"

#include <cstdlib>
#include <string>
#include <system_error>

namespace wrinkle::gpu {

namespace {
std::optional<std::string> environment(const char* name) {
    const char* value = std::getenv(name);
    if (value == nullptr || *value == '\0') return std::nullopt;
    return std::string(value);
}
} // namespace

std::optional<std::filesystem::path> cacheRoot() {
    if (auto xdg = environment("XDG_CACHE_HOME")) return std::filesystem::path(*xdg) / "wrinkle";
    if (auto home = environment("HOME")) return std::filesystem::path(*home) / ".cache" / "wrinkle";
    return std::nullopt;
}

std::optional<std::filesystem::path> isolateDriverShaderCache() {
    auto width = environment("LP_NATIVE_VECTOR_WIDTH");
    if (!width || environment("MESA_SHADER_CACHE_DIR")) return std::nullopt;
    std::string digits;
    for (char c : *width)
        if (c >= '0' && c <= '9') digits += c;
    auto root = cacheRoot();
    if (!root || digits.empty()) return std::nullopt;
    std::filesystem::path dir = *root / ("mesa-lp" + digits);
    std::error_code ignored; // an unwritable cache only costs the JIT its reuse: Mesa then caches nothing
    std::filesystem::create_directories(dir, ignored);
    ::setenv("MESA_SHADER_CACHE_DIR", dir.c_str(), 1);
    return dir;
}

} // namespace wrinkle::gpu
