// The trunk's GPU tests on lavapipe: every mode x BRDF renders, a closed-form pixel, determinism, and a
// must-fail twin for the closed-form check.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "core/brdf.h"
#include "core/error.h"
#include "core/procedural.h"
#include "core/srgb.h"
#include "core/independent_brdf.h"
#include "gpu/gpu_fixture.h"

namespace wrinkle::test {
namespace {

render::Scene sphereScene(int rings) {
    render::Scene scene;
    scene.camera.eye = {0.0f, 0.0f, 3.0f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.light.position = {0.0f, 0.0f, 3.0f}; // light at the eye: N = L = V at the sphere's front point
    scene.light.intensity = 0.5f;
    scene.ambient = glm::vec3(0.02f);
    Material m;
    m.baseColor = {0.5f, 0.4f, 0.3f};
    m.specular = 0.2f;
    m.shininess = 16.0f;
    m.roughness = 0.5f;
    scene.objects.push_back({std::make_shared<Mesh>(makeUvSphere(2 * rings, rings)), glm::mat4(1.0f), m});
    return scene;
}

int countDifferentFromBackground(const Image8& image) {
    glm::vec3 bg = kBackgroundColor;
    int bgR = toUnorm8(srgbEncode(bg.r));
    int count = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (std::abs(int(image.at(x, y, 0)) - bgR) > 2) ++count;
    return count;
}

// The BRDF at N.L = N.V = N.H = 1, from the test's own implementation (tests/core/independent_brdf.h), not
// from core's shade(), whose formulas the shaders share term for term.
glm::vec3 facingShade(const render::Scene& scene, Brdf brdf) {
    const LightSample light{scene.light.color * scene.light.intensity, scene.ambient};
    return glm::vec3(shadeIndependently(brdf, scene.objects[0].material, light, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}).colour);
}

// The largest channel difference at the centre pixel between the render and the BRDF evaluated at
// N.L = N.V = N.H = 1.
int centrePixelError(const Image8& image, const render::Scene& scene, Brdf brdf) {
    const glm::vec3 expectedLinear = facingShade(scene, brdf);
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
        int expected = toUnorm8(srgbEncode(expectedLinear[c]));
        worst = std::max(worst, std::abs(int(image.at(image.width / 2, image.height / 2, c)) - expected));
    }
    return worst;
}

} // namespace

TEST_F(GpuTest, EveryModeAndBrdfRendersTheSphere) {
    render::Scene scene = sphereScene(24);
    // The silhouette of a unit sphere seen from distance 3: a disc of NDC radius tan(asin(1/3)) / tan(fov/2).
    float radius = std::tan(std::asin(1.0f / 3.0f)) / std::tan(glm::radians(scene.camera.fovYDegrees) / 2.0f);
    float expectedShare = 3.14159265f * radius * radius / 4.0f;
    for (const auto& mode : render::modes()) {
        for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
            Image8 image = render(scene, {mode.name, brdf, "none"}, 96, 96);
            float share = float(countDifferentFromBackground(image)) / float(96 * 96);
            // Facets of the 24-ring sphere lie inside the true silhouette: a little less coverage, never more.
            EXPECT_NEAR(share, expectedShare * 0.985f, 0.02f) << mode.name << " " << render::brdfName(brdf);
        }
    }
}

TEST_F(GpuTest, FacingPixelEqualsTheBrdfInClosedForm) {
    render::Scene scene = sphereScene(64);
    for (const char* mode : {"fragment", "vertex"}) {
        for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
            Image8 image = render(scene, {mode, brdf, "none"}, 129, 129);
            const int error = centrePixelError(image, scene, brdf);
            std::printf("%s %s: centre pixel %d steps from the independent BRDF\n", mode,
                        render::brdfName(brdf).c_str(), error);
            EXPECT_LE(error, 1) << mode << " " << render::brdfName(brdf); // measured 0 for all four
        }
    }
}

TEST_F(GpuTest, MustFailTwinUnnormalisedVectorsBreakTheClosedForm) {
    render::Scene scene = sphereScene(64);
    for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
        Image8 image = render(scene, {"fragment", brdf, "no-fragment-normalize"}, 129, 129);
        EXPECT_GT(centrePixelError(image, scene, brdf), 10) << render::brdfName(brdf);
    }
}

TEST_F(GpuTest, TheSameRenderTwiceIsByteIdentical) {
    render::Scene scene = sphereScene(32);
    for (const char* mode : {"vertex", "fragment"}) {
        Image8 a = render(scene, {mode, Brdf::CookTorrance, "none"}, 80, 64);
        Image8 b = render(scene, {mode, Brdf::CookTorrance, "none"}, 80, 64);
        EXPECT_EQ(a.pixels, b.pixels) << mode;
        // Not two empty pictures: the sphere covers 2993 (vertex) and 2983 (fragment) pixels, measured.
        const int covered = countDifferentFromBackground(a);
        std::printf("%s: %d pixels drawn\n", mode, covered);
        EXPECT_NEAR(covered, 2990, 90) << mode;
    }
}

TEST_F(GpuTest, MsaaAndLinearTargetsRender) {
    render::Scene scene = sphereScene(32);
    Image8 msaa = render(scene, {"fragment", Brdf::BlinnPhong, "none"}, 64, 64, VK_SAMPLE_COUNT_4_BIT);
    Image8 single = render(scene, {"fragment", Brdf::BlinnPhong, "none"}, 64, 64);
    // MSAA must change the silhouette's pixels (partly covered: blended with the background) and only those.
    int differing = 0;
    for (std::size_t i = 0; i < msaa.pixels.size(); i += 4)
        differing += msaa.pixels[i] != single.pixels[i] || msaa.pixels[i + 1] != single.pixels[i + 1] ||
                     msaa.pixels[i + 2] != single.pixels[i + 2];
    std::printf("msaa: %d pixels drawn, %d differ from one sample\n", countDifferentFromBackground(msaa), differing);
    // Measured 3038 pixels drawn, 220 of them changed by MSAA: about the silhouette's length (2 pi 31 = 195).
    EXPECT_NEAR(countDifferentFromBackground(msaa), 3038, 90);
    EXPECT_NEAR(differing, 220, 40) << "4 samples changed other pixels than the silhouette's";
    ImageF linear = renderLinear(scene, {"fragment", Brdf::BlinnPhong, "none"}, 65, 65);
    // The linear target holds the shading before sRGB encoding: compare the centre with the closed form.
    const glm::vec3 expected = facingShade(scene, Brdf::BlinnPhong);
    for (int c = 0; c < 3; ++c) {
        std::printf("linear centre channel %d: %.6f, independent BRDF %.6f\n", c, linear.at(32, 32, c), expected[c]);
        // Measured at most 6.9e-5 off: the target is half float, whose step here is 1.2e-4; bound two steps
        // (was 2e-3, 16 steps).
        EXPECT_NEAR(linear.at(32, 32, c), expected[c], 2.5e-4f);
    }
}

TEST_F(GpuTest, RenderSizeAboveTheDeviceLimitIsAClearError) {
    uint32_t limit = context().properties().limits.maxImageDimension2D;
    EXPECT_THROW(gpu::checkTargetSize(context(), limit + 1, 16), Error);
    EXPECT_THROW(gpu::checkTargetSize(context(), 0, 16), Error);
    EXPECT_NO_THROW(gpu::checkTargetSize(context(), 16, 16));
}

} // namespace wrinkle::test
