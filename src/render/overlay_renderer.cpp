#include "render/overlay_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "gpu/check.h"
#include "gpu/pipeline.h"

namespace wrinkle::render {

namespace {
struct Placement {
    float scale[2];
    float translate[2];
};

gpu::Handle<VkDescriptorPool> makePool(const gpu::Context& context) {
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.maxSets = 1;
    info.poolSizeCount = 1;
    info.pPoolSizes = &size;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreateDescriptorPool(context.device(), &info, nullptr, &pool));
    VkDevice device = context.device();
    return {pool, [device](VkDescriptorPool p) { vkDestroyDescriptorPool(device, p, nullptr); }};
}

// The clip rectangle in framebuffer pixels, inside the target; nullopt when nothing of it is visible.
std::optional<VkRect2D> clipRect(const OverlayCommand& c, const OverlayDrawData& data, VkExtent2D extent) {
    float x0 = std::max(0.0f, (c.clipMinX - data.originX) * data.scaleX);
    float y0 = std::max(0.0f, (c.clipMinY - data.originY) * data.scaleY);
    float x1 = std::min(float(extent.width), (c.clipMaxX - data.originX) * data.scaleX);
    float y1 = std::min(float(extent.height), (c.clipMaxY - data.originY) * data.scaleY);
    if (x1 <= x0 || y1 <= y0) return std::nullopt;
    auto left = int32_t(x0), top = int32_t(y0);
    return VkRect2D{{left, top}, {uint32_t(std::ceil(x1)) - uint32_t(left), uint32_t(std::ceil(y1)) - uint32_t(top)}};
}
} // namespace

OverlayRenderer::OverlayRenderer(const gpu::Context& context, gpu::ShaderCompiler& compiler, VkFormat colorFormat,
                                 const Image8& fontAtlas, VkPipelineCache cache)
    : context_(context) {
    gpu::TextureDesc fontDesc{uint32_t(fontAtlas.width), uint32_t(fontAtlas.height), VK_FORMAT_R8G8B8A8_UNORM, 4,
                              false, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, true};
    font_ = gpu::Texture(context, fontDesc, fontAtlas.pixels.data());
    setLayout_ = gpu::createDescriptorSetLayout(
        context, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}});
    pipelineLayout_ = gpu::createPipelineLayout(context, {setLayout_.get()},
                                                {{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(Placement)}});
    pool_ = makePool(context);
    VkDescriptorSetLayout layout = setLayout_.get();
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool_;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &layout;
    WRINKLE_VK(vkAllocateDescriptorSets(context.device(), &alloc, &set_));
    VkDescriptorImageInfo image{font_.sampler(), font_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set_;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    write.pImageInfo = &image;
    vkUpdateDescriptorSets(context.device(), 1, &write, 0, nullptr);

    gpu::PipelineDesc desc;
    desc.vertexSpirv = &compiler.compile("overlay/overlay.vert", VK_SHADER_STAGE_VERTEX_BIT, {});
    desc.fragmentSpirv = &compiler.compile("overlay/overlay.frag", VK_SHADER_STAGE_FRAGMENT_BIT, {});
    desc.vertexLayout = {sizeof(OverlayVertex),
                         {{0, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(OverlayVertex, x)},
                          {1, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(OverlayVertex, u)},
                          {2, 0, VK_FORMAT_R8G8B8A8_UNORM, offsetof(OverlayVertex, rgba)}}};
    desc.layout = pipelineLayout_;
    desc.colorFormat = colorFormat;
    desc.depthFormat = VK_FORMAT_UNDEFINED;
    desc.cullMode = VK_CULL_MODE_NONE;
    desc.alphaBlend = true;
    desc.cache = cache;
    pipeline_ = gpu::createGraphicsPipeline(context, desc);
}

OverlayRenderer::~OverlayRenderer() { vkDeviceWaitIdle(context_.device()); }

void OverlayRenderer::ensureCapacity(SlotBuffers& slot, std::size_t vertexBytes, std::size_t indexBytes) {
    constexpr VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    // The slot's last frame has completed (the swapchain waited for its fence): its buffers may go.
    if (slot.vertices.size() < vertexBytes)
        slot.vertices = gpu::Buffer(context_, std::max<VkDeviceSize>(vertexBytes * 2, 64 * 1024),
                                    VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, host);
    if (slot.indices.size() < indexBytes)
        slot.indices = gpu::Buffer(context_, std::max<VkDeviceSize>(indexBytes * 2, 32 * 1024),
                                   VK_BUFFER_USAGE_INDEX_BUFFER_BIT, host);
}

void OverlayRenderer::record(VkCommandBuffer cmd, VkExtent2D extent, const OverlayDrawData& data,
                             uint32_t frameSlot) {
    if (data.commands.empty() || data.width <= 0 || data.height <= 0) return;
    SlotBuffers& slot = slots_[frameSlot % gpu::kFramesInFlight];
    std::size_t vertexBytes = data.vertices.size() * sizeof(OverlayVertex);
    std::size_t indexBytes = data.indices.size() * sizeof(uint16_t);
    ensureCapacity(slot, vertexBytes, indexBytes);
    std::memcpy(slot.vertices.map(), data.vertices.data(), vertexBytes);
    std::memcpy(slot.indices.map(), data.indices.data(), indexBytes);
    slot.vertices.flush();
    slot.indices.flush();

    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1, &set_, 0, nullptr);
    VkBuffer vertices = slot.vertices.get();
    VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &zero);
    vkCmdBindIndexBuffer(cmd, slot.indices.get(), 0, VK_INDEX_TYPE_UINT16);
    Placement placement{{2.0f / data.width, 2.0f / data.height},
                        {-1.0f - data.originX * 2.0f / data.width, -1.0f - data.originY * 2.0f / data.height}};
    vkCmdPushConstants(cmd, pipelineLayout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof placement, &placement);
    for (const OverlayCommand& command : data.commands) {
        auto scissor = clipRect(command, data, extent);
        if (!scissor) continue;
        vkCmdSetScissor(cmd, 0, 1, &*scissor);
        vkCmdDrawIndexed(cmd, command.indexCount, 1, command.firstIndex, command.vertexOffset, 0);
    }
    VkRect2D full{{0, 0}, extent};
    vkCmdSetScissor(cmd, 0, 1, &full);
}

} // namespace wrinkle::render
