#include "gpu/texture.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "gpu/check.h"

namespace wrinkle::gpu {

namespace {
constexpr VkFormatFeatureFlags kMipFeatures = VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
                                             VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT;

bool supports(const Context& context, VkFormat format, VkFormatFeatureFlags features) {
    VkFormatProperties props{};
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &props);
    return (props.optimalTilingFeatures & features) == features;
}

Handle<VkSampler> createSampler(const Context& context, const TextureDesc& desc, uint32_t mipLevels) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    VkFilter filter = desc.linearFilter ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
    info.magFilter = filter;
    info.minFilter = filter;
    info.mipmapMode = desc.linearFilter ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = desc.addressMode;
    info.addressModeV = desc.addressMode;
    info.addressModeW = desc.addressMode;
    info.maxLod = float(mipLevels);
    VkPhysicalDeviceFeatures features{};
    vkGetPhysicalDeviceFeatures(context.physicalDevice(), &features);
    if (features.samplerAnisotropy && desc.linearFilter && mipLevels > 1) {
        info.anisotropyEnable = VK_TRUE;
        info.maxAnisotropy = std::min(8.0f, context.properties().limits.maxSamplerAnisotropy);
    }
    VkSampler sampler = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreateSampler(context.device(), &info, nullptr, &sampler));
    VkDevice device = context.device();
    return {sampler, [device](VkSampler s) { vkDestroySampler(device, s, nullptr); }};
}

void recordMipChain(VkCommandBuffer cmd, VkImage image, uint32_t width, uint32_t height, uint32_t levels) {
    for (uint32_t level = 1; level < levels; ++level) {
        imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                      VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL},
                     level - 1, 1);
        int32_t srcW = int32_t(std::max(1u, width >> (level - 1))), srcH = int32_t(std::max(1u, height >> (level - 1)));
        int32_t dstW = int32_t(std::max(1u, width >> level)), dstH = int32_t(std::max(1u, height >> level));
        VkImageBlit2 region{VK_STRUCTURE_TYPE_IMAGE_BLIT_2};
        region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, 1};
        region.srcOffsets[1] = {srcW, srcH, 1};
        region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
        region.dstOffsets[1] = {dstW, dstH, 1};
        VkBlitImageInfo2 blit{VK_STRUCTURE_TYPE_BLIT_IMAGE_INFO_2};
        blit.srcImage = image;
        blit.srcImageLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        blit.dstImage = image;
        blit.dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        blit.regionCount = 1;
        blit.pRegions = &region;
        blit.filter = VK_FILTER_LINEAR;
        vkCmdBlitImage2(cmd, &blit);
    }
    // Every level but the last is now a transfer source; the last is still a transfer destination.
    if (levels > 1)
        imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_PIPELINE_STAGE_2_BLIT_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_2_TRANSFER_READ_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                      VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
                     0, levels - 1);
    imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                 {VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
                 levels - 1, 1);
}
} // namespace

VkFormat heightTextureFormat(const Context& context) {
    return supports(context, VK_FORMAT_R32_SFLOAT, kMipFeatures) ? VK_FORMAT_R32_SFLOAT : VK_FORMAT_R16_SFLOAT;
}

void UploadBatch::add(Buffer staging, std::function<void(VkCommandBuffer)> record) {
    staging_.push_back(std::move(staging));
    steps_.push_back(std::move(record));
}

void UploadBatch::submitAndWait() {
    if (steps_.empty()) return;
    context_.submitAndWait([&](VkCommandBuffer cmd) {
        for (const auto& step : steps_) step(cmd);
    });
    steps_.clear();
    staging_.clear();
}

Texture::Texture(const Context& context, const TextureDesc& desc, const void* texels) {
    UploadBatch batch(context);
    *this = Texture(context, desc, texels, batch);
    batch.submitAndWait();
}

Texture::Texture(const Context& context, const TextureDesc& desc, const void* texels, UploadBatch& batch)
    : desc_(desc) {
    if (desc.width == 0 || desc.height == 0) throw Error("cannot make an empty texture");
    uint32_t limit = context.properties().limits.maxImageDimension2D;
    if (desc.width > limit || desc.height > limit)
        throw Error("texture " + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                    " exceeds the device limit " + std::to_string(limit));
    bool mipmaps = desc.mipmaps && supports(context, desc.format, kMipFeatures);
    uint32_t levels = mipmaps ? uint32_t(std::floor(std::log2(double(std::max(desc.width, desc.height))))) + 1 : 1;
    image_ = Image(context, {desc.width, desc.height, levels, desc.format,
                             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                             VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT});
    std::size_t bytes = std::size_t(desc.width) * desc.height * desc.bytesPerTexel;
    Buffer staging = makeHostBuffer(context, texels, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    VkBuffer source = staging.get();
    VkImage image = image_.get();
    batch.add(std::move(staging), [source, image, desc, levels](VkCommandBuffer cmd) {
        // Every level becomes a transfer destination for the copy *and* for the blits that write the mips:
        // a barrier to COPY alone leaves the blits' writes unordered after the layout transition
        // (SYNC-HAZARD-WRITE-AFTER-WRITE on vkCmdBlitImage2 under synchronization validation).
        imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_PIPELINE_STAGE_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT,
                      VK_ACCESS_2_NONE, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL});
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {desc.width, desc.height, 1};
        vkCmdCopyBufferToImage(cmd, source, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        recordMipChain(cmd, image, desc.width, desc.height, levels);
    });
    sampler_ = createSampler(context, desc, levels);
}

Handle<VkSampler> createTrilinearSampler(const Context& context, VkSamplerAddressMode addressMode) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = VK_FILTER_LINEAR;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    info.addressModeU = info.addressModeV = info.addressModeW = addressMode;
    info.maxLod = VK_LOD_CLAMP_NONE;
    VkSampler sampler = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreateSampler(context.device(), &info, nullptr, &sampler));
    VkDevice device = context.device();
    return {sampler, [device](VkSampler s) { vkDestroySampler(device, s, nullptr); }};
}

} // namespace wrinkle::gpu
