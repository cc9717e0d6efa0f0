// Graphics pipelines for dynamic rendering (Vulkan 1.3): no render passes, viewport/scissor dynamic.
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace wrinkle::gpu {

struct VertexLayout {
    uint32_t stride = 0; // binding 0
    std::vector<VkVertexInputAttributeDescription> attributes;
    uint32_t secondStride = 0; // binding 1 (0: none)
};

struct PipelineDesc {
    const std::vector<uint32_t>* vertexSpirv = nullptr;
    const std::vector<uint32_t>* fragmentSpirv = nullptr;
    VertexLayout vertexLayout;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_SRGB;
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT; // UNDEFINED: no depth attachment, no depth test
    bool alphaBlend = false; // source-over with straight alpha (the UI overlay)
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    VkCullModeFlags cullMode = VK_CULL_MODE_BACK_BIT;
    VkPipelineCache cache = VK_NULL_HANDLE; // the process's PipelineCache (gpu/pipeline_cache.h), if any
    bool depthTest = true;
    bool depthWrite = true; // false: tested against the depth but never writing it (blended surfaces)
};

// A desc whose vertexLayout has stride 0 draws without a vertex buffer (gl_VertexIndex only), and depthTest
// false leaves the depth attachment untouched (a full-screen pass).
Handle<VkPipeline> createGraphicsPipeline(const Context& context, const PipelineDesc& desc);
Handle<VkPipeline> createComputePipeline(const Context& context, const std::vector<uint32_t>& spirv,
                                         VkPipelineLayout layout, VkPipelineCache cache = VK_NULL_HANDLE);
Handle<VkShaderModule> createShaderModule(const Context& context, const std::vector<uint32_t>& spirv);
Handle<VkDescriptorSetLayout> createDescriptorSetLayout(const Context& context,
                                                        const std::vector<VkDescriptorSetLayoutBinding>& bindings);
Handle<VkPipelineLayout> createPipelineLayout(const Context& context, const std::vector<VkDescriptorSetLayout>& sets,
                                              const std::vector<VkPushConstantRange>& pushConstants = {});

} // namespace wrinkle::gpu
