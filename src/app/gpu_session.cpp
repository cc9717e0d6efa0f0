#include "app/gpu_session.h"

namespace wrinkle::app {

const std::vector<std::string>& gpuOptionNames() {
    static const std::vector<std::string> names = {"device", "shader-dir"};
    return names;
}
const std::vector<std::string>& gpuSwitchNames() {
    static const std::vector<std::string> names = {"validation"};
    return names;
}

const char* gpuOptionsHelp() {
    return R"(device:
  --device NAME          use the Vulkan device whose name contains NAME (default: a discrete GPU, else lavapipe)
  --validation           enable VK_LAYER_KHRONOS_validation (also WRINKLE_VALIDATION=1); any message fails the run
  --shader-dir DIR       shader folder (default: next to the binary, then <prefix>/share/wrinkle/shaders)
)";
}

GpuSession openGpuSession(const Args& args, const std::vector<const char*>& instanceExtensions, bool presentation) {
    GpuSession session;
    gpu::ContextOptions options;
    options.validation = args.flag("validation") || gpu::validationRequestedByEnvironment();
    options.deviceName = args.get("device", "");
    options.instanceExtensions = instanceExtensions;
    options.presentation = presentation;
    auto shaderDir = args.get("shader-dir");
    // Find the shaders before starting Vulkan: a missing folder is reported without the driver's start-up cost.
    auto dir = gpu::findShaderDir(shaderDir ? std::optional<std::filesystem::path>(*shaderDir) : std::nullopt);
    session.context = std::make_unique<gpu::Context>(options);
    session.compiler = std::make_unique<gpu::ShaderCompiler>(dir);
    session.renderer = std::make_unique<render::Renderer>(*session.context, *session.compiler);
    return session;
}

} // namespace wrinkle::app
