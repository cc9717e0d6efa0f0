// Slide "Illumination models" (local: Blinn-Phong, Cook-Torrance): the CPU reference of
// shaders/lib/brdf.glsl, term for term, with the constants of shaders/lib/shading_constants.h.
// All vectors unit length and in one space (model space in wrinkle); colours linear RGB.
#pragma once

#include "shading_constants.h"

#include <glm/glm.hpp>

namespace wrinkle {

inline constexpr float kShadingPi = float(WRINKLE_PI);
inline constexpr float kDielectricF0 = float(WRINKLE_DIELECTRIC_F0);
inline constexpr float kCookTorranceEpsilon = float(WRINKLE_CT_EPSILON);
inline constexpr glm::vec3 kBackgroundColor{float(WRINKLE_BACKGROUND_R), float(WRINKLE_BACKGROUND_G),
                                            float(WRINKLE_BACKGROUND_B)};

struct Material {
    glm::vec3 baseColor{0.8f}; // linear albedo
    float metallic = 0.0f;     // Cook-Torrance
    float roughness = 0.4f;    // Cook-Torrance
    float specular = 0.5f;     // Blinn-Phong specular weight
    float shininess = 64.0f;   // Blinn-Phong exponent
};

struct LightSample {
    glm::vec3 radiance{1.0f}; // light colour x intensity
    glm::vec3 ambient{0.0f};
};

enum class Brdf { BlinnPhong, CookTorrance };

// Energy-normalised Blinn-Phong: ambient*albedo + radiance*N.L*(albedo/pi + ks*(n+8)/(8pi)*(N.H)^n).
glm::vec3 shadeBlinnPhong(const Material& m, const LightSample& light, glm::vec3 n, glm::vec3 l, glm::vec3 v);

// The Cook-Torrance terms, exposed so that tests can check each one (GGX is normalised, and so on).
float ggxDistribution(float nDotH, float roughness); // D, with a = roughness^2
float smithSchlickG1(float nDotX, float roughness);  // k = (roughness + 1)^2 / 8
glm::vec3 schlickFresnel(glm::vec3 f0, float vDotH); // F0 + (1 - F0)(1 - V.H)^5

// Cook-Torrance: GGX D, Smith-Schlick G with k = (r+1)^2/8, Schlick F; diffuse weighted by (1-F)(1-metallic).
glm::vec3 shadeCookTorrance(const Material& m, const LightSample& light, glm::vec3 n, glm::vec3 l,
                            glm::vec3 v);

glm::vec3 shade(Brdf brdf, const Material& m, const LightSample& light, glm::vec3 n, glm::vec3 l,
                glm::vec3 v);

} // namespace wrinkle
