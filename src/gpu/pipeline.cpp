#include "gpu/pipeline.h"

#include "core/timings.h"
#include "gpu/check.h"

namespace wrinkle::gpu {

Handle<VkShaderModule> createShaderModule(const Context& context, const std::vector<uint32_t>& spirv) {
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = spirv.size() * sizeof(uint32_t);
    info.pCode = spirv.data();
    VkShaderModule module = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreateShaderModule(context.device(), &info, nullptr, &module));
    VkDevice device = context.device();
    return {module, [device](VkShaderModule m) { vkDestroyShaderModule(device, m, nullptr); }};
}

Handle<VkDescriptorSetLayout> createDescriptorSetLayout(const Context& context,
                                                        const std::vector<VkDescriptorSetLayoutBinding>& bindings) {
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = uint32_t(bindings.size());
    info.pBindings = bindings.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreateDescriptorSetLayout(context.device(), &info, nullptr, &layout));
    VkDevice device = context.device();
    return {layout, [device](VkDescriptorSetLayout l) { vkDestroyDescriptorSetLayout(device, l, nullptr); }};
}

Handle<VkPipelineLayout> createPipelineLayout(const Context& context, const std::vector<VkDescriptorSetLayout>& sets,
                                              const std::vector<VkPushConstantRange>& pushConstants) {
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = uint32_t(sets.size());
    info.pSetLayouts = sets.data();
    info.pushConstantRangeCount = uint32_t(pushConstants.size());
    info.pPushConstantRanges = pushConstants.data();
    VkPipelineLayout layout = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreatePipelineLayout(context.device(), &info, nullptr, &layout));
    VkDevice device = context.device();
    return {layout, [device](VkPipelineLayout l) { vkDestroyPipelineLayout(device, l, nullptr); }};
}

Handle<VkPipeline> createGraphicsPipeline(const Context& context, const PipelineDesc& desc) {
    auto vertex = createShaderModule(context, *desc.vertexSpirv);
    auto fragment = createShaderModule(context, *desc.fragmentSpirv);
    VkPipelineShaderStageCreateInfo stages[2] = {
        {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, vertex, "main",
         nullptr},
        {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, fragment,
         "main", nullptr}};

    const VkVertexInputBindingDescription bindings[2] = {
        {0, desc.vertexLayout.stride, VK_VERTEX_INPUT_RATE_VERTEX},
        {1, desc.vertexLayout.secondStride, VK_VERTEX_INPUT_RATE_VERTEX}};
    VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertexInput.vertexBindingDescriptionCount =
        desc.vertexLayout.stride == 0 ? 0 : desc.vertexLayout.secondStride == 0 ? 1 : 2;
    vertexInput.pVertexBindingDescriptions = bindings;
    vertexInput.vertexAttributeDescriptionCount = uint32_t(desc.vertexLayout.attributes.size());
    vertexInput.pVertexAttributeDescriptions = desc.vertexLayout.attributes.data();

    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = desc.cullMode;
    // Meshes are CCW seen from outside; the projection flips y, which keeps CCW in framebuffer terms.
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = desc.samples;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    // depthTest false: a full-screen pass inside a rendering that has a depth attachment leaves it alone.
    depth.depthTestEnable = desc.depthTest && desc.depthFormat != VK_FORMAT_UNDEFINED;
    depth.depthWriteEnable = desc.depthTest && desc.depthWrite && desc.depthFormat != VK_FORMAT_UNDEFINED;
    depth.depthCompareOp = VK_COMPARE_OP_LESS;
    VkPipelineColorBlendAttachmentState blendAttachment{};
    if (desc.alphaBlend) {
        blendAttachment.blendEnable = VK_TRUE;
        blendAttachment.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
        blendAttachment.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        blendAttachment.colorBlendOp = VK_BLEND_OP_ADD;
        blendAttachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        blendAttachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        blendAttachment.alphaBlendOp = VK_BLEND_OP_ADD;
    }
    blendAttachment.colorWriteMask =
        VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = 1;
    blend.pAttachments = &blendAttachment;
    VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamicStates;

    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &desc.colorFormat;
    rendering.depthAttachmentFormat = desc.depthFormat;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = desc.layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    timings::Scope timed("pipeline");
    WRINKLE_VK(vkCreateGraphicsPipelines(context.device(), desc.cache, 1, &info, nullptr, &pipeline));
    VkDevice device = context.device();
    return {pipeline, [device](VkPipeline p) { vkDestroyPipeline(device, p, nullptr); }};
}

Handle<VkPipeline> createComputePipeline(const Context& context, const std::vector<uint32_t>& spirv,
                                         VkPipelineLayout layout, VkPipelineCache cache) {
    auto module = createShaderModule(context, spirv);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module,
                  "main", nullptr};
    info.layout = layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    timings::Scope timed("pipeline");
    WRINKLE_VK(vkCreateComputePipelines(context.device(), cache, 1, &info, nullptr, &pipeline));
    VkDevice device = context.device();
    return {pipeline, [device](VkPipeline p) { vkDestroyPipeline(device, p, nullptr); }};
}

} // namespace wrinkle::gpu
