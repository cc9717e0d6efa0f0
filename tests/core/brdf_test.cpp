// Slide "Illumination models": closed-form values of both BRDFs, their symmetries, and the sRGB curve.
#include "core/brdf.h"
#include "core/srgb.h"
#include "core_test_util.h"

#include <cmath>
#include <gtest/gtest.h>

namespace wrinkle {
namespace {

using test::near;

const glm::vec3 kUp{0, 0, 1};
const Material kMaterial{{0.6f, 0.3f, 0.1f}, 0.0f, 0.5f, 0.5f, 32.0f};
const LightSample kLight{{2.0f, 1.5f, 1.0f}, {0.05f, 0.04f, 0.03f}};

TEST(Brdf, BlinnPhongHeadOnIsItsClosedForm) {
    glm::vec3 expected = kLight.ambient * kMaterial.baseColor +
                         kLight.radiance * (kMaterial.baseColor / kShadingPi +
                                            kMaterial.specular * (32.0f + 8.0f) / (8.0f * kShadingPi));
    glm::vec3 got = shadeBlinnPhong(kMaterial, kLight, kUp, kUp, kUp);
    EXPECT_TRUE(near(got, expected, 1e-6f));
    // Must-fail twin: the unnormalised lobe (no (n+8)/(8 pi)) is far off.
    glm::vec3 unnormalised = kLight.ambient * kMaterial.baseColor +
                             kLight.radiance * (kMaterial.baseColor / kShadingPi + kMaterial.specular);
    EXPECT_FALSE(near(got, unnormalised, 0.1f));
}

TEST(Brdf, CookTorranceHeadOnIsItsClosedForm) {
    // N = L = V = H: D = 1 / (pi a^2), G = 1, F = F0, spec = D F0 / 4, kd = 1 - F0.
    float a = kMaterial.roughness * kMaterial.roughness;
    float spec = kDielectricF0 / (kShadingPi * a * a * 4.0f);
    glm::vec3 expected = kLight.ambient * kMaterial.baseColor +
                         kLight.radiance * ((1.0f - kDielectricF0) * kMaterial.baseColor / kShadingPi + spec);
    glm::vec3 got = shadeCookTorrance(kMaterial, kLight, kUp, kUp, kUp);
    EXPECT_TRUE(near(got, expected, 1e-5f));
    EXPECT_EQ(shade(Brdf::CookTorrance, kMaterial, kLight, kUp, kUp, kUp), got);
    // Must-fail twin: D with a instead of a^2 (roughness used unsquared) is detected.
    float wrongSpec = kDielectricF0 / (kShadingPi * a * 4.0f);
    glm::vec3 wrong =
        kLight.ambient * kMaterial.baseColor +
        kLight.radiance * ((1.0f - kDielectricF0) * kMaterial.baseColor / kShadingPi + wrongSpec);
    EXPECT_FALSE(near(got, wrong, 1e-2f));
}

TEST(Brdf, MetalHasNoDiffuseAndReflectsItsBaseColour) {
    Material metal = kMaterial;
    metal.metallic = 1.0f;
    float a = metal.roughness * metal.roughness;
    glm::vec3 expected =
        kLight.ambient * metal.baseColor + kLight.radiance * metal.baseColor / (kShadingPi * a * a * 4.0f);
    EXPECT_TRUE(near(shadeCookTorrance(metal, kLight, kUp, kUp, kUp), expected, 1e-5f));
}

TEST(Brdf, LightBehindTheSurfaceOrOppositeTheEyeLeavesOnlyAmbient) {
    glm::vec3 ambient = kLight.ambient * kMaterial.baseColor;
    glm::vec3 below = glm::normalize(glm::vec3(0.3f, 0, -1)), v = glm::normalize(glm::vec3(0, 0.5f, 1));
    for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
        EXPECT_TRUE(near(shade(brdf, kMaterial, kLight, kUp, below, v), ambient, 1e-7f));
        EXPECT_TRUE(near(shade(brdf, kMaterial, kLight, kUp, -v, v), ambient, 0.0f)); // L = -V: H undefined
    }
}

TEST(Brdf, BothAreReciprocal) {
    // (colour - ambient) / (radiance N.L) is the BRDF f(L, V); swapping L and V must not change it.
    glm::vec3 l = glm::normalize(glm::vec3(0.4f, -0.2f, 1)), v = glm::normalize(glm::vec3(-0.7f, 0.3f, 0.6f));
    glm::vec3 ambient = kLight.ambient * kMaterial.baseColor;
    for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
        glm::vec3 f1 = (shade(brdf, kMaterial, kLight, kUp, l, v) - ambient) / (kLight.radiance * l.z);
        glm::vec3 f2 = (shade(brdf, kMaterial, kLight, kUp, v, l) - ambient) / (kLight.radiance * v.z);
        EXPECT_TRUE(near(f1, f2, 1e-5f));
    }
}

