// Beyond the lecture: specular anti-aliasing of normal maps (shaders/lib/specular_aa.glsl) against the GPU's own
// 16x16-supersampled frame (tests/gpu/specular_aa_scenes.h), 64² frames from 1024² references. Toksvig's lobe from
// the mip-filtered normal's length brings a distant noise-mapped plane far closer to the supersampled frame than
// plain normal mapping; its twin builds the same map's mips renormalised (the usual mistake), which hides the
// spread. Tokuyoshi & Kaplanyan's lobe from the normal's screen-space derivatives helps where the map is only
// moderately minified (the sphere below); its twin reads the map with green flipped. The bounds sit a stated margin
// from the values measured on lavapipe (256-bit, LLVM 15), which is deterministic.
#include <cstdio>

#include <gtest/gtest.h>

#include "gpu/specular_aa_scenes.h"

namespace wrinkle::test {

namespace {
double meanError(const Image8& reference, const Image8& image, const char* what, long long minimumPixels) {
    AaError e = aaError(reference, image);
    std::printf("%s: %s, flip %.4f\n", what, compare::describe(e.metrics).c_str(), e.flip);
    EXPECT_GT(e.metrics.pixels, minimumPixels) << what; // the interior mask is not empty
    return e.metrics.meanAbs;
}
} // namespace

TEST_F(SpecularAaTest, ToksvigBringsADistantNoisePlaneCloserToSupersampling) {
    SpecularAaCase c;
    c.plane = true;
    c.repeats = 12.0f; // half the README's 24 at 128²: the same cycles of the map per pixel
    const AaMethod none{"none", render::SpecularAa::None};
    const AaMethod toksvig{"toksvig", render::SpecularAa::Toksvig};
    const AaMethod renormalised{"toksvig, renormalised mips", render::SpecularAa::Toksvig, "renormalised-mips"};
    for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
        Image8 truth = reference(c, brdf);
        double plain = meanError(truth, draw(c, brdf, none), "none", 2000);
        double filtered = meanError(truth, draw(c, brdf, toksvig), "toksvig", 2000);
        double twin = meanError(truth, draw(c, brdf, renormalised), "toksvig + renormalised-mips", 2000);
        // Measured: Blinn-Phong none 25.70, toksvig 10.28 (0.40 of none), renormalised mips 25.41 (0.99);
        // Cook-Torrance 16.88, 10.19 (0.60), 16.97 (1.01). The bound: 0.7 of none.
        const double bound = 0.7 * plain;
        EXPECT_LT(filtered, bound) << render::brdfName(brdf);
        EXPECT_GT(twin, bound) << "renormalised mips met Toksvig's bound, " << render::brdfName(brdf);
    }
}

TEST_F(SpecularAaTest, KaplanyanBringsAModeratelyMinifiedSphereCloserToSupersampling) {
    SpecularAaCase c;
    c.repeats = 6.0f;   // the README's 12 at 128²: a noise bump is about two pixels wide
    c.strength = 4.0f;
    c.shininess = 512.0f;
    const Brdf brdf = Brdf::BlinnPhong;
    Image8 truth = reference(c, brdf);
    double plain = meanError(truth, draw(c, brdf, {"none", render::SpecularAa::None}), "none", 2000);
    double filtered = meanError(truth, draw(c, brdf, {"kaplanyan", render::SpecularAa::Kaplanyan}), "kaplanyan", 2000);
    double twin = meanError(truth, draw(c, brdf, {"kaplanyan, flip-green", render::SpecularAa::Kaplanyan, "flip-green"}),
                            "kaplanyan + flip-green", 2000);
    // Measured: none 11.68, kaplanyan 10.87 (0.931 of none; FLIP 0.168 -> 0.135); the flipped map 17.42 (1.49).
    // The bound: 0.96 of none. (Cook-Torrance, roughness 0.2: 7.06 -> 7.40, no gain: see the README.)
    const double bound = 0.96 * plain;
    EXPECT_LT(filtered, bound);
    EXPECT_GT(twin, bound) << "a flipped map met Kaplanyan's bound";
}

} // namespace wrinkle::test
