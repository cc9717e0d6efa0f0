// Sampled 2D textures: every mip level built on the CPU (core/mip_chain, a rule per texture) into one staging
// buffer and uploaded by one copy; trilinear + anisotropic sampler. On lavapipe the GPU blit chain this replaced
// cost ~240 ms of a 2048² model's upload, the CPU chain a few ms per texture (README "Performance").
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/mip_chain.h"
#include "gpu/context.h"
#include "gpu/resources.h"

namespace wrinkle::gpu {

struct TextureDesc {
    uint32_t width = 1;
    uint32_t height = 1;
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM; // _SRGB for colour, _UNORM / float for data (normals, heights)
    std::size_t bytesPerTexel = 4;
    bool mipmaps = true;
    VkSamplerAddressMode addressMode = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    bool linearFilter = true;
    // What the texels are, so how the mips average them: Colour for _SRGB colour, NormalKeepLength for a normal
    // map, Linear for other data. Ignored without mipmaps.
    MipRule mipRule = MipRule::Linear;
};

// Uploads recorded into one command buffer and submitted together: a model with several textures costs
// one submit and one wait, before any frame is recorded, never one blocking submit per texture mid-frame.
// Staging memory is bounded: a texture whose staging would take the batch past `stagingBudget` bytes first
// submits what is pending, so a model of big textures holds one or two staging chains at a time, not all
// (NormalTangentTest's three 2048² chains are 64 MiB together).
class UploadBatch {
  public:
    explicit UploadBatch(const Context& context, std::size_t stagingBudget = std::size_t(32) << 20)
        : context_(context), budget_(stagingBudget) {}
    // Called before `bytes` of staging are allocated: submits and waits for what is pending when those bytes
    // would take it past the budget (never when nothing is pending).
    void makeRoom(std::size_t bytes);
    // `staging` stays alive until the batch has been submitted and waited for.
    void add(Buffer staging, std::function<void(VkCommandBuffer)> record);
    bool empty() const { return steps_.empty(); }
    // One submit of everything added, then a wait; the batch is empty afterwards.
    void submitAndWait();

  private:
    const Context& context_;
    std::size_t budget_;
    std::size_t pendingBytes_ = 0;
    std::vector<Buffer> staging_;
    std::vector<std::function<void(VkCommandBuffer)>> steps_;
};

class Texture {
  public:
    Texture() = default;
    // `texels`: width * height * bytesPerTexel bytes, top row first. The upload (and mip chain) is recorded
    // into `batch`: the texture may be sampled once the batch was submitted.
    Texture(const Context& context, const TextureDesc& desc, const void* texels, UploadBatch& batch);
    // The same, uploaded at once (one submit and wait of its own).
    Texture(const Context& context, const TextureDesc& desc, const void* texels);

    VkImageView view() const { return image_.view(); }
    VkSampler sampler() const { return sampler_; }
    uint32_t mipLevels() const { return image_.desc().mipLevels; }
    const TextureDesc& desc() const { return desc_; }
    // A debug path for tests: the texels of mip `level` as the device holds them (one submit and wait).
    std::vector<std::byte> readLevel(const Context& context, uint32_t level) const;

  private:
    TextureDesc desc_;
    Image image_;
    Handle<VkSampler> sampler_;
};

// Trilinear filtering without anisotropy, any number of mip levels: what the ray tracers' compute shaders
// sample with (explicit gradients). llvmpipe's anisotropic path takes the footprint from neighbouring
// invocations, which in a compute shader are other pixels' rays (measured: an edge pixel read the 1x1 mip).
Handle<VkSampler> createTrilinearSampler(const Context& context, VkSamplerAddressMode addressMode);

// The float format heights are sampled from on this device: R32_SFLOAT when it can be filtered, else
// R16_SFLOAT (its linear filtering is required by the Vulkan spec).
VkFormat heightTextureFormat(const Context& context);

} // namespace wrinkle::gpu
