// Buffers and images with their own memory, as move-only owners; plus the barrier helper they need.
#pragma once

#include <cstddef>

#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace wrinkle::gpu {

class Buffer {
  public:
    Buffer() = default;
    // Host-visible buffers are mapped for their whole life (persistently): upload and readback use map().
    Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags memory);

    VkBuffer get() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    void* map() const { return mapped_; }
    // Makes host writes visible to the device / device writes visible to the host on non-coherent memory.
    void flush() const;
    void invalidate() const;

  private:
    VkDevice device_ = VK_NULL_HANDLE;
    Handle<VkDeviceMemory> memory_;
    Handle<VkBuffer> buffer_;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;
    bool coherent_ = true;
};

// A host-visible buffer filled with `bytes`: vertex and index data on a CPU device need no staging copy.
Buffer makeHostBuffer(const Context& context, const void* bytes, std::size_t size, VkBufferUsageFlags usage);

struct ImageDesc {
    uint32_t width = 1;
    uint32_t height = 1;
    uint32_t mipLevels = 1;
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    VkImageUsageFlags usage = 0;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
};

class Image {
  public:
    Image() = default;
    Image(const Context& context, const ImageDesc& desc);

    VkImage get() const { return image_; }
    VkImageView view() const { return view_; }
    const ImageDesc& desc() const { return desc_; }

  private:
    ImageDesc desc_;
    Handle<VkDeviceMemory> memory_;
    Handle<VkImage> image_;
    Handle<VkImageView> view_;
};

struct Transition {
    VkPipelineStageFlags2 srcStage, dstStage;
    VkAccessFlags2 srcAccess, dstAccess;
    VkImageLayout oldLayout, newLayout;
};

// One synchronization2 image barrier over all mips and layers of `aspect`.
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, const Transition& t,
                  uint32_t baseMip = 0, uint32_t mipCount = VK_REMAINING_MIP_LEVELS);

// Makes transfer writes into `buffer` visible to the host once the submission's fence has signalled: what
// every readback (render target, screenshot) needs before the CPU reads the mapped memory.
void bufferToHostBarrier(VkCommandBuffer cmd, VkBuffer buffer);
// A global memory dependency (synchronization2): writes at srcStage/srcAccess before reads at dstStage/dstAccess.
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

} // namespace wrinkle::gpu
