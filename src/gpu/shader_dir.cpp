#include <cstdlib>
#include <system_error>

#include "core/error.h"
#include "gpu/shader_compiler.h"

namespace wrinkle::gpu {

namespace {
std::filesystem::path executableDir() {
    std::error_code error;
    auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
    return error ? std::filesystem::path() : exe.parent_path();
}

bool looksLikeShaderDir(const std::filesystem::path& dir) {
    std::error_code error;
    return std::filesystem::is_regular_file(dir / "lib" / "uniforms.h", error);
}
} // namespace

std::filesystem::path findShaderDir(const std::optional<std::filesystem::path>& explicitDir) {
    std::vector<std::filesystem::path> candidates;
    if (explicitDir) {
        if (looksLikeShaderDir(*explicitDir)) return *explicitDir;
        throw Error("--shader-dir " + explicitDir->string() + " holds no wrinkle shaders (lib/uniforms.h missing)");
    }
    if (const char* env = std::getenv("WRINKLE_SHADER_DIR"); env != nullptr && *env != '\0') {
        if (looksLikeShaderDir(env)) return env;
        throw Error(std::string("WRINKLE_SHADER_DIR=") + env + " holds no wrinkle shaders (lib/uniforms.h missing)");
    }
    auto exe = executableDir();
    if (!exe.empty()) {
        candidates.push_back(exe / "shaders");
        candidates.push_back(exe.parent_path() / WRINKLE_INSTALL_SHADER_SUBDIR);
    }
    candidates.emplace_back(WRINKLE_SOURCE_SHADER_DIR);
    std::string looked;
    for (const auto& dir : candidates) {
        if (looksLikeShaderDir(dir)) return dir;
        looked += (looked.empty() ? "" : ", ") + dir.string();
    }
    throw Error("cannot find the shader folder; looked in: " + looked + " (use --shader-dir)");
}

} // namespace wrinkle::gpu
