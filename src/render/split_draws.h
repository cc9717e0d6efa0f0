// The A/B split's draws (issue 18): the scene recorded twice into one target, each clipped to its side of a
// divider column, with the same camera and the full target's projection — so each side is, pixel for pixel,
// the column crop of a whole render with its settings.
#pragma once

#include <vulkan/vulkan.h>

#include "render/renderer.h"

namespace wrinkle::render {

struct SplitDraw {
    const DrawSettings* left;
    const DrawSettings* right;
    uint32_t divider; // the first column of the right side, 0..extent.width
};

// Between beginRendering and endRendering of a target of `extent`; both settings must be prepared. The
// scissor is the full target again afterwards.
void recordSplitDraws(Renderer& renderer, VkCommandBuffer cmd, VkFormat colorFormat, VkSampleCountFlagBits samples,
                      VkExtent2D extent, const Scene& scene, const SplitDraw& split, uint32_t frameSlot);

// A vertical line `width` pixels wide centred on `column`, cleared into the colour attachment of the
// rendering open on `cmd` (the overlay pass: not in screenshots unless asked).
void recordDivider(VkCommandBuffer cmd, VkExtent2D extent, uint32_t column, uint32_t width, const float color[4]);

} // namespace wrinkle::render
