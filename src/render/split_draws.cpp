#include "render/split_draws.h"

#include <algorithm>
#include <cstring>

namespace wrinkle::render {

namespace {
void setScissorColumns(VkCommandBuffer cmd, VkExtent2D extent, uint32_t begin, uint32_t end) {
    VkRect2D scissor{{int32_t(begin), 0}, {end - begin, extent.height}};
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}
} // namespace

void recordSplitDraws(Renderer& renderer, VkCommandBuffer cmd, VkFormat colorFormat, VkSampleCountFlagBits samples,
                      VkExtent2D extent, const Scene& scene, const SplitDraw& split, uint32_t frameSlot) {
    float aspect = float(extent.width) / float(std::max(1u, extent.height));
    uint32_t divider = std::min(split.divider, extent.width);
    // Both sides write the same per-object uniforms (camera and light do not depend on the settings), so
    // the second recording of the slot leaves what the first wrote.
    if (divider > 0) {
        setScissorColumns(cmd, extent, 0, divider);
        renderer.recordDraws(cmd, colorFormat, samples, aspect, scene, *split.left, frameSlot);
    }
    if (divider < extent.width) {
        setScissorColumns(cmd, extent, divider, extent.width);
        renderer.recordDraws(cmd, colorFormat, samples, aspect, scene, *split.right, frameSlot);
    }
    setScissorColumns(cmd, extent, 0, extent.width);
}

void recordDivider(VkCommandBuffer cmd, VkExtent2D extent, uint32_t column, uint32_t width, const float color[4]) {
    uint32_t begin = column > width / 2 ? column - width / 2 : 0;
    uint32_t end = std::min(extent.width, begin + width);
    if (end <= begin || extent.height == 0) return;
    VkClearAttachment clear{};
    clear.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
    clear.colorAttachment = 0;
    std::memcpy(clear.clearValue.color.float32, color, 4 * sizeof(float));
    VkClearRect rect{{{int32_t(begin), 0}, {end - begin, extent.height}}, 0, 1};
    vkCmdClearAttachments(cmd, 1, &clear, 1, &rect);
}

} // namespace wrinkle::render
