#include "render/renderer.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "core/error.h"
#include "core/timings.h"
#include "core/spaces.h"
#include "gpu/check.h"
#include "render/uniform_abi.h"
#include "shading_constants.h"

namespace wrinkle::render {

namespace {
// Binding 0: Vertex; binding 1, only for meshes that have them: VertexExtras (shaders/lib/vertex_input.glsl).
gpu::VertexLayout meshVertexLayout(bool extras) {
    gpu::VertexLayout layout{uint32_t(sizeof(Vertex)),
                             {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, position))},
                              {1, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, normal))},
                              {2, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(Vertex, uv))},
                              {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(Vertex, tangent))}}};
    if (extras) {
        layout.secondStride = uint32_t(sizeof(VertexExtras));
        layout.attributes.push_back({4, 1, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(VertexExtras, uv1))});
        layout.attributes.push_back({5, 1, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(VertexExtras, color))});
    }
    return layout;
}

constexpr uint32_t kMaxUniformSets = 64;
} // namespace

Renderer::Renderer(const gpu::Context& context, gpu::ShaderCompiler& compiler, VkPipelineCache cache)
    : context_(context), compiler_(compiler), pipelineCache_(cache), materials_(context) {
    VkDescriptorSetLayoutBinding objectBinding{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1,
                                               VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    setLayout_ = gpu::createDescriptorSetLayout(context, {objectBinding});
    pipelineLayout_ = gpu::createPipelineLayout(context, {setLayout_.get(), materials_.layout()});

    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, kMaxUniformSets};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    poolInfo.maxSets = kMaxUniformSets;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &size;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreateDescriptorPool(context.device(), &poolInfo, nullptr, &pool));
    VkDevice device = context.device();
    descriptorPool_ = gpu::Handle<VkDescriptorPool>(pool, [device](VkDescriptorPool p) {
        vkDestroyDescriptorPool(device, p, nullptr);
    });

    VkDeviceSize alignment = context.properties().limits.minUniformBufferOffsetAlignment;
    uniformStride_ = (sizeof(ObjectUniforms) + alignment - 1) / alignment * alignment;
}

Renderer::~Renderer() { vkDeviceWaitIdle(context_.device()); }

gpu::Handle<VkPipeline> Renderer::buildPipeline(const PipelineKey& key) {
    const auto& [modeName, brdf, variantName, colorFormat, samples, doubleSided, baseTexture, lightCount, tonemap,
                 gltfMaps, blend, specularAa, vertexExtras] = key;
    const ModeInfo& mode = findMode(modeName);
    const VariantInfo* variant = findVariant(variantName, modeName);
    auto defines = shaderDefines(mode, Brdf(brdf), variant, SpecularAa(specularAa));
    // A define, not a uniform flag: llvmpipe runs both sides of a branch, so a flag-guarded texture read
    // cost every untextured fragment a sample (fragment mode with --texture none: 2.6x flat, now 2.1x).
    if (baseTexture) defines.emplace_back("HAS_BASE_TEXTURE");
    // Defines too: a one-light scene interpolates and sums one light, as before lights were counted.
    defines.emplace_back("WRINKLE_LIGHT_COUNT=" + std::to_string(lightCount));
    if (Tonemap(tonemap) == Tonemap::KhrPbrNeutral) defines.emplace_back("TONEMAP_KHR_PBR_NEUTRAL");
    if (Tonemap(tonemap) == Tonemap::Aces) defines.emplace_back("TONEMAP_ACES");
    if (gltfMaps) defines.emplace_back("GLTF_MATERIAL_MAPS"); // the procedural scenes sample none of them
    if (vertexExtras) defines.emplace_back("HAS_VERTEX_EXTRAS"); // nor read a second uv set or vertex colours
    // Debug views write exact bytes; on a linear target they must not undo an sRGB encode.
    if (colorFormat != VK_FORMAT_R8G8B8A8_SRGB && colorFormat != VK_FORMAT_B8G8R8A8_SRGB)
        defines.emplace_back("LINEAR_TARGET");
    const auto& vertex = compiler_.compile(mode.shaderStem + ".vert", VK_SHADER_STAGE_VERTEX_BIT, defines);
    const auto& fragment = compiler_.compile(mode.shaderStem + ".frag", VK_SHADER_STAGE_FRAGMENT_BIT, defines);

    gpu::PipelineDesc desc;
    desc.vertexSpirv = &vertex;
    desc.fragmentSpirv = &fragment;
    desc.vertexLayout = meshVertexLayout(vertexExtras);
    desc.layout = pipelineLayout_.get();
    desc.colorFormat = VkFormat(colorFormat);
    desc.depthFormat = gpu::kDepthFormat;
    desc.samples = VkSampleCountFlagBits(samples);
    desc.cullMode = doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT;
    desc.alphaBlend = blend; // source-over; a blended surface hides nothing drawn after it
    desc.depthWrite = !blend;
    desc.cache = pipelineCache_;
    return gpu::createGraphicsPipeline(context_, desc);
}

