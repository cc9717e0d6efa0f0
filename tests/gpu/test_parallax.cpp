// Beyond the lecture: the parallax modes against the exact displaced surface (core/displaced_surface.h).
// Head-on, parallax occlusion mapping shades like plain normal mapping (there is no parallax to show); at
// 70 degrees from the normal it is far closer to the real displaced surface than normal mapping; its self-
// shadow marks the texels the oracle's shadow rays find blocked. Each comparison has a must-fail twin that
// runs the real shaders the wrong way (a flipped map, offset limiting off, 4 fixed layers, no self-shadow).
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "gpu/gpu_fixture.h"
#include "gpu/parallax_scenes.h"
#include "io/image_io.h"
#include "support/test_env.h"

namespace wrinkle::test {

class Parallax : public GpuTest {
  protected:
    Image8 draw(const ParallaxCase& c, const std::string& mode, Brdf brdf, const std::string& variant = "none") {
        return render(parallaxScene(c), {mode, brdf, variant}, c.imageSize, c.imageSize);
    }
    // Mean |difference| (8-bit) from the oracle over the pixels both images cover.
    compare::Metrics versusOracle(const Image8& exact, const Image8& gpu) {
        return compare::compareImages(exact, gpu, compare::interiorMask(exact, gpu, 1));
    }
};

TEST_F(Parallax, HeadOnOcclusionMappingShadesLikeNormalMapping) {
    ParallaxCase c;
    c.pattern = Pattern::Sine; // smooth, its slopes under 11 degrees: no self-shadow under a light 42 degrees up
    c.distance = 24.0f; // nearly orthographic: V.xy stays under tan(2.5 deg) across the plane
    c.fovDegrees = 5.0f;
    for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
        Image8 normalMapped = draw(c, "normalmap-tangent", brdf);
        Image8 occlusion = draw(c, "parallax-occlusion", brdf);
        auto m = compare::compareImages(normalMapped, occlusion, compare::interiorMask(normalMapped, occlusion, 1));
        std::printf("head-on, POM vs normal mapping, %s: %s\n", render::brdfName(brdf).c_str(),
                    compare::describe(m).c_str());
        EXPECT_GT(m.pixels, c.imageSize * c.imageSize / 2);
        // Measured 0.214 (Blinn-Phong), 0.095 (Cook-Torrance): the map read a fraction of a texel apart.
        EXPECT_LE(m.meanAbs, 0.3) << compare::describe(m);
        // The twin: the same mode reading the map with its green channel flipped.
        Image8 flipped = draw(c, "parallax-occlusion", brdf, "flip-green");
        auto twin = compare::compareImages(normalMapped, flipped, compare::interiorMask(normalMapped, flipped, 1));
        std::printf("head-on, POM flip-green vs normal mapping: %s\n", compare::describe(twin).c_str());
        EXPECT_GT(twin.meanAbs, 0.3) << "a flipped map passed the head-on bound: " << compare::describe(twin);
    }
}

TEST_F(Parallax, At70DegreesOcclusionMappingBeatsNormalMappingAgainstTheDisplacedSurface) {
    ParallaxCase c;
    c.viewDegrees = 70.0f;
    for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
        Image8 exact = encodeSrgb8(displacedPlane(c, brdf).colour);
        auto dir = outputDir("Parallax70-" + render::brdfName(brdf));
        io::writeImage(dir / "oracle.png", exact);
        auto error = [&](const std::string& mode, const std::string& variant) {
            Image8 image = draw(c, mode, brdf, variant);
            io::writeImage(dir / (mode + "-" + variant + ".png"), image);
            auto m = versusOracle(exact, image);
            std::printf("70 deg, %s, %s %s vs oracle: %s\n", render::brdfName(brdf).c_str(), mode.c_str(),
                        variant.c_str(), compare::describe(m).c_str());
            EXPECT_GT(m.pixels, c.imageSize * c.imageSize / 5);
            return m.meanAbs;
        };
        double normalMapped = error("normalmap-tangent", "none");
        double occlusion = error("parallax-occlusion", "none");
        double steep = error("parallax-steep", "none");
        double limited = error("parallax", "none");
        double unlimited = error("parallax", "no-offset-limit");
        double fewLayers = error("parallax-occlusion", "fixed-low-steps");
        double perVertexV = error("parallax-occlusion", "normalize-per-vertex");
        double unshadowed = error("parallax-occlusion", "no-self-shadow");
        double steepFewLayers = error("parallax-steep", "fixed-low-steps");
        std::printf("ratios to normal mapping: occlusion %.2f steep %.2f parallax %.2f unlimited %.2f 4 layers %.2f "
                    "V per vertex %.2f no self-shadow %.2f steep with 4 layers %.2f\n",
                    normalMapped / occlusion, normalMapped / steep, normalMapped / limited, normalMapped / unlimited,
                    normalMapped / fewLayers, normalMapped / perVertexV, normalMapped / unshadowed,
                    normalMapped / steepFewLayers);
        // Measured (Blinn-Phong / Cook-Torrance, with the CPU mip chain): parallax occlusion 3.82 / 3.80 times
        // closer to the displaced surface than normal mapping; its twins 3.23 / 3.20 (4 fixed layers) and 1.43 /
        // 1.43 (parallax without offset limiting). The bound sits 8 % under the first and 8 % over the second.
        const double factor = 3.5;
        EXPECT_GT(normalMapped / occlusion, factor);
        EXPECT_LT(normalMapped / unlimited, factor) << "offset limiting off passed POM's bound";
        EXPECT_LT(normalMapped / fewLayers, factor) << "4 fixed layers passed POM's bound";
    }
}

TEST_F(Parallax, SelfShadowMarksTheTexelsTheOracleShadows) {
    ParallaxCase c;
    c.viewDegrees = 20.0f;
    c.light = {0.0f, 4.0f, 1.2f}; // 73 degrees from the normal, toward the image top
    DisplacedImage exact = displacedPlane(c, Brdf::BlinnPhong);
    auto agreement = [&](const std::string& variant, double& shadowedShare) {
        ImageF gpu = renderLinear(parallaxScene(c), {"debug-parallax-shadow", Brdf::BlinnPhong, variant}, c.imageSize,
                                  c.imageSize);
        long long agree = 0, total = 0, shadowed = 0;
        for (int y = 1; y + 1 < c.imageSize; ++y)
            for (int x = 1; x + 1 < c.imageSize; ++x) {
                float truth = exact.visibility.at(x, y);
                if (truth < 0.0f) continue; // the oracle's ray left the plane
                ++total;
                shadowed += truth < 0.5f;
                agree += (truth < 0.5f) == (gpu.at(x, y, 0) < 0.5f);
            }
        EXPECT_GT(total, c.imageSize * c.imageSize / 2);
        shadowedShare = double(shadowed) / double(total);
        return double(agree) / double(total);
    };
    double shadowedShare = 0.0;
    double correct = agreement("none", shadowedShare);
    double unused = 0.0;
    double none = agreement("no-self-shadow", unused);
    std::printf("self-shadow agreement %.4f (oracle shadows %.4f of texels); without self-shadowing %.4f\n", correct,
                shadowedShare, none);
    // Measured: 95.4 % agree; the oracle shadows 27.6 % of the texels, so without self-shadowing 72.4 % agree.
    EXPECT_GT(shadowedShare, 0.15) << "too little shadow for the twin to fail";
    EXPECT_GE(correct, 0.90); // the bound
    EXPECT_LT(none, 0.90) << "no self-shadowing passed the agreement bound";
}

} // namespace wrinkle::test
