// Bilinear sampling of a texture's level 0 on the CPU, as a Vulkan sampler with VK_FILTER_LINEAR reads it:
// texel centres at (i + 0.5) / size, repeat or clamp-to-edge addressing, _SRGB texels decoded to linear
// before they are filtered. The CPU ray tracer reads materials through it.
#pragma once

#include <glm/glm.hpp>

#include "core/image.h"

namespace wrinkle {

// `image`: RGBA8. srgb: the colour channels are sRGB-encoded (base colour), alpha and data stay as stored.
glm::vec4 sampleBilinear(const Image8& image, glm::vec2 uv, bool clampToEdge, bool srgb);

} // namespace wrinkle