DrawSettings settingsFor(const DrawSettings& settings, const SceneObject& object) {
    if (!findMode(settings.mode).needsUvs || object.mesh->hasUvs) return settings;
    DrawSettings fallback = settings; // per-fragment lighting with the geometric normal: needs no uvs
    fallback.mode = kFallbackMode;
    const VariantInfo* variant = findVariant(settings.variant, settings.mode);
    if (variant && std::find(variant->modes.begin(), variant->modes.end(), kFallbackMode) == variant->modes.end())
        fallback.variant = "none";
    return fallback;
}

Renderer::PipelineKey Renderer::pipelineKey(const DrawSettings& settings, VkFormat colorFormat,
                                            VkSampleCountFlagBits samples, const Scene& scene,
                                            const SceneObject& object) {
    const DrawSettings drawn = settingsFor(settings, object);
    return {drawn.mode,         int(drawn.brdf),            drawn.variant,
            int(colorFormat),   int(samples),               object.doubleSided,
            object.maps.baseColor != nullptr, int(drawnLights(scene).size()), int(scene.tonemap),
            object.maps.hasGltfMaps(), object.alphaBlend,
            takesSpecularAa(findMode(drawn.mode)) ? int(drawn.specularAa) : 0, !object.mesh->extras.empty()};
}

VkPipeline Renderer::pipeline(const PipelineKey& key) {
    if (auto it = pipelines_.find(key); it != pipelines_.end()) return it->second.get();
    return pipelines_.emplace(key, buildPipeline(key)).first->second.get();
}

std::optional<std::string> Renderer::reloadShaders() {
    compiler_.clearCache();
    if (trace_)
        if (auto error = trace_->reloadShaders()) return error;
    std::map<PipelineKey, gpu::Handle<VkPipeline>> rebuilt;
    try {
        for (const auto& entry : pipelines_) rebuilt.emplace(entry.first, buildPipeline(entry.first));
    } catch (const Error& e) {
        return std::string(e.what()); // the pipelines in use stay: drawing goes on with the last good shaders
    }
    vkDeviceWaitIdle(context_.device());
    pipelines_ = std::move(rebuilt);
    return std::nullopt;
}

TracePass& Renderer::tracePass() {
    if (!trace_) trace_ = std::make_unique<TracePass>(context_, compiler_, pipelineCache_, materials_);
    return *trace_;
}

void Renderer::preparePipeline(const DrawSettings& settings, VkFormat colorFormat, VkSampleCountFlagBits samples) {
    findVariant(settings.variant, settings.mode); // checks the mode and that the variant applies to it
    if (findMode(settings.mode).traced) return tracePass().preparePipelines(settings, colorFormat, samples);
    for (bool baseTexture : {false, true})
        pipeline({settings.mode, int(settings.brdf), settings.variant, int(colorFormat), int(samples), false,
                  baseTexture, 1, int(Tonemap::None), false, false,
                  takesSpecularAa(findMode(settings.mode)) ? int(settings.specularAa) : 0, false});
}

void Renderer::prepare(const Scene& scene, const DrawSettings& settings, VkFormat colorFormat,
                       VkSampleCountFlagBits samples) {
    const ModeInfo& mode = findMode(settings.mode);
    const VariantInfo* variant = findVariant(settings.variant, settings.mode);
    for (const SceneObject& object : scene.objects) {
        // The raster modes draw a mesh without uvs in the fallback mode (settingsFor); the tracer has none.
        if (mode.traced && mode.needsUvs && !object.mesh->hasUvs)
            throw Error("mode " + mode.name + " needs texture coordinates, and a mesh of this scene has none");
        if (object.mesh->indices.empty() || object.mesh->vertices.empty()) throw Error("cannot draw an empty mesh");
    }
    // Pipelines first: a shader that does not compile fails the request before anything is uploaded.
    if (mode.traced)
        tracePass().preparePipelines(settings, colorFormat, samples);
    else
        for (const SceneObject& object : scene.objects)
            pipeline(pipelineKey(settings, colorFormat, samples, scene, object));
    timings::Scope timed("upload");
    gpu::UploadBatch uploads(context_);
    try {
        for (const SceneObject& object : scene.objects) {
            uploadMesh(object.mesh);
            materials_.prepare(object.maps, normalMapTexture(variant), uploads);
        }
    } catch (...) {
        uploads.submitAndWait(); // the textures made before the failure are cached: give them their texels
        throw;
    }
    uploads.submitAndWait();
    if (mode.traced) return trace_->prepare(scene, settings, colorFormat, samples);
    ensureUniformCapacity(scene.objects.size());
}

