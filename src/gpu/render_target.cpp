#include "gpu/render_target.h"

#include <cstring>

#include "core/error.h"
#include "core/half_float.h"

namespace wrinkle::gpu {

VkFormat colorFormat(ColorEncoding encoding) {
    return encoding == ColorEncoding::Srgb8 ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R16G16B16A16_SFLOAT;
}

namespace {
uint32_t bytesPerPixel(ColorEncoding encoding) { return encoding == ColorEncoding::Srgb8 ? 4 : 8; }
} // namespace

void checkTargetSize(const Context& context, uint32_t width, uint32_t height) {
    uint32_t limit = context.properties().limits.maxImageDimension2D;
    uint32_t fbW = context.properties().limits.maxFramebufferWidth;
    uint32_t fbH = context.properties().limits.maxFramebufferHeight;
    if (width == 0 || height == 0) throw Error("render size must be at least 1x1");
    if (width > limit || height > limit || width > fbW || height > fbH)
        throw Error("render size " + std::to_string(width) + "x" + std::to_string(height) + " exceeds what " +
                    context.deviceName() + " can render (" + std::to_string(std::min(limit, fbW)) + "x" +
                    std::to_string(std::min(limit, fbH)) + ")");
}

RenderTarget::RenderTarget(const Context& context, const TargetDesc& desc) : desc_(desc) {
    checkTargetSize(context, desc.width, desc.height);
    bool msaa = desc.samples != VK_SAMPLE_COUNT_1_BIT;
    if (msaa && (context.properties().limits.framebufferColorSampleCounts & desc.samples) == 0)
        throw Error(context.deviceName() + " cannot render with " + std::to_string(int(desc.samples)) + "x MSAA");
    VkFormat format = colorFormat(desc.encoding);
    color_ = Image(context, {desc.width, desc.height, 1, format,
                             VkImageUsageFlags(VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                               (msaa ? 0 : VK_IMAGE_USAGE_TRANSFER_SRC_BIT)),
                             desc.samples, VK_IMAGE_ASPECT_COLOR_BIT});
    if (msaa)
        resolve_ = Image(context, {desc.width, desc.height, 1, format,
                                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                   VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT});
    depth_ = Image(context, {desc.width, desc.height, 1, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                             desc.samples, VK_IMAGE_ASPECT_DEPTH_BIT});
    readback_ = Buffer(context, VkDeviceSize(desc.width) * desc.height * bytesPerPixel(desc.encoding),
                       VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
}

void RenderTarget::beginRendering(VkCommandBuffer cmd, const float clear[4]) const {
    bool msaa = desc_.samples != VK_SAMPLE_COUNT_1_BIT;
    const Transition toAttachment{VK_PIPELINE_STAGE_2_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                  VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                  // the last frame's readback read it, or (bench) its draws wrote it
                                  VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                  VK_IMAGE_LAYOUT_UNDEFINED,
                                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    imageBarrier(cmd, color_.get(), VK_IMAGE_ASPECT_COLOR_BIT, toAttachment);
    if (msaa) imageBarrier(cmd, resolve_.get(), VK_IMAGE_ASPECT_COLOR_BIT, toAttachment);
    imageBarrier(cmd, depth_.get(), VK_IMAGE_ASPECT_DEPTH_BIT,
                 {VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                  VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                  VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL});

    VkRenderingAttachmentInfo colorAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    colorAttachment.imageView = color_.view();
    colorAttachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colorAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    colorAttachment.storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
    std::memcpy(colorAttachment.clearValue.color.float32, clear, 4 * sizeof(float));
    if (msaa) {
        colorAttachment.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        colorAttachment.resolveImageView = resolve_.view();
        colorAttachment.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    VkRenderingAttachmentInfo depthAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depthAttachment.imageView = depth_.view();
    depthAttachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depthAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depthAttachment.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depthAttachment.clearValue.depthStencil = {1.0f, 0};

    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, {desc_.width, desc_.height}};
    info.layerCount = 1;
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &colorAttachment;
    info.pDepthAttachment = &depthAttachment;
    vkCmdBeginRendering(cmd, &info);

    VkViewport viewport{0.0f, 0.0f, float(desc_.width), float(desc_.height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, {desc_.width, desc_.height}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void RenderTarget::endRendering(VkCommandBuffer cmd) const { vkCmdEndRendering(cmd); }

void RenderTarget::recordReadback(VkCommandBuffer cmd) const {
    imageBarrier(cmd, single().get(), VK_IMAGE_ASPECT_COLOR_BIT,
                 {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL});
    VkBufferImageCopy region{};
    region.bufferRowLength = 0; // tightly packed: the row pitch of the buffer is width * pixel size
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {desc_.width, desc_.height, 1};
    vkCmdCopyImageToBuffer(cmd, single().get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.get(), 1, &region);

    bufferToHostBarrier(cmd, readback_.get());
}

Image8 RenderTarget::readback8() const {
    if (desc_.encoding != ColorEncoding::Srgb8) throw Error("readback8 needs an 8-bit sRGB target");
    readback_.invalidate();
    Image8 image(int(desc_.width), int(desc_.height), 4);
    std::memcpy(image.pixels.data(), readback_.map(), image.pixels.size());
    return image;
}

ImageF RenderTarget::readbackFloat() const {
    readback_.invalidate();
    ImageF image(int(desc_.width), int(desc_.height), 4);
    if (desc_.encoding == ColorEncoding::LinearHalf) {
        const auto* halves = static_cast<const uint16_t*>(readback_.map());
        for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = halfToFloat(halves[i]);
    } else {
        const auto* bytes = static_cast<const uint8_t*>(readback_.map());
        for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = float(bytes[i]) / 255.0f;
    }
    return image;
}

} // namespace wrinkle::gpu
