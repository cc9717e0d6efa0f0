// The sRGB transfer function (IEC 61966-2-1), exact piecewise curve: shading is linear, images are sRGB
// on output (DESIGN.md "Colour"), the same curve an _SRGB render target applies.
#pragma once

#include "core/image.h"

#include <cstdint>
#include <glm/glm.hpp>

namespace wrinkle {

float srgbEncode(float linear);  // linear [0,1] -> encoded [0,1]; clamps outside
float srgbDecode(float encoded); // encoded [0,1] -> linear [0,1]; clamps outside
glm::vec3 srgbEncode(glm::vec3 linear);
glm::vec3 srgbDecode(glm::vec3 encoded);

// [0,1] -> 0..255, round to nearest (0.5 -> 128), clamped; NaN -> 0.
std::uint8_t toUnorm8(float value);

// RGB(A) float linear -> 8-bit: RGB sRGB-encoded, alpha (channel 3) stored linearly, as an _SRGB target does.
Image8 encodeSrgb8(const ImageF& linear);

} // namespace wrinkle
