// One render session per process: the Vulkan device, the shader compiler, the pipeline cache on disk and the
// renderer with its mesh and texture caches. `render`, `bench`, the viewer and the GPU tests all draw
// through it; nothing above src/render builds a Vulkan object of its own.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "core/image.h"
#include "gpu/context.h"
#include "gpu/gpu_timer.h"
#include "gpu/pipeline_cache.h"
#include "gpu/render_target.h"
#include "gpu/shader_compiler.h"
#include "gpu/swapchain.h"
#include "render/overlay_renderer.h"
#include "render/renderer.h"

namespace wrinkle::render {

struct SessionOptions {
    bool validation = false; // with synchronization validation; any message makes the caller fail
    bool printValidationMessages = true;
    std::string deviceName;                           // --device
    std::optional<std::filesystem::path> shaderDir;   // --shader-dir
    std::vector<const char*> instanceExtensions;       // a window's surface extensions
    bool presentation = false;                        // the viewer: VK_KHR_swapchain
    bool persistentCaches = true; // the pipeline cache and compiled SPIR-V on disk; false: --no-cache
};

class RenderSession {
  public:
    explicit RenderSession(const SessionOptions& options);
    ~RenderSession();
    RenderSession(const RenderSession&) = delete;
    RenderSession& operator=(const RenderSession&) = delete;

    gpu::Context& context() { return *context_; }
    gpu::ShaderCompiler& compiler() { return *compiler_; }
    Renderer& renderer() { return *renderer_; }
    const gpu::PipelineCache& pipelineCache() const { return *pipelineCache_; }
    std::string deviceName() const { return context_->deviceName(); }
    int validationMessages() const { return context_->validationMessageCount(); }

    // A headless target of this size and encoding, made once and reused for every later render of it.
    gpu::RenderTarget& target(const gpu::TargetDesc& desc);
    gpu::GpuTimer& timer();
    // The viewer's window target; takes ownership of `surface`.
    std::unique_ptr<gpu::Swapchain> createSwapchain(VkSurfaceKHR surface, VkExtent2D extent, VkPresentModeKHR mode);
    // The viewer's UI drawer for targets of `colorFormat` (the swapchain's overlay pass).
    std::unique_ptr<OverlayRenderer> createOverlay(VkFormat colorFormat, const Image8& fontAtlas);
    // A timer of its own per frame in flight (the viewer's frame-time graph; timer() is bench's).
    std::unique_ptr<gpu::GpuTimer> createTimer();

    // Waits until the device has finished everything submitted. A headless render() writes uniform slot 0,
    // which a viewer frame still in flight may be reading: the viewer waits first.
    void waitIdle();

    // Headless: prepare, draw, read back.
    Image8 render(const Scene& scene, const DrawSettings& settings, int width, int height,
                  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);
    ImageF renderLinear(const Scene& scene, const DrawSettings& settings, int width, int height,
                        VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

  private:
    using TargetKey = std::tuple<uint32_t, uint32_t, int, int>;
    std::unique_ptr<gpu::Context> context_;
    std::unique_ptr<gpu::PipelineCache> pipelineCache_;
    std::unique_ptr<gpu::ShaderCompiler> compiler_;
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<gpu::GpuTimer> timer_;
    std::map<TargetKey, std::unique_ptr<gpu::RenderTarget>> targets_;
};

} // namespace wrinkle::render
