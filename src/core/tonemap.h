// Exposure and tone mapping of linear scene radiance into the displayable [0, 1] range, before the sRGB
// encode: Khronos PBR Neutral (Khronos 3D Commerce, 2024; glTF-Sample-Viewer's default) and ACES filmic in
// Stephen Hill's fit (RRT + ODT, the BakingLab matrices). The CPU half of shaders/lib/tonemap.glsl.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace wrinkle {

enum class Tonemap { None = 0, KhrPbrNeutral = 1, Aces = 2 };

std::string tonemapName(Tonemap tonemap);
Tonemap parseTonemap(const std::string& name); // throws wrinkle::Error listing the names
std::vector<std::string> tonemapNames();

// Khronos PBR Neutral: the identity below 0.76 (less a small dark offset), a smooth roll-off to 1 above it,
// and a desaturation toward white of what was compressed.
glm::vec3 toneMapKhrPbrNeutral(glm::vec3 color);
// ACES filmic (Hill's fit): sRGB -> ACES AP1 (RRT_SAT), RRT+ODT curve, back to sRGB (ODT_SAT), clamped.
glm::vec3 toneMapAces(glm::vec3 color);

// exposure: EV stops, colour x 2^EV, then the curve. None clamps nothing (the target does).
glm::vec3 toneMap(Tonemap tonemap, float exposureEv, glm::vec3 linear);

} // namespace wrinkle
