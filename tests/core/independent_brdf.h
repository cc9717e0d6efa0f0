// A second implementation of the two BRDFs of slide "Illumination models", written apart from
// src/core/brdf.cpp (and shaders/lib/brdf.glsl, its term-for-term twin) so that the oracle tests check the
// physics and not only the port: double precision, angles instead of dot products where the literature
// states the terms with angles. GGX D in the form of Walter et al. 2007 (eq. 33),
// D = a^2 / (pi cos^4(theta_h) (a^2 + tan^2(theta_h))^2), a = roughness^2; Smith-Schlick G as
// 1 / (1 - k + k / cos(theta)) per direction with k = (roughness + 1)^2 / 8 (Karis 2013, direct light);
// Schlick F with (1 - cos)^5 as repeated products; energy-normalised Blinn-Phong (n + 8) / (8 pi).
#pragma once

#include "core/brdf.h"

#include <cmath>
#include <glm/glm.hpp>

namespace wrinkle::test {

struct IndependentShading {
    glm::dvec3 colour{0.0};
    double d = 0.0, g = 0.0;      // Cook-Torrance terms (0 for Blinn-Phong)
    glm::dvec3 f{0.0};
};

inline double angleOf(glm::dvec3 a, glm::dvec3 b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

inline double fifthPower(double x) {
    double x2 = x * x;
    return x2 * x2 * x;
}

// Every vector need not be unit length; L and V on the same side as N, not opposite each other.
inline IndependentShading shadeIndependently(Brdf brdf, const Material& m, const LightSample& light,
                                             glm::dvec3 n, glm::dvec3 l, glm::dvec3 v) {
    n = glm::normalize(n), l = glm::normalize(l), v = glm::normalize(v);
    const double pi = 3.14159265358979323846;
    const glm::dvec3 albedo(m.baseColor), radiance(light.radiance), ambient(light.ambient);
    const glm::dvec3 h = glm::normalize(l + v);
    const double thetaL = angleOf(n, l), thetaV = angleOf(n, v), thetaH = angleOf(n, h);
    const double halfAngle = angleOf(v, h); // half the angle between L and V
    IndependentShading out;
    if (thetaL >= pi / 2) {
        out.colour = ambient * albedo;
        return out;
    }
    if (brdf == Brdf::BlinnPhong) {
        double lobe = double(m.specular) * (double(m.shininess) + 8.0) / (8.0 * pi) *
                      std::pow(std::cos(thetaH), double(m.shininess));
        out.colour = ambient * albedo + radiance * std::cos(thetaL) * (albedo / pi + glm::dvec3(lobe));
        return out;
    }
    const double a = double(m.roughness) * double(m.roughness), a2 = a * a;
    const double cosH = std::cos(thetaH), tanH = std::tan(thetaH);
    out.d = a2 / (pi * cosH * cosH * cosH * cosH * (a2 + tanH * tanH) * (a2 + tanH * tanH));
    const double k = (double(m.roughness) + 1.0) * (double(m.roughness) + 1.0) / 8.0;
    auto g1 = [k](double theta) { return 1.0 / (1.0 - k + k / std::cos(theta)); };
    out.g = g1(thetaL) * g1(thetaV);
    const double metallic = double(m.metallic);
    const glm::dvec3 f0 = (1.0 - metallic) * glm::dvec3(0.04) + metallic * albedo;
    out.f = f0 + (glm::dvec3(1.0) - f0) * fifthPower(1.0 - std::cos(halfAngle));
    const glm::dvec3 specular = out.d * out.g * out.f / (4.0 * std::cos(thetaL) * std::cos(thetaV));
    const glm::dvec3 diffuse = (glm::dvec3(1.0) - out.f) * (1.0 - metallic) * albedo / pi;
    out.colour = ambient * albedo + radiance * std::cos(thetaL) * (diffuse + specular);
    return out;
}

} // namespace wrinkle::test