const GpuMesh& Renderer::uploadMesh(const std::shared_ptr<const Mesh>& mesh) {
    auto it = meshes_.find(mesh.get());
    if (it != meshes_.end()) return it->second.second;
    // Host-visible buffers: on a CPU device a staging copy would only cost a second memcpy.
    GpuMesh gpuMesh;
    gpuMesh.vertices = gpu::makeHostBuffer(context_, mesh->vertices.data(), mesh->vertices.size() * sizeof(Vertex),
                                           VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    gpuMesh.indices = gpu::makeHostBuffer(context_, mesh->indices.data(),
                                          mesh->indices.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    gpuMesh.indexCount = uint32_t(mesh->indices.size());
    if (!mesh->extras.empty())
        gpuMesh.extras = gpu::makeHostBuffer(context_, mesh->extras.data(), mesh->extras.size() * sizeof(VertexExtras),
                                             VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    glm::vec3 lo(mesh->vertices.front().position), hi = lo;
    for (const Vertex& v : mesh->vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
    gpuMesh.centre = (lo + hi) * 0.5f;
    auto& slot = meshes_[mesh.get()];
    slot = {mesh, std::move(gpuMesh)};
    return slot.second;
}

void Renderer::releaseUnusedMeshes() {
    vkDeviceWaitIdle(context_.device()); // a frame in flight may still read a buffer about to go
    std::erase_if(meshes_, [](const auto& entry) { return entry.second.first.use_count() == 1; });
}

void Renderer::ensureUniformCapacity(std::size_t objectCount) {
    for (UniformSlot& slot : slots_) {
        if (slot.capacity >= objectCount) continue;
        if (slot.set != VK_NULL_HANDLE) {
            vkDeviceWaitIdle(context_.device()); // the old buffer may be read by a frame in flight
            vkFreeDescriptorSets(context_.device(), descriptorPool_, 1, &slot.set);
            slot.set = VK_NULL_HANDLE;
        }
        std::size_t capacity = std::max<std::size_t>(objectCount, 16);
        slot.buffer = gpu::Buffer(context_, uniformStride_ * capacity, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                  VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        VkDescriptorSetLayout layout = setLayout_.get();
        VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        alloc.descriptorPool = descriptorPool_;
        alloc.descriptorSetCount = 1;
        alloc.pSetLayouts = &layout;
        WRINKLE_VK(vkAllocateDescriptorSets(context_.device(), &alloc, &slot.set));
        VkDescriptorBufferInfo bufferInfo{slot.buffer.get(), 0, sizeof(ObjectUniforms)};
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstSet = slot.set;
        write.dstBinding = 0;
        write.descriptorCount = 1;
        write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
        write.pBufferInfo = &bufferInfo;
        vkUpdateDescriptorSets(context_.device(), 1, &write, 0, nullptr);
        slot.capacity = capacity;
    }
}

std::vector<Renderer::DrawItem> Renderer::preparedDraws(const Scene& scene, const DrawSettings& settings,
                                                        VkFormat colorFormat, VkSampleCountFlagBits samples) const {
    const VariantInfo* variant = findVariant(settings.variant, settings.mode);
    std::vector<DrawItem> items;
    for (const SceneObject& object : scene.objects) {
        auto pipe = pipelines_.find(pipelineKey(settings, colorFormat, samples, scene, object));
        auto mesh = meshes_.find(object.mesh.get());
        VkDescriptorSet material = materials_.preparedSet(object.maps, normalMapTexture(variant));
        if (pipe == pipelines_.end() || mesh == meshes_.end() || material == VK_NULL_HANDLE)
            throw std::logic_error("recordDraws without a prepare() of this scene and mode " + settings.mode);
        items.push_back({pipe->second.get(), material, &mesh->second.second});
    }
    return items;
}

void Renderer::recordDraws(VkCommandBuffer cmd, VkFormat colorFormat, VkSampleCountFlagBits samples, float aspect,
                           const Scene& scene, const DrawSettings& settings, uint32_t frameSlot) {
    if (frameSlot >= kMaxFrameSlots) throw std::logic_error("frame slot out of range");
    if (findMode(settings.mode).traced) {
        if (!trace_) throw std::logic_error("recordDraws without a prepare() of mode " + settings.mode);
        return trace_->recordResolve(cmd, colorFormat, samples);
    }
    UniformSlot& slot = slots_[frameSlot];
    if (slot.capacity < scene.objects.size()) throw std::logic_error("recordDraws before prepare(): uniform slots");
    std::vector<DrawItem> items = preparedDraws(scene, settings, colorFormat, samples); // before any command
    auto* bytes = static_cast<std::byte*>(slot.buffer.map());
    VkPipeline bound = VK_NULL_HANDLE;
    std::vector<glm::vec3> centres;
    for (const DrawItem& item : items) centres.push_back(item.mesh->centre);
    const std::vector<std::size_t> order = drawOrder(scene, centres, settings.sortBlended);
    for (std::size_t i = 0; i < order.size(); ++i) {
        const DrawItem& item = items[order[i]];
        if (item.pipeline != bound) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound = item.pipeline);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 1, 1, &item.material, 0,
                                nullptr);
        ObjectUniforms u = objectUniforms(scene, scene.objects[order[i]], aspect, settings.pomSteps);
        std::memcpy(bytes + i * uniformStride_, &u, sizeof u);
        uint32_t offset = uint32_t(i * uniformStride_);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1, &slot.set, 1, &offset);
        const VkBuffer vertexBuffers[2] = {item.mesh->vertices.get(), item.mesh->extras.get()};
        const VkDeviceSize zeros[2] = {0, 0};
        vkCmdBindVertexBuffers(cmd, 0, item.mesh->extras.get() != VK_NULL_HANDLE ? 2 : 1, vertexBuffers, zeros);
        vkCmdBindIndexBuffer(cmd, item.mesh->indices.get(), 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cmd, item.mesh->indexCount, 1, 0, 0, 0);
    }
    slot.buffer.flush();
}

void Renderer::recordBeforeRendering(VkCommandBuffer cmd, VkExtent2D extent, const Scene& scene,
                                     const DrawSettings& settings, uint32_t frameSlot) {
    if (!findMode(settings.mode).traced) return;
    if (!trace_) throw std::logic_error("recordBeforeRendering without a prepare() of mode " + settings.mode);
    trace_->recordTrace(cmd, scene, settings, extent, frameSlot);
}

void Renderer::drawFrame(gpu::RenderTarget& target, const Scene& scene, const DrawSettings& settings,
                         const gpu::GpuTimer* timer, bool readback) {
    const auto& desc = target.desc();
    VkFormat format = target.format();
    // Everything fallible before recording: errors never leave a half-open command buffer.
    prepare(scene, settings, format, desc.samples);
    float aspect = float(desc.width) / float(desc.height);
    const float clear[4] = {float(WRINKLE_BACKGROUND_R), float(WRINKLE_BACKGROUND_G), float(WRINKLE_BACKGROUND_B),
                            1.0f};
    timings::Scope timed("draw");
    context_.submitAndWait([&](VkCommandBuffer cmd) {
        if (timer != nullptr) timer->begin(cmd);
        recordBeforeRendering(cmd, {desc.width, desc.height}, scene, settings, 0);
        target.beginRendering(cmd, clear);
        recordDraws(cmd, format, desc.samples, aspect, scene, settings, 0);
        target.endRendering(cmd);
        if (timer != nullptr) timer->end(cmd);
        if (readback) target.recordReadback(cmd);
    });
}

Image8 Renderer::render(gpu::RenderTarget& target, const Scene& scene, const DrawSettings& settings) {
    drawFrame(target, scene, settings);
    timings::Scope timed("readback");
    return target.readback8();
}

ImageF Renderer::renderLinear(gpu::RenderTarget& target, const Scene& scene, const DrawSettings& settings) {
    drawFrame(target, scene, settings);
    timings::Scope timed("readback");
    return target.readbackFloat();
}

} // namespace wrinkle::render