// The integral over the hemisphere of D(h) (N.H)^cosinePower d omega, midpoint rule in theta.
double ggxIntegral(float roughness, int cosinePower) {
    const int steps = 20000;
    double sum = 0.0;
    for (int i = 0; i < steps; ++i) {
        double theta = (i + 0.5) / steps * (WRINKLE_PI / 2.0);
        double c = std::cos(theta);
        sum += double(ggxDistribution(float(c), roughness)) * std::pow(c, cosinePower) * std::sin(theta);
    }
    return sum * (WRINKLE_PI / 2.0) / steps * 2.0 * WRINKLE_PI;
}

TEST(Brdf, GgxDistributionIsNormalised) {
    for (float r : {0.3f, 0.5f, 0.9f})
        EXPECT_NEAR(ggxIntegral(r, 1), 1.0, 2e-3) << r;
    EXPECT_GT(ggxIntegral(0.5f, 0), 1.1); // twin: without the projection N.H the lobe is not normalised
}

TEST(Brdf, GeometryAndFresnelTermsHaveTheirLimits) {
    EXPECT_FLOAT_EQ(smithSchlickG1(1.0f, 0.5f), 1.0f);
    EXPECT_FLOAT_EQ(smithSchlickG1(0.0f, 0.5f), 0.0f);
    EXPECT_TRUE(near(schlickFresnel(glm::vec3(0.04f), 1.0f), glm::vec3(0.04f), 1e-7f));
    EXPECT_TRUE(near(schlickFresnel(glm::vec3(0.04f), 0.0f), glm::vec3(1.0f), 1e-7f));
}

TEST(Srgb, EncodeAndDecodeFollowTheExactPiecewiseCurve) {
    EXPECT_EQ(srgbEncode(0.0f), 0.0f);
    EXPECT_NEAR(srgbEncode(1.0f), 1.0f, 1e-6f);
    EXPECT_NEAR(srgbEncode(0.5f), 0.735357f, 1e-5f);
    EXPECT_NEAR(srgbEncode(0.001f), 0.01292f, 1e-6f);     // the linear toe
    EXPECT_NEAR(srgbEncode(0.0031308f), 0.04045f, 1e-5f); // the two pieces meet here
    EXPECT_NEAR(srgbEncode(0.0031309f), 0.04045f, 1e-5f);
    for (int i = 0; i <= 100; ++i) {
        float x = float(i) / 100.0f;
        EXPECT_NEAR(srgbDecode(srgbEncode(x)), x, 2e-6f);
    }
    EXPECT_TRUE(near(srgbEncode(glm::vec3(0.5f, 0.0f, 2.0f)), glm::vec3(0.735357f, 0.0f, 1.0f), 1e-5f));
    // Must-fail twin: the gamma 2.2 shortcut misses the toe by a factor of three.
    EXPECT_GT(std::abs(std::pow(0.001f, 1.0f / 2.2f) - srgbEncode(0.001f)), 0.02f);
}

TEST(Srgb, EightBitConversionRoundsToNearest) {
    EXPECT_EQ(toUnorm8(0.5f), 128);   // 127.5 rounds up
    EXPECT_EQ(toUnorm8(0.498f), 127); // 126.99
    EXPECT_EQ(toUnorm8(1.0f), 255);
    EXPECT_EQ(toUnorm8(1.7f), 255);
    EXPECT_EQ(toUnorm8(-0.2f), 0);
    EXPECT_EQ(toUnorm8(NAN), 0);
    EXPECT_EQ(toUnorm8(srgbEncode(0.5f)), 188);
    EXPECT_NE(toUnorm8(0.5f), std::uint8_t(0.5f * 255.0f)); // twin: truncation gives 127
}

TEST(Srgb, ImageEncodingLeavesAlphaLinear) {
    ImageF linear(1, 1, 4);
    linear.pixels = {0.5f, 0.0f, 1.0f, 0.5f};
    Image8 encoded = encodeSrgb8(linear);
    EXPECT_EQ(encoded.pixels, (std::vector<std::uint8_t>{188, 0, 255, 128}));
}

} // namespace
} // namespace wrinkle
