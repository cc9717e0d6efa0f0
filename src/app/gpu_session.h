// The Vulkan context, shader compiler and renderer a GPU sub-command needs, made from the common flags
// --device, --validation, --shader-dir.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/args.h"
#include "gpu/context.h"
#include "gpu/shader_compiler.h"
#include "render/renderer.h"

namespace wrinkle::app {

const std::vector<std::string>& gpuOptionNames();   // device, shader-dir
const std::vector<std::string>& gpuSwitchNames();   // validation
const char* gpuOptionsHelp();

struct GpuSession {
    std::unique_ptr<gpu::Context> context;
    std::unique_ptr<gpu::ShaderCompiler> compiler;
    std::unique_ptr<render::Renderer> renderer;

    // Non-zero when validation was on and reported messages: the caller turns that into exit code 1.
    int validationMessages() const { return context->validationMessageCount(); }
};

GpuSession openGpuSession(const Args& args, const std::vector<const char*>& instanceExtensions = {},
                          bool presentation = false);

} // namespace wrinkle::app
