#include "core/specular_aa.h"

#include <algorithm>
#include <cmath>

namespace wrinkle {

float toksvigSpread(float averagedNormalLength) {
    float length = std::clamp(averagedNormalLength, 1e-4f, 1.0f);
    return 2.0f * (1.0f - length) / length;
}

float kaplanyanSpread(float summedSquaredDerivatives) {
    constexpr float kSigma2 = 0.15915494f, kKappa = 0.18f;
    return std::min(2.0f * kSigma2 * summedSquaredDerivatives, kKappa);
}

float widenedShininess(float shininess, float spread) { return shininess / (1.0f + 0.5f * shininess * spread); }

float widenedRoughness(float roughness, float spread) {
    float a2 = roughness * roughness * roughness * roughness;
    return std::sqrt(std::sqrt(std::min(a2 + spread, 1.0f)));
}

} // namespace wrinkle
