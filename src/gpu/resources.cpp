#include "gpu/resources.h"

#include <cstdint>
#include <cstring>

#include <sys/mman.h>

#include "gpu/check.h"

namespace wrinkle::gpu {

namespace {
// Large host-visible allocations (on lavapipe every one: textures, their staging buffers, readbacks) are advised
// to use transparent huge pages, which this machine kind gives only on request (THP "madvise"): a 2048² texture's
// 21 MiB then faults in about a dozen pages instead of 5,400, each fault costing a memcg charge and a zeroing.
// Mapping memory bound to an image is allowed; nothing is read or written through it here. madvise fails
// harmlessly (EINVAL) where the mapping is not ordinary anonymous memory, such as a GPU's BAR window.
void adviseHugePages(const Context& context, VkDeviceMemory memory, const VkMemoryAllocateInfo& info) {
#ifdef MADV_HUGEPAGE
    constexpr VkDeviceSize kHugePage = 2u << 20;
    if (info.allocationSize < 2 * kHugePage) return;
    VkPhysicalDeviceMemoryProperties properties{};
    vkGetPhysicalDeviceMemoryProperties(context.physicalDevice(), &properties);
    if (!(properties.memoryTypes[info.memoryTypeIndex].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)) return;
    void* mapped = nullptr;
    if (vkMapMemory(context.device(), memory, 0, VK_WHOLE_SIZE, 0, &mapped) != VK_SUCCESS) return;
    auto begin = (reinterpret_cast<std::uintptr_t>(mapped) + kHugePage - 1) & ~std::uintptr_t(kHugePage - 1);
    auto end = (reinterpret_cast<std::uintptr_t>(mapped) + info.allocationSize) & ~std::uintptr_t(kHugePage - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    vkUnmapMemory(context.device(), memory);
#else
    (void)context, (void)memory, (void)info;
#endif
}

Handle<VkDeviceMemory> allocate(const Context& context, const VkMemoryRequirements& requirements,
                                VkMemoryPropertyFlags properties) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = requirements.size;
    info.memoryTypeIndex = context.memoryType(requirements.memoryTypeBits, properties);
    VkDeviceMemory memory = VK_NULL_HANDLE;
    WRINKLE_VK(vkAllocateMemory(context.device(), &info, nullptr, &memory));
    adviseHugePages(context, memory, info);
    VkDevice device = context.device();
    return {memory, [device](VkDeviceMemory m) { vkFreeMemory(device, m, nullptr); }};
}
} // namespace

Buffer::Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags memory)
    : device_(context.device()), size_(size) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer buffer = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreateBuffer(device_, &info, nullptr, &buffer));
    VkDevice device = device_;
    buffer_ = Handle<VkBuffer>(buffer, [device](VkBuffer b) { vkDestroyBuffer(device, b, nullptr); });

    VkMemoryRequirements requirements{};
    vkGetBufferMemoryRequirements(device_, buffer, &requirements);
    memory_ = allocate(context, requirements, memory);
    WRINKLE_VK(vkBindBufferMemory(device_, buffer, memory_, 0));
    if (memory & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
        coherent_ = (memory & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
        WRINKLE_VK(vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
    }
}

void Buffer::flush() const {
    if (coherent_ || mapped_ == nullptr) return;
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE, nullptr, memory_, 0, VK_WHOLE_SIZE};
    WRINKLE_VK(vkFlushMappedMemoryRanges(device_, 1, &range));
}

void Buffer::invalidate() const {
    if (coherent_ || mapped_ == nullptr) return;
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE, nullptr, memory_, 0, VK_WHOLE_SIZE};
    WRINKLE_VK(vkInvalidateMappedMemoryRanges(device_, 1, &range));
}

Buffer makeHostBuffer(const Context& context, const void* bytes, std::size_t size, VkBufferUsageFlags usage) {
    Buffer buffer(context, VkDeviceSize(size == 0 ? 4 : size), usage,
                  VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (size != 0) std::memcpy(buffer.map(), bytes, size);
    return buffer;
}

Image::Image(const Context& context, const ImageDesc& desc) : desc_(desc) {
    VkDevice device = context.device();
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = desc.format;
    info.extent = {desc.width, desc.height, 1};
    info.mipLevels = desc.mipLevels;
    info.arrayLayers = 1;
    info.samples = desc.samples;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = desc.usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage image = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreateImage(device, &info, nullptr, &image));
    image_ = Handle<VkImage>(image, [device](VkImage i) { vkDestroyImage(device, i, nullptr); });

    VkMemoryRequirements requirements{};
    vkGetImageMemoryRequirements(device, image, &requirements);
    memory_ = allocate(context, requirements, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    WRINKLE_VK(vkBindImageMemory(device, image, memory_, 0));

    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = image;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = desc.format;
    viewInfo.subresourceRange = {desc.aspect, 0, desc.mipLevels, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    WRINKLE_VK(vkCreateImageView(device, &viewInfo, nullptr, &view));
    view_ = Handle<VkImageView>(view, [device](VkImageView v) { vkDestroyImageView(device, v, nullptr); });
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, const Transition& t,
                  uint32_t baseMip, uint32_t mipCount) {
    VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    barrier.srcStageMask = t.srcStage;
    barrier.srcAccessMask = t.srcAccess;
    barrier.dstStageMask = t.dstStage;
    barrier.dstAccessMask = t.dstAccess;
    barrier.oldLayout = t.oldLayout;
    barrier.newLayout = t.newLayout;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = image;
    barrier.subresourceRange = {aspect, baseMip, mipCount, 0, VK_REMAINING_ARRAY_LAYERS};
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = 1;
    dependency.pImageMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dependency);
}

void bufferToHostBarrier(VkCommandBuffer cmd, VkBuffer buffer) {
    VkBufferMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    toHost.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    toHost.buffer = buffer;
    toHost.size = VK_WHOLE_SIZE;
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.bufferMemoryBarrierCount = 1;
    dependency.pBufferMemoryBarriers = &toHost;
    vkCmdPipelineBarrier2(cmd, &dependency);
}

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    barrier.srcStageMask = srcStage;
    barrier.srcAccessMask = srcAccess;
    barrier.dstStageMask = dstStage;
    barrier.dstAccessMask = dstAccess;
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.memoryBarrierCount = 1;
    dependency.pMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dependency);
}

} // namespace wrinkle::gpu
