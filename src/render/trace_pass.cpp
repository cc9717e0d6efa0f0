#include "render/trace_pass.h"

#include <cstring>
#include <stdexcept>

#include "core/error.h"
#include "core/timings.h"
#include "gpu/check.h"
#include "gpu/pipeline.h"
#include "gpu/resources.h"
#include "gpu/texture.h"
#include "render/renderer.h"
#include "render/trace_geometry.h"
#include "trace_constants.h"

namespace wrinkle::render {
namespace abi {
using vec4 = glm::vec4;
using ivec4 = glm::ivec4;
using mat4 = glm::mat4;
#include "trace_abi.h"
} // namespace abi

namespace {

// std430 TraceMaterialGpu of shaders/lib/trace_scene.glsl.
struct TraceMaterialGpu {
    glm::vec4 baseColor, surface, maps;
    glm::ivec4 flags;
};
static_assert(sizeof(TraceMaterialGpu) == 64);
static_assert(sizeof(abi::TraceUniforms) == 64 + 6 * 16 + 2 * 16 * WRINKLE_TRACE_MAX_LIGHTS);

enum Binding : uint32_t { kUniforms = 0, kNodes = 1, kVertices = 2, kTriangles = 3, kMaterials = 4, kRadiance = 6,
                          kBaseColorMaps = 7, kNormalMaps = 8 };

template <typename T>
void appendBytes(std::vector<unsigned char>& out, const T& value) {
    std::size_t at = out.size();
    out.resize(at + sizeof(T));
    std::memcpy(out.data() + at, &value, sizeof(T));
}

// What the uploaded geometry and materials depend on: a change of any of it rebuilds the BVH.
std::vector<unsigned char> sceneSignature(const Scene& scene, NormalMapTexture normalTexture) {
    std::vector<unsigned char> s;
    appendBytes(s, normalTexture);
    for (const SceneObject& o : scene.objects) {
        appendBytes(s, o.mesh.get());
        appendBytes(s, o.model);
        appendBytes(s, o.material);
        appendBytes(s, o.maps.baseColor.get());
        appendBytes(s, o.maps.normal.get());
        appendBytes(s, o.maps.normalScale);
        appendBytes(s, o.maps.clampToEdge);
        appendBytes(s, o.doubleSided);
        appendBytes(s, o.alphaFactor);
    }
    return s;
}

gpu::Buffer storageBuffer(const gpu::Context& context, const void* data, std::size_t bytes) {
    // A buffer may not be empty: an empty scene still binds one element.
    std::vector<unsigned char> zero(64, 0);
    if (bytes == 0) data = zero.data(), bytes = zero.size();
    return gpu::makeHostBuffer(context, data, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
}

VkDescriptorSetLayoutBinding binding(uint32_t index, VkDescriptorType type, VkShaderStageFlags stages,
                                     uint32_t count = 1) {
    return {index, type, count, stages, nullptr};
}

} // namespace

TracePass::TracePass(const gpu::Context& context, gpu::ShaderCompiler& compiler, VkPipelineCache cache,
                     const MaterialCache& materials)
    : context_(context), compiler_(compiler), cache_(cache), materials_(materials) {
    const VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
    traceLayout_ = gpu::createDescriptorSetLayout(
        context, {binding(kUniforms, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, cs),
                  binding(kNodes, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, cs),
                  binding(kVertices, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, cs),
                  binding(kTriangles, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, cs),
                  binding(kMaterials, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, cs),
                  binding(kRadiance, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, cs),
                  binding(kBaseColorMaps, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, cs, WRINKLE_TRACE_TEXTURE_SLOTS),
                  binding(kNormalMaps, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, cs, WRINKLE_TRACE_TEXTURE_SLOTS)});
    resolveLayout_ = gpu::createDescriptorSetLayout(
        context, {binding(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT)});
    tracePipelineLayout_ = gpu::createPipelineLayout(context, {traceLayout_.get()},
                                                     {{VK_SHADER_STAGE_COMPUTE_BIT, 0, 8}}); // trace_abi.h TraceSamples
    resolvePipelineLayout_ = gpu::createPipelineLayout(context, {resolveLayout_.get()},
                                                       {{VK_SHADER_STAGE_FRAGMENT_BIT, 0, 8}});
    VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 2},
                                    {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2 * 5 + 1},
                                    {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2 * 2 * WRINKLE_TRACE_TEXTURE_SLOTS}};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 3;
    poolInfo.poolSizeCount = 3;
    poolInfo.pPoolSizes = sizes;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreateDescriptorPool(context.device(), &poolInfo, nullptr, &pool));
    VkDevice device = context.device();
    pool_ = gpu::Handle<VkDescriptorPool>(pool, [device](VkDescriptorPool p) { vkDestroyDescriptorPool(device, p, nullptr); });
    VkDescriptorSetLayout layouts[3] = {traceLayout_.get(), traceLayout_.get(), resolveLayout_.get()};
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool_;
    alloc.descriptorSetCount = 3;
    alloc.pSetLayouts = layouts;
    VkDescriptorSet sets[3];
    WRINKLE_VK(vkAllocateDescriptorSets(device, &alloc, sets));
    for (int i = 0; i < 2; ++i) {
        slots_[i].set = sets[i];
        slots_[i].uniforms = gpu::Buffer(context, sizeof(abi::TraceUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                         VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    }
    resolveSet_ = sets[2];
    repeatSampler_ = gpu::createTrilinearSampler(context, VK_SAMPLER_ADDRESS_MODE_REPEAT);
    clampSampler_ = gpu::createTrilinearSampler(context, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
}

TracePass::~TracePass() { vkDeviceWaitIdle(context_.device()); }

void TracePass::uploadScene(const Scene& scene, NormalMapTexture normalTexture) {
    std::vector<unsigned char> signature = sceneSignature(scene, normalTexture);
    if (signature == signature_ && nodes_.get() != VK_NULL_HANDLE) return;
    TraceScene traced = makeTraceScene(scene);
    // One texture slot per distinct textured material; untextured ones read none.
    std::vector<std::array<VkDescriptorImageInfo, 2>> slots;
    std::vector<TraceMaterialGpu> gpuMaterials;
    std::map<std::pair<const void*, const void*>, int> slotOf;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& o = scene.objects[i];
        const TraceMaterial& m = traced.materials[i];
        bool textured = m.baseColor != nullptr || m.normal != nullptr;
        int slot = 0;
        if (textured) {
            auto key = std::make_pair<const void*, const void*>(m.baseColor, m.normal);
            auto it = slotOf.find(key);
            if (it == slotOf.end()) {
                if (slots.size() == WRINKLE_TRACE_TEXTURE_SLOTS)
                    throw Error("raytrace/pathtrace bind at most " + std::to_string(WRINKLE_TRACE_TEXTURE_SLOTS) +
                                " textured materials; this scene has more");
                it = slotOf.emplace(key, int(slots.size())).first;
                auto images = materials_.preparedImages(o.maps, normalTexture);
                for (auto& image : images) image.sampler = m.clampToEdge ? clampSampler_.get() : repeatSampler_.get();
                slots.push_back(images);
            }
            slot = it->second;
        }
        int flags = (m.doubleSided ? WRINKLE_TRACE_DOUBLE_SIDED : 0) | (m.clampToEdge ? WRINKLE_TRACE_CLAMP : 0);
        gpuMaterials.push_back({glm::vec4(m.surface.baseColor, m.alpha),
                                glm::vec4(m.surface.metallic, m.surface.roughness, m.surface.specular, m.surface.shininess),
                                glm::vec4(m.normalScale, 0.0f, 0.0f, 0.0f),
                                glm::ivec4(flags, slot, m.baseColor != nullptr, m.normal != nullptr)});
    }
    if (slots.empty()) slots.push_back(materials_.preparedImages(scene.objects.at(0).maps, normalTexture));
    vkDeviceWaitIdle(context_.device()); // frames in flight may still read the old buffers
    nodes_ = storageBuffer(context_, traced.bvh.nodes.data(), traced.bvh.nodes.size() * sizeof(BvhNode));
    vertices_ = storageBuffer(context_, traced.vertices.data(), traced.vertices.size() * sizeof(TraceVertex));
    triangles_ = storageBuffer(context_, traced.triangles.data(), traced.triangles.size() * sizeof(TraceTriangle));
    materialBuffer_ = storageBuffer(context_, gpuMaterials.data(), gpuMaterials.size() * sizeof(TraceMaterialGpu));
    textureSlots_ = std::move(slots);
    traced_ = std::move(traced);
    signature_ = std::move(signature);
    descriptorsStale_ = true;
    accumulated_ = 0;
    accumulatedView_.clear();
}

void TracePass::prepare(const Scene& scene, const DrawSettings& settings, VkFormat colorFormat,
                        VkSampleCountFlagBits samples) {
    if (scene.objects.empty()) throw Error("mode " + settings.mode + " needs at least one object");
    preparePipelines(settings, colorFormat, samples);
    const VariantInfo* variant = findVariant(settings.variant, settings.mode);
    uploadScene(scene, normalMapTexture(variant));
}

void TracePass::ensureImage(VkExtent2D extent) {
    if (extent.width == extent_.width && extent.height == extent_.height && radiance_.get() != VK_NULL_HANDLE) return;
    vkDeviceWaitIdle(context_.device());
    radiance_ = gpu::Buffer(context_, VkDeviceSize(extent.width) * extent.height * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                            VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    extent_ = extent;
    descriptorsStale_ = true;
    accumulated_ = 0;
    accumulatedView_.clear();
}

void TracePass::writeDescriptors() {
    if (!descriptorsStale_) return;
    std::vector<VkDescriptorImageInfo> base, normal;
    for (int i = 0; i < WRINKLE_TRACE_TEXTURE_SLOTS; ++i) { // unused slots repeat the first
        const auto& slot = textureSlots_[std::size_t(i) < textureSlots_.size() ? std::size_t(i) : 0];
        base.push_back(slot[0]);
        normal.push_back(slot[1]);
    }
    for (Slot& slot : slots_) {
        VkDescriptorBufferInfo buffers[] = {{slot.uniforms.get(), 0, VK_WHOLE_SIZE}, {nodes_.get(), 0, VK_WHOLE_SIZE},
                                            {vertices_.get(), 0, VK_WHOLE_SIZE}, {triangles_.get(), 0, VK_WHOLE_SIZE},
                                            {materialBuffer_.get(), 0, VK_WHOLE_SIZE},
                                            {radiance_.get(), 0, VK_WHOLE_SIZE}};
        const uint32_t bufferBindings[] = {kUniforms, kNodes, kVertices, kTriangles, kMaterials, kRadiance};
        std::vector<VkWriteDescriptorSet> writes;
        for (int i = 0; i < 6; ++i) {
            VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            w.dstSet = slot.set;
            w.dstBinding = bufferBindings[i];
            w.descriptorCount = 1;
            w.descriptorType = i == 0 ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            w.pBufferInfo = &buffers[i];
            writes.push_back(w);
        }
        for (auto [bindingIndex, infos] : {std::pair{kBaseColorMaps, &base}, std::pair{kNormalMaps, &normal}}) {
            VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            w.dstSet = slot.set;
            w.dstBinding = bindingIndex;
            w.descriptorCount = WRINKLE_TRACE_TEXTURE_SLOTS;
            w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
            w.pImageInfo = infos->data();
            writes.push_back(w);
        }
        vkUpdateDescriptorSets(context_.device(), uint32_t(writes.size()), writes.data(), 0, nullptr);
    }
    VkDescriptorBufferInfo radiance{radiance_.get(), 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = resolveSet_;
    w.dstBinding = 0;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    w.pBufferInfo = &radiance;
    vkUpdateDescriptorSets(context_.device(), 1, &w, 0, nullptr);
    descriptorsStale_ = false;
}

gpu::Handle<VkPipeline> TracePass::buildCompute(const ComputeKey& key) {
    const auto& [modeName, brdf, variantName] = key;
    const ModeInfo& mode = findMode(modeName);
    auto defines = shaderDefines(mode, Brdf(brdf), findVariant(variantName, modeName));
    const auto& spirv = compiler_.compile(mode.shaderStem + ".comp", VK_SHADER_STAGE_COMPUTE_BIT, defines);
    return gpu::createComputePipeline(context_, spirv, tracePipelineLayout_, cache_);
}

gpu::Handle<VkPipeline> TracePass::buildResolve(const ResolveKey& key) {
    gpu::PipelineDesc desc;
    desc.vertexSpirv = &compiler_.compile("trace_resolve.vert", VK_SHADER_STAGE_VERTEX_BIT, {});
    desc.fragmentSpirv = &compiler_.compile("trace_resolve.frag", VK_SHADER_STAGE_FRAGMENT_BIT, {});
    desc.layout = resolvePipelineLayout_.get();
    desc.colorFormat = VkFormat(std::get<0>(key));
    desc.samples = VkSampleCountFlagBits(std::get<1>(key));
    desc.cullMode = VK_CULL_MODE_NONE;
    desc.cache = cache_;
    desc.depthTest = false;
    return gpu::createGraphicsPipeline(context_, desc);
}

VkPipeline TracePass::computePipeline(const DrawSettings& settings) {
    ComputeKey key{settings.mode, int(settings.brdf), settings.variant};
    if (auto it = compute_.find(key); it != compute_.end()) return it->second.get();
    return compute_.emplace(key, buildCompute(key)).first->second.get();
}

VkPipeline TracePass::resolvePipeline(VkFormat colorFormat, VkSampleCountFlagBits samples) {
    ResolveKey key{int(colorFormat), int(samples)};
    if (auto it = resolve_.find(key); it != resolve_.end()) return it->second.get();
    return resolve_.emplace(key, buildResolve(key)).first->second.get();
}

void TracePass::preparePipelines(const DrawSettings& settings, VkFormat colorFormat, VkSampleCountFlagBits samples) {
    computePipeline(settings);
    resolvePipeline(colorFormat, samples);
}

std::optional<std::string> TracePass::reloadShaders() {
    std::map<ComputeKey, gpu::Handle<VkPipeline>> compute;
    std::map<ResolveKey, gpu::Handle<VkPipeline>> resolve;
    try {
        for (const auto& entry : compute_) compute.emplace(entry.first, buildCompute(entry.first));
        for (const auto& entry : resolve_) resolve.emplace(entry.first, buildResolve(entry.first));
    } catch (const Error& e) {
        return std::string(e.what()); // the pipelines in use stay
    }
    vkDeviceWaitIdle(context_.device());
    compute_ = std::move(compute);
    resolve_ = std::move(resolve);
    return std::nullopt;
}

namespace {

// What a progressive sum depends on: anything else seen restarts it.
std::vector<unsigned char> viewSignature(const Scene& scene, const DrawSettings& settings, const abi::TraceUniforms& u) {
    std::vector<unsigned char> s;
    abi::TraceUniforms view = u; // all of it but the sample counts, which the accumulation itself moves on
    view.options.y = view.options.z = 0;
    appendBytes(s, view);
    appendBytes(s, scene.camera.eye);
    s.insert(s.end(), settings.mode.begin(), settings.mode.end());
    s.push_back(0);
    s.insert(s.end(), settings.variant.begin(), settings.variant.end());
    appendBytes(s, settings.brdf);
    appendBytes(s, settings.samples);
    appendBytes(s, settings.seed);
    return s;
}
} // namespace

void TracePass::recordTrace(VkCommandBuffer cmd, const Scene& scene, const DrawSettings& settings, VkExtent2D extent,
                            uint32_t frameSlot) {
    if (frameSlot >= 2) throw std::logic_error("trace frame slot out of range");
    if (nodes_.get() == VK_NULL_HANDLE) throw std::logic_error("recordTrace without a prepare() of mode " + settings.mode);
    VkPipeline pipeline = computePipeline(settings);
    ensureImage(extent);
    writeDescriptors();
    const ModeInfo& mode = findMode(settings.mode);
    abi::TraceUniforms u{};
    float aspect = float(extent.width) / float(extent.height);
    u.inverseViewProjection = glm::inverse(scene.camera.viewProjection(aspect));
    u.eye = glm::vec4(scene.camera.eye, 1.0f);
    u.ambient = glm::vec4(scene.ambient, 0.0f);
    u.background = glm::vec4(traced_.background, 1.0f);
    std::vector<TraceLight> lights = traceLights(scene);
    if (lights.size() > WRINKLE_TRACE_MAX_LIGHTS)
        throw Error("the ray tracers take at most " + std::to_string(WRINKLE_TRACE_MAX_LIGHTS) + " lights");
    for (std::size_t i = 0; i < lights.size(); ++i) {
        u.lightPosition[i] = glm::vec4(lights[i].position, 1.0f);
        u.lightRadiance[i] = glm::vec4(lights[i].radiance, 0.0f);
    }
    u.image = glm::ivec4(int(extent.width), int(extent.height), int(lights.size()), int(traced_.triangles.size()));
    // The ray tracer traces once; the path tracer sums settings.samples, all at once or (progressive) one a frame.
    int total = mode.progressive ? std::max(settings.samples, 1) : 1;
    u.options = glm::ivec4(settings.bounces, total, 0, 0);
    u.sampling = glm::ivec4(settings.seed, 0, 0, 0);
    std::vector<unsigned char> view = viewSignature(scene, settings, u);
    if (mode.progressive && settings.progressive) {
        if (view != accumulatedView_) accumulated_ = 0, accumulatedView_ = view;
        dispatchSamples_ = accumulated_ < total ? 1 : 0;
    } else {
        accumulated_ = 0;
        accumulatedView_.clear();
        dispatchSamples_ = total;
    }
    std::memcpy(slots_[frameSlot].uniforms.map(), &u, sizeof u);
    slots_[frameSlot].uniforms.flush();
    int first = accumulated_;
    accumulated_ += dispatchSamples_;
    resolveScale_ = accumulated_ > 0 ? 1.0f / float(accumulated_) : 0.0f;
    if (dispatchSamples_ == 0) return; // converged: the resolve shows the sum as it is
    gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, tracePipelineLayout_, 0, 1, &slots_[frameSlot].set, 0,
                            nullptr);
    const uint32_t group = WRINKLE_TRACE_GROUP;
    // A few samples per dispatch, each dispatch adding to the sum: llvmpipe ends any loop after 65,535
    // iterations, and a pixel's traversal loops over all its samples would pass that (measured: 256 samples
    // of a 32x32 view came out darker than 64).
    for (int chunk = first; chunk < accumulated_; chunk += WRINKLE_TRACE_SAMPLES_PER_DISPATCH) {
        if (chunk != first)
            gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                          VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
        int32_t samples[2] = {chunk, std::min(WRINKLE_TRACE_SAMPLES_PER_DISPATCH, accumulated_ - chunk)};
        vkCmdPushConstants(cmd, tracePipelineLayout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof samples, samples);
        vkCmdDispatch(cmd, (extent.width + group - 1) / group, (extent.height + group - 1) / group, 1);
    }
    gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

void TracePass::recordResolve(VkCommandBuffer cmd, VkFormat colorFormat, VkSampleCountFlagBits samples) {
    if (radiance_.get() == VK_NULL_HANDLE) throw std::logic_error("recordResolve before recordTrace");
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, resolvePipeline(colorFormat, samples));
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, resolvePipelineLayout_, 0, 1, &resolveSet_, 0, nullptr);
    struct {
        int32_t width;
        float scale;
    } push{int32_t(extent_.width), resolveScale_};
    vkCmdPushConstants(cmd, resolvePipelineLayout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push, &push);
    vkCmdDraw(cmd, 3, 1, 0, 0);
}

} // namespace wrinkle::render
