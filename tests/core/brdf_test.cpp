// Slide "Illumination models": closed-form values of both BRDFs, their symmetries, and the sRGB curve.
#include "core/brdf.h"
#include "core/srgb.h"
#include "core_test_util.h"

#include "independent_brdf.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>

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
    // Must-fail twin: the real code with exponent 64. Head-on (N.H)^n = 1, so only the normalisation
    // (n + 8) / (8 pi) depends on n: the closed form above tells the two exponents apart (an unnormalised
    // lobe would give both the same colour).
    Material shinier = kMaterial;
    shinier.shininess = 64.0f;
    EXPECT_FALSE(near(shadeBlinnPhong(shinier, kLight, kUp, kUp, kUp), expected, 0.1f));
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
    EXPECT_NE(shade(Brdf::BlinnPhong, kMaterial, kLight, kUp, kUp, kUp), got); // twin: the dispatch matters
    // Must-fail twin: the real code with the perceptual roughness taken for a (roughness' = sqrt(r) makes
    // the code's a = r: D = 1 / (pi a) head-on, the "roughness used unsquared" slip) is detected.
    Material unsquared = kMaterial;
    unsquared.roughness = std::sqrt(kMaterial.roughness);
    EXPECT_FALSE(near(shadeCookTorrance(unsquared, kLight, kUp, kUp, kUp), expected, 1e-2f));
}

TEST(Brdf, MetalHasNoDiffuseAndReflectsItsBaseColour) {
    Material metal = kMaterial;
    metal.metallic = 1.0f;
    float a = metal.roughness * metal.roughness;
    glm::vec3 expected =
        kLight.ambient * metal.baseColor + kLight.radiance * metal.baseColor / (kShadingPi * a * a * 4.0f);
    EXPECT_TRUE(near(shadeCookTorrance(metal, kLight, kUp, kUp, kUp), expected, 1e-5f));
    // Must-fail twin: the same material as a dielectric (metallic 0) keeps its diffuse and reflects F0.
    EXPECT_FALSE(near(shadeCookTorrance(kMaterial, kLight, kUp, kUp, kUp), expected, 0.1f));
}

TEST(Brdf, LightBehindTheSurfaceOrOppositeTheEyeLeavesOnlyAmbient) {
    glm::vec3 ambient = kLight.ambient * kMaterial.baseColor;
    glm::vec3 below = glm::normalize(glm::vec3(0.3f, 0, -1)), v = glm::normalize(glm::vec3(0, 0.5f, 1));
    glm::vec3 above = below * glm::vec3(1, 1, -1); // the same light mirrored to the front
    for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
        EXPECT_TRUE(near(shade(brdf, kMaterial, kLight, kUp, below, v), ambient, 1e-7f));
        EXPECT_TRUE(near(shade(brdf, kMaterial, kLight, kUp, -v, v), ambient, 0.0f)); // L = -V: H undefined
        // Must-fail twin: with the light in front the direct term is there (measured >= 0.28 per BRDF).
        EXPECT_FALSE(near(shade(brdf, kMaterial, kLight, kUp, above, v), ambient, 0.1f));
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
        // Must-fail twin: the shaded colours themselves (the cosine N.L included) are not symmetric, so
        // the directions are far enough apart for the check above to mean something.
        EXPECT_FALSE(near(shade(brdf, kMaterial, kLight, kUp, l, v), shade(brdf, kMaterial, kLight, kUp, v, l),
                          0.05f));
    }
}

// Off axis, worked out by hand (python3, math module; digits truncated): N = +Z, L 70 degrees from N toward
// +X, V 50 degrees from N toward -X, so L and V are 120 degrees apart and H, their bisector, is 10 degrees
// from N toward +X; V.H = cos 60 = 0.5. Material kMaterial (roughness 0.5, dielectric), light kLight.
//   N.L = cos 70 = 0.342020143   N.V = cos 50 = 0.642787610   N.H = cos 10 = 0.984807753
//   D (GGX, a = r^2 = 0.25, a^2 = 0.0625): a^2 / (pi (N.H^2 (a^2 - 1) + 1)^2)
//       = 0.0625 / (pi (0.969846310 * -0.9375 + 1)^2) = 0.0625 / (pi * 0.0825484^2)  = 2.414650277
//   G (Smith-Schlick, k = (r + 1)^2 / 8 = 0.28125): G1(x) = x / (x (1 - k) + k)
//       G1(N.L) = 0.342020 / 0.527077 = 0.648899796, G1(N.V) = 0.642788 / 0.743254 = 0.864829467,
//       G = 0.561187664 (not 1)
//   F (Schlick, F0 = 0.04): 0.04 + 0.96 (1 - 0.5)^5 = 0.04 + 0.96 / 32 = 0.07 (not F0)
//   specular = D G F / (4 N.L N.V) = 2.414650 * 0.561188 * 0.07 / 0.879385 = 0.107865168
//   colour = ambient * albedo + radiance N.L ((1 - F) albedo / pi + specular)
//       = (0.225281247, 0.112899513, 0.050016821)
//   metal (metallic 1, F0 = albedo): F = albedo + (1 - albedo) / 32, no diffuse:
//       = (0.675611051, 0.266456396, 0.070525646)
//   Blinn-Phong (n = 32, ks = 0.5): (n + 8) / (8 pi) = 1.591549431, N.H^32 = 0.612698317,
//       specular = 0.487569828, colour = (0.494159477, 0.311128831, 0.180645542)
const glm::vec3 kOffAxisL{0.939692621f, 0.0f, 0.342020143f};
const glm::vec3 kOffAxisV{-0.766044443f, 0.0f, 0.642787610f};

