#include "gpu/texture.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <span>

#include "core/error.h"
#include "gpu/check.h"

namespace wrinkle::gpu {

namespace {
bool supports(const Context& context, VkFormat format, VkFormatFeatureFlags features) {
    VkFormatProperties props{};
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &props);
    return (props.optimalTilingFeatures & features) == features;
}

// How the CPU mip builder reads a format's texels; throws for a format it has no arithmetic for.
MipChainShape mipShape(const TextureDesc& desc) {
    MipChainShape shape{desc.width, desc.height, 4, MipTexel::Unorm8};
    switch (desc.format) {
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB: break;
    case VK_FORMAT_R8_UNORM: shape.channels = 1; break;
    case VK_FORMAT_R16_SFLOAT: shape = {desc.width, desc.height, 1, MipTexel::Float16}; break;
    case VK_FORMAT_R32_SFLOAT: shape = {desc.width, desc.height, 1, MipTexel::Float32}; break;
    case VK_FORMAT_R32G32B32A32_SFLOAT: shape.texel = MipTexel::Float32; break;
    default: throw Error("no CPU mip chain for texture format " + std::to_string(int(desc.format)));
    }
    if (shape.bytesPerTexel() != desc.bytesPerTexel)
        throw Error("texture format " + std::to_string(int(desc.format)) + " has " +
                    std::to_string(shape.bytesPerTexel()) + " bytes a texel, not " + std::to_string(desc.bytesPerTexel));
    return shape;
}

// The staging buffer the chain is built in. The builder reads each level back to filter the next, so it wants
// host-cached memory (lavapipe's only kind); where a device has none, the chain is built in ordinary memory and
// copied, rather than read back from write-combined memory.
Buffer stagingForChain(const Context& context, std::span<const std::byte> level0, const MipChainShape& shape,
                       const MipChainLayout& layout, MipRule rule) {
    constexpr VkMemoryPropertyFlags kHost = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    VkPhysicalDeviceMemoryProperties memory{};
    vkGetPhysicalDeviceMemoryProperties(context.physicalDevice(), &memory);
    bool cached = false;
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
        cached = cached || (memory.memoryTypes[i].propertyFlags & (kHost | VK_MEMORY_PROPERTY_HOST_CACHED_BIT)) ==
                               (kHost | VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
    Buffer staging(context, layout.bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                   cached ? kHost | VK_MEMORY_PROPERTY_HOST_CACHED_BIT : kHost);
    std::vector<std::byte> scratch(cached ? 0 : layout.bytes);
    std::span<std::byte> chain = cached ? std::span(static_cast<std::byte*>(staging.map()), layout.bytes)
                                        : std::span(scratch);
    std::memcpy(chain.data(), level0.data(), level0.size());
    if (layout.levels.size() > 1) buildMipChain(chain, shape, layout, rule);
    if (!cached) std::memcpy(staging.map(), scratch.data(), layout.bytes);
    return staging;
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

} // namespace

VkFormat heightTextureFormat(const Context& context) {
    return supports(context, VK_FORMAT_R32_SFLOAT, VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT)
               ? VK_FORMAT_R32_SFLOAT
               : VK_FORMAT_R16_SFLOAT;
}

void UploadBatch::makeRoom(std::size_t bytes) {
    if (!steps_.empty() && pendingBytes_ + bytes > budget_) submitAndWait();
}

void UploadBatch::add(Buffer staging, std::function<void(VkCommandBuffer)> record) {
    pendingBytes_ += std::size_t(staging.size());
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
    pendingBytes_ = 0;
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
    MipChainShape shape = desc.mipmaps ? mipShape(desc) : MipChainShape{desc.width, desc.height, 1, MipTexel::Unorm8};
    if (!desc.mipmaps) shape.channels = int(desc.bytesPerTexel); // one level of bytes as they are
    std::size_t texelAlignment = std::bit_ceil(std::max<std::size_t>(desc.bytesPerTexel, 4));
    std::size_t alignment = std::max<std::size_t>(
        {16, texelAlignment, std::bit_ceil(std::size_t(context.properties().limits.optimalBufferCopyOffsetAlignment))});
    MipChainLayout layout = mipChainLayout(shape, alignment);
    if (!desc.mipmaps) {
        layout.levels.resize(1);
        layout.bytes = layout.levels[0].bytes;
    }
    auto levels = uint32_t(layout.levels.size());
    image_ = Image(context, {desc.width, desc.height, levels, desc.format,
                             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT, // the source of readLevel
                             VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT});
    batch.makeRoom(layout.bytes);
    Buffer staging = stagingForChain(
        context, std::span(static_cast<const std::byte*>(texels), layout.levels[0].bytes), shape, layout, desc.mipRule);
    std::vector<VkBufferImageCopy> regions;
    for (uint32_t level = 0; level < levels; ++level) {
        VkBufferImageCopy& region = regions.emplace_back();
        region.bufferOffset = layout.levels[level].offset;
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
        region.imageExtent = {layout.levels[level].width, layout.levels[level].height, 1};
    }
    VkBuffer source = staging.get();
    VkImage image = image_.get();
    batch.add(std::move(staging), [source, image, regions](VkCommandBuffer cmd) {
        imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_PIPELINE_STAGE_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
                      VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL});
        vkCmdCopyBufferToImage(cmd, source, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, uint32_t(regions.size()),
                               regions.data());
        // Sampled by the raster modes' fragment shaders and the ray tracers' compute shaders.
        imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
    });
    sampler_ = createSampler(context, desc, levels);
}

std::vector<std::byte> Texture::readLevel(const Context& context, uint32_t level) const {
    if (level >= mipLevels()) throw Error("texture has no mip level " + std::to_string(level));
    uint32_t width = std::max(1u, desc_.width >> level), height = std::max(1u, desc_.height >> level);
    std::size_t bytes = std::size_t(width) * height * desc_.bytesPerTexel;
    Buffer readback(context, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                    VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    VkImage image = image_.get();
    context.submitAndWait([&](VkCommandBuffer cmd) {
        imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
                      VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                      VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL},
                     level, 1);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
        region.imageExtent = {width, height, 1};
        vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.get(), 1, &region);
        imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                     {VK_PIPELINE_STAGE_2_COPY_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE,
                      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
                     level, 1);
        bufferToHostBarrier(cmd, readback.get());
    });
    std::vector<std::byte> out(bytes);
    std::memcpy(out.data(), readback.map(), bytes);
    return out;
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
