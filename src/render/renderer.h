// Draws a Scene into a render target, offscreen or swapchain: one draw path for every front end.
#pragma once

#include <map>
#include <optional>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "core/image.h"
#include "gpu/context.h"
#include "gpu/gpu_timer.h"
#include "gpu/pipeline.h"
#include "gpu/render_target.h"
#include "gpu/resources.h"
#include "gpu/shader_compiler.h"
#include "render/material_cache.h"
#include "render/modes.h"
#include "render/scene.h"
#include "render/trace_pass.h"
#include "render/uniform_abi.h"

namespace wrinkle::render {

// The parallax modes' layer count (Tatarchuk 2006): `max` when the view grazes the surface, `min` head-on.
struct ParallaxSteps {
    int min = 8;
    int max = 32;
    bool operator==(const ParallaxSteps&) const = default;
};

struct DrawSettings {
    std::string mode = "fragment";
    Brdf brdf = Brdf::BlinnPhong;
    std::string variant = "none";
    int bounces = 2;          // raytrace: mirror bounces after the primary hit; pathtrace: unused (Russian roulette)
    int samples = 16;         // pathtrace: paths per pixel
    bool progressive = false; // pathtrace: one sample a frame, summed until the view changes (the viewer)
    int seed = 0;             // pathtrace: another seed, another (deterministic) random sequence per pixel
    // Blended objects (glTF alphaMode BLEND) drawn back to front by their centre's view depth, after the opaque
    // ones; false: in the scene's order (the wrong way, --blend-order file).
    bool sortBlended = true;
    ParallaxSteps pomSteps{};
    SpecularAa specularAa = SpecularAa::None; // the lit normal-mapped raster modes; the others ignore it
    bool operator==(const DrawSettings&) const = default;
};

// A mesh without uvs cannot take a mode that samples textures through them: it is drawn in this mode
// (per-fragment lighting with its geometric normal) instead, the rest of the scene in the requested one.
inline constexpr const char* kFallbackMode = "fragment";
// The settings `object` is drawn with: `settings`, or the fallback mode (and no variant that does not apply).
DrawSettings settingsFor(const DrawSettings& settings, const SceneObject& object);

// The GPU copy of one Mesh: vertex and index buffers.
struct GpuMesh {
    gpu::Buffer vertices;
    gpu::Buffer extras; // Mesh::extras (binding 1); empty when the mesh has none
    gpu::Buffer indices;
    uint32_t indexCount = 0;
    glm::vec3 centre{0.0f}; // of the vertices' bounds, model space: where a blended object sorts
};

// The order the objects of `scene` are drawn in (indices into scene.objects): opaque and masked ones first, in
// the scene's order, then the blended ones (glTF alphaMode BLEND, §3.9.4), farthest first by the view depth of
// their centre (`centres[i]`, model space), so that each is composited over what lies behind it; with
// `sortBlended` false, the blended ones in the scene's order (the wrong way).
std::vector<std::size_t> drawOrder(const Scene& scene, const std::vector<glm::vec3>& centres, bool sortBlended);

// Per-object uniforms for one draw: the light and the eye moved world -> model space with M^-1 on the CPU
// (slide "Simple model — Per-object: Transform from WS to MS").
ObjectUniforms objectUniforms(const Scene& scene, const SceneObject& object, float aspect,
                              const ParallaxSteps& steps = {});

// How many frames may be in flight at once (the viewer's two): each has its own uniform slot.
constexpr uint32_t kMaxFrameSlots = 2;

class Renderer {
  public:
    Renderer(const gpu::Context& context, gpu::ShaderCompiler& compiler, VkPipelineCache cache = VK_NULL_HANDLE);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Everything a draw of `scene` with `settings` needs, made before any frame is recorded: the request
    // checked (mode, variant, uvs), pipelines compiled, meshes and textures uploaded (one submit for all
    // textures), descriptor sets written, uniform slots sized. Throws wrinkle::Error naming what is wrong
    // and leaves what was already prepared usable: a failed request never breaks the last good one.
    void prepare(const Scene& scene, const DrawSettings& settings, VkFormat colorFormat, VkSampleCountFlagBits samples);

    // Records the draws of `scene` between target.beginRendering and endRendering (the caller owns those),
    // using the uniform slot `frameSlot` (one per frame in flight, < kMaxFrameSlots). Needs a prepare() of
    // the same scene and settings; it records nothing and throws std::logic_error when that is missing.
    void recordDraws(VkCommandBuffer cmd, VkFormat colorFormat, VkSampleCountFlagBits samples, float aspect,
                     const Scene& scene, const DrawSettings& settings, uint32_t frameSlot = 0);