TEST(Brdf, OffAxisValuesMatchTheHandWorkedTerms) {
    const float nDotL = 0.342020143f, nDotV = 0.642787610f, nDotH = 0.984807753f;
    EXPECT_NEAR(ggxDistribution(nDotH, 0.5f), 2.414650277f, 1e-5f); // measured 4.5e-6 off (float: d = 0.08)
    EXPECT_NEAR(smithSchlickG1(nDotL, 0.5f), 0.648899796f, 1e-6f); // measured 6e-8
    EXPECT_NEAR(smithSchlickG1(nDotV, 0.5f), 0.864829467f, 1e-6f); // measured 0
    EXPECT_NEAR(schlickFresnel(glm::vec3(0.04f), 0.5f).x, 0.07f, 1e-6f); // measured 0
    // Must-fail twins, the real terms fed what a slip would feed them: the perceptual roughness taken for
    // a (sqrt(r) in, a = r out): D off by 1.34; k = a / 2 = 0.125 (the image-based-lighting remap, which
    // the code's k gives at roughness 0): G1(N.L) off by 0.157; Fresnel of N.V instead of V.H: off by 0.024.
    EXPECT_GT(std::abs(ggxDistribution(nDotH, std::sqrt(0.5f)) - 2.414650277f), 1.0f);
    EXPECT_GT(std::abs(smithSchlickG1(nDotL, 0.0f) - 0.648899796f), 0.1f);
    EXPECT_GT(std::abs(schlickFresnel(glm::vec3(0.04f), nDotV).x - 0.07f), 0.02f);

    const glm::vec3 cookTorrance{0.225281247f, 0.112899513f, 0.050016821f};
    const glm::vec3 metalCookTorrance{0.675611051f, 0.266456396f, 0.070525646f};
    const glm::vec3 blinnPhong{0.494159477f, 0.311128831f, 0.180645542f};
    Material metal = kMaterial;
    metal.metallic = 1.0f;
    // Measured 8.5e-8, 5.8e-7 and 5.3e-7 from the hand values (float); bounds 2e-6.
    EXPECT_TRUE(near(shadeCookTorrance(kMaterial, kLight, kUp, kOffAxisL, kOffAxisV), cookTorrance, 2e-6f));
    EXPECT_TRUE(near(shadeCookTorrance(metal, kLight, kUp, kOffAxisL, kOffAxisV), metalCookTorrance, 2e-6f));
    EXPECT_TRUE(near(shadeBlinnPhong(kMaterial, kLight, kUp, kOffAxisL, kOffAxisV), blinnPhong, 2e-6f));
    // Must-fail twins, the real shading the wrong way: roughness unsquared (as above); L not normalised
    // (the lecture's "normalise all interpolated vectors" broken: L at half length); the eye ignored (V = L,
    // so H = L and the lobe sits on N.L). Measured 0.061, 0.149 and 0.449 away.
    Material unsquared = kMaterial;
    unsquared.roughness = std::sqrt(0.5f);
    EXPECT_FALSE(near(shadeCookTorrance(unsquared, kLight, kUp, kOffAxisL, kOffAxisV), cookTorrance, 1e-2f));
    EXPECT_FALSE(near(shadeCookTorrance(kMaterial, kLight, kUp, 0.5f * kOffAxisL, kOffAxisV), cookTorrance, 1e-2f));
    EXPECT_FALSE(near(shadeBlinnPhong(kMaterial, kLight, kUp, kOffAxisL, kOffAxisL), blinnPhong, 1e-2f));
}

