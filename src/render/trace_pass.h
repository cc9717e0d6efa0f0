// Slide "Illumination models" (global): the GPU ray tracers as a pass of the renderer. A compute dispatch
// (shaders/raytrace.comp, shaders/pathtrace.comp) traverses the CPU-built BVH and writes linear radiance per
// pixel into a storage buffer; a full-screen draw (shaders/trace_resolve.*) puts it into the render target
// inside the frame's rendering, so the sRGB encode, readback, contact sheet and swapchain are the raster
// modes' own. The path tracer's buffer accumulates over frames until the view changes (progressive).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <memory>
#include <tuple>
#include <vector>

#include "core/trace_scene.h"
#include "gpu/context.h"
#include "gpu/resources.h"
#include "gpu/shader_compiler.h"
#include "render/material_cache.h"
#include "render/modes.h"
#include "render/scene.h"

namespace wrinkle::render {

struct DrawSettings;

class TracePass {
  public:
    TracePass(const gpu::Context& context, gpu::ShaderCompiler& compiler, VkPipelineCache cache,
              const MaterialCache& materials);
    ~TracePass();
    TracePass(const TracePass&) = delete;
    TracePass& operator=(const TracePass&) = delete;

    // After the material cache prepared every object's maps: (re)builds the BVH and its buffers when the
    // scene's geometry or materials changed, and the pipelines for `settings`. Throws wrinkle::Error.
    void prepare(const Scene& scene, const DrawSettings& settings, VkFormat colorFormat, VkSampleCountFlagBits samples);
    // Outside rendering: the dispatch that traces (or adds samples to) the image of `extent`.
    void recordTrace(VkCommandBuffer cmd, const Scene& scene, const DrawSettings& settings, VkExtent2D extent,
                     uint32_t frameSlot);
    // Inside rendering: the full-screen draw of what the last recordTrace made.
    void recordResolve(VkCommandBuffer cmd, VkFormat colorFormat, VkSampleCountFlagBits samples);
    // The compute and resolve pipelines of `settings` alone (no scene).
    void preparePipelines(const DrawSettings& settings, VkFormat colorFormat, VkSampleCountFlagBits samples);
    // Hot reload: every pipeline in use made again from the shader files; on a compile error the message,
    // and the old pipelines stay.
    std::optional<std::string> reloadShaders();
    std::size_t pipelineCount() const { return compute_.size() + resolve_.size(); }
    // Samples summed in the path tracer's buffer so far (1 for the ray tracer).
    int accumulatedSamples() const { return accumulated_; }

  private:
    using ComputeKey = std::tuple<std::string, int, std::string>;
    using ResolveKey = std::tuple<int, int>;
    struct Slot {
        gpu::Buffer uniforms;
        VkDescriptorSet set = VK_NULL_HANDLE;
    };
    void uploadScene(const Scene& scene, NormalMapTexture normalTexture);
    void ensureImage(VkExtent2D extent);
    void writeDescriptors();
    VkPipeline computePipeline(const DrawSettings& settings);
    VkPipeline resolvePipeline(VkFormat colorFormat, VkSampleCountFlagBits samples);
    gpu::Handle<VkPipeline> buildCompute(const ComputeKey& key);
    gpu::Handle<VkPipeline> buildResolve(const ResolveKey& key);

    const gpu::Context& context_;
    gpu::ShaderCompiler& compiler_;
    VkPipelineCache cache_;
    const MaterialCache& materials_;
    gpu::Handle<VkDescriptorSetLayout> traceLayout_, resolveLayout_;
    gpu::Handle<VkPipelineLayout> tracePipelineLayout_, resolvePipelineLayout_;
    gpu::Handle<VkDescriptorPool> pool_;
    gpu::Handle<VkSampler> repeatSampler_, clampSampler_; // isotropic (gpu/texture.h createTrilinearSampler)
    std::map<ComputeKey, gpu::Handle<VkPipeline>> compute_;
    std::map<ResolveKey, gpu::Handle<VkPipeline>> resolve_;
    Slot slots_[2];
    VkDescriptorSet resolveSet_ = VK_NULL_HANDLE;

    // The uploaded scene, and what it was made from (rebuilt when that changes).
    std::vector<unsigned char> signature_;
    TraceScene traced_;
    gpu::Buffer nodes_, vertices_, triangles_, materialBuffer_;
    std::vector<std::array<VkDescriptorImageInfo, 2>> textureSlots_;
    gpu::Buffer radiance_;
    VkExtent2D extent_{0, 0};
    bool descriptorsStale_ = true;

    // Progressive accumulation: what the sum in radiance_ was made with.
    std::vector<unsigned char> accumulatedView_;
    int accumulated_ = 0;
    int dispatchSamples_ = 0;
    float resolveScale_ = 1.0f;
};

} // namespace wrinkle::render