    // Records what must come before the rendering of a frame (the ray tracers' compute pass; nothing for the
    // raster modes), for a target of `extent`. Needs a prepare() of the same scene and settings.
    void recordBeforeRendering(VkCommandBuffer cmd, VkExtent2D extent, const Scene& scene, const DrawSettings& settings,
                               uint32_t frameSlot = 0);

    // Headless: clear, draw, optionally read back, and wait. With a timer, the timed stretch is the
    // rendering alone (clear + draws), not the readback.
    void drawFrame(gpu::RenderTarget& target, const Scene& scene, const DrawSettings& settings,
                   const gpu::GpuTimer* timer = nullptr, bool readback = true);

    // Headless: clear, draw, read back, wait. Returns the sRGB-encoded RGBA8 image.
    Image8 render(gpu::RenderTarget& target, const Scene& scene, const DrawSettings& settings);
    ImageF renderLinear(gpu::RenderTarget& target, const Scene& scene, const DrawSettings& settings);

    // Builds (and caches) the pipeline now; compile errors surface here with glslang's messages.
    // (The traced modes build their compute and resolve pipelines, counted by tracedPipelinesReady.)
    void preparePipeline(const DrawSettings& settings, VkFormat colorFormat, VkSampleCountFlagBits samples);
    // Samples the path tracer has summed for the image on screen (the viewer's title; 0 for other modes).
    int accumulatedSamples() const { return trace_ ? trace_->accumulatedSamples() : 0; }
    // Hot reload: recompiles every pipeline in use from the shader files. On a compile error it returns
    // glslang's message and keeps the previous pipelines, so drawing goes on.
    std::optional<std::string> reloadShaders();
    std::size_t pipelineCount() const { return pipelines_.size(); }
    std::size_t meshCount() const { return meshes_.size(); }
    // Drops the GPU copies of meshes no scene holds any more (waits for the device first): the viewer calls
    // it after switching scenes. The cache holds each mesh it uploaded, so an address is never reused while
    // a buffer made for it may still be read by a frame in flight.
    void releaseUnusedMeshes();

  private:
    struct UniformSlot {
        gpu::Buffer buffer;
        VkDescriptorSet set = VK_NULL_HANDLE;
        std::size_t capacity = 0; // objects
    };
    // mode, brdf, variant, colour format, samples, double-sided, has a base-colour texture, light count, tone map,
    // mode, brdf, variant, colour format, samples, double-sided, base texture, light count, tone map, glTF maps,
    // alpha blend, specular anti-aliasing, vertex extras (binding 1)
    using PipelineKey =
        std::tuple<std::string, int, std::string, int, int, bool, bool, int, int, bool, bool, int, bool>;

    struct DrawItem {
        VkPipeline pipeline;
        VkDescriptorSet material;
        const GpuMesh* mesh;
    };
    static PipelineKey pipelineKey(const DrawSettings& settings, VkFormat colorFormat,
                                   VkSampleCountFlagBits samples, const Scene& scene, const SceneObject& object);
    VkPipeline pipeline(const PipelineKey& key);
    TracePass& tracePass();
    gpu::Handle<VkPipeline> buildPipeline(const PipelineKey& key);
    const GpuMesh& uploadMesh(const std::shared_ptr<const Mesh>& mesh);
    void ensureUniformCapacity(std::size_t objectCount);
    // The prepared pieces of every draw, looked up before a command is recorded; throws std::logic_error
    // naming what prepare() did not make.
    std::vector<DrawItem> preparedDraws(const Scene& scene, const DrawSettings& settings, VkFormat colorFormat,
                                        VkSampleCountFlagBits samples) const;

    const gpu::Context& context_;
    gpu::ShaderCompiler& compiler_;
    VkPipelineCache pipelineCache_;
    MaterialCache materials_;
    gpu::Handle<VkDescriptorSetLayout> setLayout_;
    gpu::Handle<VkPipelineLayout> pipelineLayout_;
    gpu::Handle<VkDescriptorPool> descriptorPool_;
    std::map<PipelineKey, gpu::Handle<VkPipeline>> pipelines_;
    std::map<const Mesh*, std::pair<std::shared_ptr<const Mesh>, GpuMesh>> meshes_;
    UniformSlot slots_[kMaxFrameSlots];
    std::unique_ptr<TracePass> trace_; // made on the first traced mode's prepare
    VkDeviceSize uniformStride_ = 0;
};

} // namespace wrinkle::render
