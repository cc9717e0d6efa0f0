// KHR_lights_punctual: the spec's attenuation formulas ("Range Property", "Inner and Outer Cone Angles").
#include "core/punctual_light.h"

#include <algorithm>
#include <cmath>

namespace wrinkle {

float rangeAttenuation(float distance, float range) {
    const float d2 = std::max(distance * distance, 1e-12f);
    if (range <= 0.0f) return 1.0f / d2;
    const float ratio = distance / range;
    return std::clamp(1.0f - ratio * ratio * ratio * ratio, 0.0f, 1.0f) / d2;
}

glm::vec2 spotScaleOffset(float innerConeAngle, float outerConeAngle) {
    const float scale = 1.0f / std::max(0.001f, std::cos(innerConeAngle) - std::cos(outerConeAngle));
    return {scale, -std::cos(outerConeAngle) * scale};
}

float spotAttenuation(float cosAngle, float innerConeAngle, float outerConeAngle) {
    const glm::vec2 so = spotScaleOffset(innerConeAngle, outerConeAngle);
    const float t = std::clamp(cosAngle * so.x + so.y, 0.0f, 1.0f);
    return t * t;
}

LightAtPoint lightAt(const PunctualLight& light, glm::vec3 p) {
    LightAtPoint out;
    const glm::vec3 energy = light.color * light.intensity;
    if (light.type == LightType::Directional) {
        out.toLight = -glm::normalize(light.direction);
        out.radiance = energy;
        return out;
    }
    const glm::vec3 toLight = light.position - p;
    const float distance = glm::length(toLight);
    out.toLight = toLight / std::max(distance, 1e-12f);
    if (light.type == LightType::Lecture) {
        out.radiance = energy;
        return out;
    }
    float attenuation = rangeAttenuation(distance, light.range);
    if (light.type == LightType::Spot)
        attenuation *= spotAttenuation(glm::dot(glm::normalize(light.direction), -out.toLight), light.innerConeAngle,
                                       light.outerConeAngle);
    out.radiance = energy * attenuation;
    return out;
}

glm::vec3 shadeLights(Brdf brdf, const Material& m, const std::vector<PunctualLight>& lights, glm::vec3 ambient,
                      glm::vec3 p, glm::vec3 n, glm::vec3 v) {
    glm::vec3 sum = ambient * m.baseColor;
    for (const PunctualLight& light : lights) {
        const LightAtPoint at = lightAt(light, p);
        sum += shade(brdf, m, {at.radiance, glm::vec3(0.0f)}, n, at.toLight, v);
    }
    return sum;
}

} // namespace wrinkle
