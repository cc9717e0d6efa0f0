// Offscreen colour + depth target for headless rendering, and its readback into a CPU image
// (the path of SaschaWillems' renderheadless: no surface, image -> transfer source -> host buffer).
#pragma once

#include <vulkan/vulkan.h>

#include "core/image.h"
#include "gpu/resources.h"

namespace wrinkle::gpu {

enum class ColorEncoding {
    Srgb8,      // R8G8B8A8_SRGB: the hardware encodes linear shading to sRGB on store (PNG output)
    LinearHalf, // R16G16B16A16_SFLOAT: linear light, for EXR and for measuring
};

VkFormat colorFormat(ColorEncoding encoding);
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

struct TargetDesc {
    uint32_t width = 256;
    uint32_t height = 256;
    ColorEncoding encoding = ColorEncoding::Srgb8;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

// Throws an Error naming the limit when the size is 0 or above what the device can render.
void checkTargetSize(const Context& context, uint32_t width, uint32_t height);

class RenderTarget {
  public:
    RenderTarget(const Context& context, const TargetDesc& desc);

    const TargetDesc& desc() const { return desc_; }
    VkFormat format() const { return colorFormat(desc_.encoding); }

    // Starts dynamic rendering into the target, cleared to `clear` (linear RGBA), viewport = whole target.
    void beginRendering(VkCommandBuffer cmd, const float clear[4]) const;
    void endRendering(VkCommandBuffer cmd) const;
    // Copies the (resolved) colour image into the host-visible readback buffer.
    void recordReadback(VkCommandBuffer cmd) const;

    // After the commands above completed: the pixels, top row first. Srgb8 gives sRGB-encoded bytes;
    // LinearHalf gives linear floats.
    Image8 readback8() const;
    ImageF readbackFloat() const;

  private:
    TargetDesc desc_;
    Image color_;   // multisampled when samples > 1
    Image resolve_; // single-sampled copy source when samples > 1
    Image depth_;
    Buffer readback_;
    const Image& single() const { return desc_.samples == VK_SAMPLE_COUNT_1_BIT ? color_ : resolve_; }
};

} // namespace wrinkle::gpu
