// Height patterns wrinkle makes itself, each with its exact gradient, so that every normal map baked from
// them has an analytic reference (slides "Bump Mapping" and "Normal Mapping").
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/image.h"

namespace wrinkle {

enum class Pattern {
    Rivets, // hemispherical bumps on a grid (asymmetric light response: catches a flipped green channel)
    Bricks, // bevelled bricks in running bond
    Sine,   // smooth sum of sines: differentiable everywhere, the exact-oracle pattern
    Noise,  // band-limited noise: 24 sines of random direction and phase, 5-10 cycles a repeat (specular AA)
};

std::vector<std::string> patternNames();
Pattern parsePattern(const std::string& name); // throws wrinkle::Error listing the names
std::string toString(Pattern pattern);

// Height in [0, 1] at uv (glTF/Vulkan uv: v grows downward), repeating with period 1 in u and v.
float patternHeight(Pattern pattern, glm::vec2 uv);
// (dh/du, dh/dv), exact where the pattern is differentiable.
glm::vec2 patternGradient(Pattern pattern, glm::vec2 uv);

// The tangent-space normal the converter's convention gives for a height map of `size` texels a side
// sampled from the pattern: normalize(-s dh/dx, -s dh/dy, 1), x per texel to the right, y per texel up
// (strength s = height of white above black in texels, as in height_to_normal.h).
glm::vec3 patternNormal(Pattern pattern, glm::vec2 uv, int size, float strength);

// Texel-centre samples: a 1-channel height map, an 8-bit RGBA normal map encoded round((n+1)*127.5), and
// an sRGB-encoded 8-bit RGBA albedo.
ImageF makePatternHeight(Pattern pattern, int size);
Image8 makePatternNormalMap(Pattern pattern, int size, float strength);
Image8 makePatternAlbedo(Pattern pattern, int size);

} // namespace wrinkle
