// KHR_lights_punctual (glTF 2.0 extension): point, spot and directional lights in the spec's units (point and
// spot: candela; directional: lux), the spec's recommended range attenuation and spot cone falloff, and the
// lecture's CLI light (radiance = colour x intensity, no fall-off). The CPU half of shaders/lib/lights.glsl.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "core/brdf.h"

namespace wrinkle {

enum class LightType {
    Point = 0,       // glTF point light: candela, attenuated by 1/d^2 and the range window
    Spot = 1,        // glTF spot light: a point light times the cone falloff
    Directional = 2, // glTF directional light: lux, no attenuation
    Lecture = 3,     // the CLI light (slides "Simple model"): radiance = colour x intensity wherever it falls
};

inline constexpr int kMaxLights = 8; // shaders/lib/uniforms.h WRINKLE_MAX_LIGHTS

struct PunctualLight {
    LightType type = LightType::Lecture;
    glm::vec3 position{3.0f, 4.0f, 5.0f}; // world space (point, spot, lecture)
    glm::vec3 direction{0.0f, 0.0f, -1.0f}; // world space, unit: where the light travels (spot, directional)
    glm::vec3 color{1.0f};                // linear
    float intensity = 3.0f;               // candela (point, spot), lux (directional), radiance (lecture)
    float range = 0.0f;                   // world units; 0: infinite (the spec's "undefined")
    float innerConeAngle = 0.0f;          // radians (spot), 0 <= inner < outer <= pi/2
    float outerConeAngle = 0.7853981634f; // pi/4, the spec's default
};

// The spec's recommended range window times the inverse square law:
// clamp(1 - (d / range)^4, 0, 1) / d^2, or 1 / d^2 when range is 0.
float rangeAttenuation(float distance, float range);

// The spec's spot falloff: scale = 1 / max(0.001, cos(inner) - cos(outer)), offset = -cos(outer) * scale,
// t = clamp(cos(angle) * scale + offset, 0, 1), returned t^2. `cosAngle` is dot(spot direction, -L).
float spotAttenuation(float cosAngle, float innerConeAngle, float outerConeAngle);
// The two constants the shaders get per spot light (x: scale, y: offset).
glm::vec2 spotScaleOffset(float innerConeAngle, float outerConeAngle);

// What one light delivers to the point p (both in world space): the unit vector toward the light and the
// radiance arriving (colour x intensity x attenuation).
struct LightAtPoint {
    glm::vec3 toLight{0.0f, 0.0f, 1.0f};
    glm::vec3 radiance{0.0f};
};
LightAtPoint lightAt(const PunctualLight& light, glm::vec3 p);

// Sum over `lights` of the BRDF (n, v unit vectors at world point p), plus ambient x albedo once.
glm::vec3 shadeLights(Brdf brdf, const Material& m, const std::vector<PunctualLight>& lights, glm::vec3 ambient,
                      glm::vec3 p, glm::vec3 n, glm::vec3 v);

} // namespace wrinkle
