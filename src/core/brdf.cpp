// Slide "Illumination models": Blinn-Phong and Cook-Torrance, the same formulas as shaders/lib/brdf.glsl.
#include "core/brdf.h"

#include <cmath>

namespace wrinkle {
namespace {

// L = -V makes normalize(L + V) NaN; then N.L or N.V is 0 and the direct term is 0 * NaN. The formulas
// give exactly the ambient term in the limit, so say that instead of propagating NaN.
bool halfVectorUndefined(glm::vec3 l, glm::vec3 v) {
    return !(glm::dot(l + v, l + v) > 0.0f);
}

} // namespace

float ggxDistribution(float nDotH, float roughness) {
    float a = roughness * roughness;
    float a2 = a * a;
    float d = nDotH * nDotH * (a2 - 1.0f) + 1.0f;
    return a2 / (kShadingPi * d * d);
}

float smithSchlickG1(float nDotX, float roughness) {
    float k = (roughness + 1.0f) * (roughness + 1.0f) / 8.0f;
    return nDotX / (nDotX * (1.0f - k) + k);
}

glm::vec3 schlickFresnel(glm::vec3 f0, float vDotH) {
    return f0 + (1.0f - f0) * std::pow(1.0f - vDotH, 5.0f);
}

glm::vec3 shadeBlinnPhong(const Material& m, const LightSample& light, glm::vec3 n, glm::vec3 l,
                          glm::vec3 v) {
    glm::vec3 ambient = light.ambient * m.baseColor;
    if (halfVectorUndefined(l, v)) return ambient;
    float nDotL = glm::max(glm::dot(n, l), 0.0f);
    glm::vec3 h = glm::normalize(l + v);
    float nDotH = glm::max(glm::dot(n, h), 0.0f);
    float normalisation = (m.shininess + 8.0f) / (8.0f * kShadingPi);
    glm::vec3 diffuse = m.baseColor / kShadingPi;
    float spec = m.specular * normalisation * std::pow(nDotH, m.shininess);
    return ambient + light.radiance * nDotL * (diffuse + glm::vec3(spec));
}

glm::vec3 shadeCookTorrance(const Material& m, const LightSample& light, glm::vec3 n, glm::vec3 l,
                            glm::vec3 v) {
    glm::vec3 ambient = light.ambient * m.baseColor;
    if (halfVectorUndefined(l, v)) return ambient;
    float nDotL = glm::max(glm::dot(n, l), 0.0f);
    float nDotV = glm::max(glm::dot(n, v), 0.0f);
    glm::vec3 h = glm::normalize(l + v);
    float nDotH = glm::max(glm::dot(n, h), 0.0f);
    float vDotH = glm::max(glm::dot(v, h), 0.0f);

    float distribution = ggxDistribution(nDotH, m.roughness);
    float geometry = smithSchlickG1(nDotL, m.roughness) * smithSchlickG1(nDotV, m.roughness);
    glm::vec3 fresnel = schlickFresnel(glm::mix(glm::vec3(kDielectricF0), m.baseColor, m.metallic), vDotH);

    glm::vec3 spec = distribution * geometry * fresnel / glm::max(4.0f * nDotL * nDotV, kCookTorranceEpsilon);
    glm::vec3 kd = (1.0f - fresnel) * (1.0f - m.metallic);
    return ambient + light.radiance * nDotL * (kd * m.baseColor / kShadingPi + spec);
}

glm::vec3 shade(Brdf brdf, const Material& m, const LightSample& light, glm::vec3 n, glm::vec3 l,
                glm::vec3 v) {
    return brdf == Brdf::CookTorrance ? shadeCookTorrance(m, light, n, l, v)
                                      : shadeBlinnPhong(m, light, n, l, v);
}

} // namespace wrinkle
