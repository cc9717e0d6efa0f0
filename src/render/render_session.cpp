#include "render/render_session.h"

#include "gpu/driver_environment.h"

namespace wrinkle::render {

RenderSession::RenderSession(const SessionOptions& options) {
    // Find the shaders before starting Vulkan: a missing folder is reported without the driver's start-up cost.
    auto shaderDir = gpu::findShaderDir(options.shaderDir);
    gpu::ContextOptions contextOptions;
    contextOptions.validation = options.validation;
    contextOptions.printValidationMessages = options.printValidationMessages;
    contextOptions.deviceName = options.deviceName;
    contextOptions.instanceExtensions = options.instanceExtensions;
    contextOptions.presentation = options.presentation;
    context_ = std::make_unique<gpu::Context>(contextOptions);
    std::optional<std::filesystem::path> cacheFile, spirvDir;
    if (options.persistentCaches)
        if (auto root = gpu::cacheRoot()) {
            cacheFile = gpu::PipelineCache::fileFor(*root, context_->properties());
            spirvDir = *root / "spirv";
        }
    pipelineCache_ = std::make_unique<gpu::PipelineCache>(*context_, cacheFile);
    compiler_ = std::make_unique<gpu::ShaderCompiler>(shaderDir, spirvDir);
    renderer_ = std::make_unique<Renderer>(*context_, *compiler_, pipelineCache_->get());
}

RenderSession::~RenderSession() {
    // The renderer's pipelines go before the cache is saved and the device with it.
    targets_.clear();
    timer_.reset();
    renderer_.reset();
}

gpu::RenderTarget& RenderSession::target(const gpu::TargetDesc& desc) {
    TargetKey key{desc.width, desc.height, int(desc.encoding), int(desc.samples)};
    auto& slot = targets_[key];
    if (!slot) slot = std::make_unique<gpu::RenderTarget>(*context_, desc);
    return *slot;
}

gpu::GpuTimer& RenderSession::timer() {
    if (!timer_) timer_ = std::make_unique<gpu::GpuTimer>(*context_);
    return *timer_;
}

std::unique_ptr<gpu::Swapchain> RenderSession::createSwapchain(VkSurfaceKHR surface, VkExtent2D extent,
                                                               VkPresentModeKHR mode) {
    return std::make_unique<gpu::Swapchain>(*context_, surface, extent, mode);
}

std::unique_ptr<OverlayRenderer> RenderSession::createOverlay(VkFormat colorFormat, const Image8& fontAtlas) {
    return std::make_unique<OverlayRenderer>(*context_, *compiler_, colorFormat, fontAtlas, pipelineCache_->get());
}

std::unique_ptr<gpu::GpuTimer> RenderSession::createTimer() { return std::make_unique<gpu::GpuTimer>(*context_); }

void RenderSession::waitIdle() { vkDeviceWaitIdle(context_->device()); }

Image8 RenderSession::render(const Scene& scene, const DrawSettings& settings, int width, int height,
                             VkSampleCountFlagBits samples) {
    return renderer_->render(target({uint32_t(width), uint32_t(height), gpu::ColorEncoding::Srgb8, samples}), scene,
                             settings);
}

ImageF RenderSession::renderLinear(const Scene& scene, const DrawSettings& settings, int width, int height,
                                   VkSampleCountFlagBits samples) {
    return renderer_->renderLinear(target({uint32_t(width), uint32_t(height), gpu::ColorEncoding::LinearHalf, samples}),
                                   scene, settings);
}

} // namespace wrinkle::render
