#include "request/gpu_session.h"

#include <cstdio>

namespace wrinkle::request {

const std::vector<std::string>& gpuOptionNames() {
    static const std::vector<std::string> names = {"device", "shader-dir"};
    return names;
}
const std::vector<std::string>& gpuSwitchNames() {
    static const std::vector<std::string> names = {"validation", "no-cache"};
    return names;
}

const char* gpuOptionsHelp() {
    return R"(device:
  --device NAME          use the Vulkan device whose name contains NAME (default: a discrete GPU, else lavapipe)
  --validation           enable VK_LAYER_KHRONOS_validation with synchronization validation (also
                         WRINKLE_VALIDATION=1); any message fails the run
  --shader-dir DIR       shader folder (default: next to the binary, then <prefix>/share/wrinkle/shaders)
  --no-cache             neither read nor write wrinkle's caches ($XDG_CACHE_HOME/wrinkle, else
                         ~/.cache/wrinkle): pipelines-<device's pipelineCacheUUID>.bin and spirv/ (compiled
                         shaders, keyed by the glslang version, the defines and every shader file's bytes)
caches: with LP_NATIVE_VECTOR_WIDTH set and MESA_SHADER_CACHE_DIR not, wrinkle gives llvmpipe a shader
  cache of that width's own (<cache>/mesa-lp<width>): Mesa 22.3 reuses code compiled for another width,
  which overruns its vertex buffers.
)";
}

std::unique_ptr<render::RenderSession> openRenderSession(const Args& args,
                                                         const std::vector<const char*>& instanceExtensions,
                                                         bool presentation) {
    render::SessionOptions options;
    options.validation = args.flag("validation") || gpu::validationRequestedByEnvironment();
    options.deviceName = args.get("device", "");
    if (auto dir = args.get("shader-dir")) options.shaderDir = std::filesystem::path(*dir);
    options.instanceExtensions = instanceExtensions;
    options.presentation = presentation;
    options.persistentCaches = !args.flag("no-cache");
    return std::make_unique<render::RenderSession>(options);
}

int validationExitStatus(const render::RenderSession& session, const std::string& command) {
    if (session.validationMessages() == 0) return 0;
    std::fprintf(stderr, "wrinkle %s: %d validation message(s)\n", command.c_str(), session.validationMessages());
    return 1;
}

} // namespace wrinkle::request
