// Beyond the lecture: specular anti-aliasing (core/specular_aa.h, the formulas of shaders/lib/specular_aa.glsl)
// against values worked out another way: by hand, and by quadrature — normals whose slopes are Gaussian with
// variance sigma^2 per axis, their average's length and the average of the sharp lobe over them, which is what a
// pixel covering them shows at the highlight's peak.
#include "core/specular_aa.h"

#include <cmath>
#include <cstdio>
#include <functional>

#include <gtest/gtest.h>

namespace wrinkle {
namespace {

constexpr double kPi = 3.14159265358979323846;

// E[f(n)] over unit normals n = normalize(-p, -q, 1) with p, q ~ N(0, sigma^2): a 401² grid over +-6 sigma.
double overGaussianNormals(double sigma, const std::function<double(double nz)>& f) {
    const int steps = 400;
    const double h = 12.0 * sigma / steps;
    double sum = 0.0, weights = 0.0;
    for (int i = 0; i <= steps; ++i)
        for (int j = 0; j <= steps; ++j) {
            double p = -6.0 * sigma + i * h, q = -6.0 * sigma + j * h;
            double w = std::exp(-(p * p + q * q) / (2.0 * sigma * sigma));
            sum += w * f(1.0 / std::sqrt(1.0 + p * p + q * q));
            weights += w;
        }
    return sum / weights;
}

TEST(SpecularAa, HandWorkedValues) {
    // |n| = 0.9: sigma^2 = 0.1 / 0.9, spread 0.2222; Blinn-Phong 64 -> 64 / (1 + 64 x 0.1111) = 7.890, which is
    // Toksvig's ft s = 0.9 / (0.9 + 64 x 0.1) x 64; roughness 0.5: (0.0625 + 0.2222)^(1/4) = 0.7305.
    EXPECT_NEAR(toksvigSpread(0.9f), 0.22222f, 1e-5f);
    EXPECT_NEAR(widenedShininess(64.0f, toksvigSpread(0.9f)), 0.9f / (0.9f + 64.0f * 0.1f) * 64.0f, 1e-4f);
    EXPECT_NEAR(widenedShininess(64.0f, toksvigSpread(0.9f)), 7.8904f, 1e-3f);
    EXPECT_NEAR(widenedRoughness(0.5f, toksvigSpread(0.9f)), 0.7305f, 1e-4f);
    // No spread, no change; an 8-bit flat texel decodes a hair over 1 and adds nothing; alpha^2 stops at 1.
    EXPECT_EQ(toksvigSpread(1.0f), 0.0f);
    EXPECT_EQ(toksvigSpread(1.0001f), 0.0f);
    EXPECT_FLOAT_EQ(widenedRoughness(0.9f, 5.0f), 1.0f);
    // Kaplanyan: 2 / (2 pi) x 0.5 = 0.159, and the clamp at 0.18.
    EXPECT_NEAR(kaplanyanSpread(0.5f), 0.15915f, 1e-5f);
    EXPECT_FLOAT_EQ(kaplanyanSpread(4.0f), 0.18f);
}

TEST(SpecularAa, ToksvigsSpreadIsTheNormalsSlopeVariance) {
    for (double sigma : {0.03, 0.08, 0.15}) {
        double length = overGaussianNormals(sigma, [](double nz) { return nz; }); // x, y average to 0
        double estimate = toksvigSpread(float(length)) / 2.0; // the sigma^2 it stands for
        std::printf("sigma %.2f: |n| %.5f, Toksvig's sigma^2 %.6f against %.6f (ratio %.3f)\n", sigma, length, estimate,
                    sigma * sigma, estimate / (sigma * sigma));
        // Measured ratios 0.998 / 0.988 / 0.959 at sigma 0.03 / 0.08 / 0.15 (1 in the small-angle limit).
        EXPECT_NEAR(estimate / (sigma * sigma), 1.0, 0.06);
    }
}

TEST(SpecularAa, TheWidenedLobesPeakIsTheSharpLobeAveragedOverTheNormals) {
    const double sigma = 0.08;
    const double length = overGaussianNormals(sigma, [](double nz) { return nz; });
    const float spread = toksvigSpread(float(length));
    // Blinn-Phong, s = 192 (energy-normalised as brdf.glsl): the peak a pixel shows is the lobe at N.H = n_z
    // averaged over its normals, against the widened lobe's peak (s' + 8) / (8 pi).
    const double s = 192.0;
    double averaged = overGaussianNormals(sigma, [&](double nz) { return (s + 8.0) / (8.0 * kPi) * std::pow(nz, s); });
    double widened = (widenedShininess(float(s), spread) + 8.0) / (8.0 * kPi);
    // The unwidened lobe's peak for the twin: what no anti-aliasing draws.
    double sharp = (s + 8.0) / (8.0 * kPi);
    std::printf("Blinn-Phong peak: averaged %.4f, widened %.4f (%.3f), unwidened %.4f (%.3f)\n", averaged, widened,
                widened / averaged, sharp, sharp / averaged);
    // Measured: widened / averaged 1.052 (the +8 of the normalisation is not Gaussian). The twin, the unwidened
    // lobe (no anti-aliasing), 2.222: it breaks the same bound.
    EXPECT_NEAR(widened / averaged, 1.0, 0.08);
    EXPECT_GT(std::abs(sharp / averaged - 1.0), 0.08);
    // GGX, roughness 0.2 (alpha 0.04): D at N.H = n_z averaged against the widened D's peak 1 / (pi alpha'^2).
    auto ggx = [](double alpha2, double nz) {
        double d = nz * nz * (alpha2 - 1.0) + 1.0;
        return alpha2 / (kPi * d * d);
    };
    const double alpha2 = std::pow(0.2, 4.0);
    double averagedD = overGaussianNormals(sigma, [&](double nz) { return ggx(alpha2, nz); });
    double r = widenedRoughness(0.2f, spread);
    double widenedD = ggx(r * r * r * r, 1.0), sharpD = ggx(alpha2, 1.0);
    std::printf("GGX peak: averaged %.3f, widened %.3f (%.3f), unwidened %.3f (%.3f)\n", averagedD, widenedD,
                widenedD / averagedD, sharpD, sharpD / averagedD);
    // Measured: widened / averaged 1.162 (the alpha'^2 = alpha^2 + 2 sigma^2 rule adds variances, exact for
    // Beckmann's Gaussian slopes; GGX's slopes have a long tail, so averaging spreads its peak further than the
    // rule says). The twin, the unwidened peak, 10.34: it breaks the same bound.
    EXPECT_NEAR(widenedD / averagedD, 1.0, 0.2);
    EXPECT_GT(std::abs(sharpD / averagedD - 1.0), 0.2);
}

} // namespace
} // namespace wrinkle