TEST(Brdf, BothMatchAnIndependentImplementationEverywhereOnTheHemisphere) {
    // brdf.cpp against tests/core/independent_brdf.h (double, Walter's angle form of GGX) over random
    // directions and materials; it first reproduces the hand-worked values above.
    Material metal = kMaterial;
    metal.metallic = 1.0f;
    EXPECT_TRUE(near(glm::vec3(test::shadeIndependently(Brdf::CookTorrance, kMaterial, kLight, kUp, kOffAxisL,
                                                        kOffAxisV).colour),
                     glm::vec3(0.225281247f, 0.112899513f, 0.050016821f), 1e-7f));
    EXPECT_TRUE(near(glm::vec3(test::shadeIndependently(Brdf::CookTorrance, metal, kLight, kUp, kOffAxisL,
                                                        kOffAxisV).colour),
                     glm::vec3(0.675611051f, 0.266456396f, 0.070525646f), 1e-7f));
    EXPECT_TRUE(near(glm::vec3(test::shadeIndependently(Brdf::BlinnPhong, kMaterial, kLight, kUp, kOffAxisL,
                                                        kOffAxisV).colour),
                     glm::vec3(0.494159477f, 0.311128831f, 0.180645542f), 1e-7f));
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    auto direction = [&] { // cosine of at least 0.05 to N: away from the grazing epsilon guard
        for (;;) {
            glm::vec3 d(2.0f * unit(rng) - 1.0f, 2.0f * unit(rng) - 1.0f, unit(rng));
            if (glm::length(d) > 0.1f && glm::length(d) < 1.0f && glm::normalize(d).z > 0.05f)
                return glm::normalize(d);
        }
    };
    double worst = 0.0, worstUnnormalised = 0.0;
    int gBelow = 0, fAbove = 0;
    for (int i = 0; i < 2000; ++i) {
        Material m{{unit(rng), unit(rng), unit(rng)}, unit(rng) < 0.5f ? 0.0f : unit(rng),
                   0.1f + 0.9f * unit(rng), unit(rng), 1.0f + 127.0f * unit(rng)};
        glm::vec3 l = direction(), v = direction();
        for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
            test::IndependentShading expected = test::shadeIndependently(brdf, m, kLight, kUp, l, v);
            double scale = glm::length(expected.colour);
            worst = std::max(worst, glm::length(glm::dvec3(shade(brdf, m, kLight, kUp, l, v)) - expected.colour) / scale);
            // Twin: the real code with L at 0.7 of unit length (not normalised per fragment).
            worstUnnormalised = std::max(
                worstUnnormalised, glm::length(glm::dvec3(shade(brdf, m, kLight, kUp, 0.7f * l, v)) - expected.colour) / scale);
            gBelow += brdf == Brdf::CookTorrance && expected.g < 0.9;
            fAbove += brdf == Brdf::CookTorrance && expected.f.x > 1.5 * (0.04 + m.metallic * m.baseColor.x);
        }
    }
    std::printf("brdf.cpp vs the independent implementation: worst relative difference %.3g (twin, L at 0.7: %.3g); "
                "%d of 2000 Cook-Torrance cases with G < 0.9, %d with F > 1.5 F0\n",
                worst, worstUnnormalised, gBelow, fAbove);
    RecordProperty("worst_relative_difference", std::to_string(worst));
    EXPECT_LT(worst, 6e-5);            // measured 3.0e-5 (float against double)
    EXPECT_GT(worstUnnormalised, 0.5); // measured 6.0
    EXPECT_GT(gBelow, 1700);           // measured 1900: the cases do exercise G != 1 ...
    EXPECT_GT(fAbove, 120);            // measured 149: ... and F != F0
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
        EXPECT_NEAR(ggxIntegral(r, 1), 1.0, 2e-5) << r; // measured 3.2e-6 (r = 0.3), 3e-8 (0.5, 0.9)
    EXPECT_GT(ggxIntegral(0.5f, 0), 1.1); // twin: without the projection N.H the lobe is not normalised (1.133)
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
    // Must-fail twin: the neighbouring real function, the decode applied where the encode belongs (the
    // classic swap of the two directions), misses the same values by far.
    EXPECT_GT(std::abs(srgbDecode(0.5f) - 0.735357f), 0.5f);
    EXPECT_GT(std::abs(srgbDecode(0.001f) - 0.01292f), 0.01f);
}

TEST(Srgb, EightBitConversionRoundsToNearest) {
    EXPECT_EQ(toUnorm8(0.5f), 128);   // 127.5 rounds up
    EXPECT_EQ(toUnorm8(0.498f), 127); // 126.99
    EXPECT_EQ(toUnorm8(1.0f), 255);
    EXPECT_EQ(toUnorm8(1.7f), 255);
    EXPECT_EQ(toUnorm8(-0.2f), 0);
    EXPECT_EQ(toUnorm8(NAN), 0);
    EXPECT_EQ(toUnorm8(srgbEncode(0.5f)), 188);
    // The values above are their own twins: truncation would give 127 for 0.5 and 126 for 0.498.
    EXPECT_EQ(toUnorm8(127.4f / 255.0f), 127); // rounds down below the half...
    EXPECT_EQ(toUnorm8(127.6f / 255.0f), 128); // ...and up above it
}

TEST(Srgb, ImageEncodingLeavesAlphaLinear) {
    ImageF linear(1, 1, 4);
    linear.pixels = {0.5f, 0.0f, 1.0f, 0.5f};
    Image8 encoded = encodeSrgb8(linear);
    EXPECT_EQ(encoded.pixels, (std::vector<std::uint8_t>{188, 0, 255, 128}));
}

} // namespace
} // namespace wrinkle
