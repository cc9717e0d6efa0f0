// A real Blender export with KHR_lights_punctual in extensionsRequired (../shared/assets/castle_test_lights):
// it loads, is lit by its own point, spot and sun lights in every mode, and the same lights written on the
// command line (--lights) draw the same image. The twin leaves one light out.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "request/light_flags.h"
#include "request/render_request.h"
#include "compare/metrics.h"
#include "gpu/gpu_fixture.h"
#include "io/gltf/loader.h"
#include "io/image_io.h"
#include "render/modes.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

constexpr int kWidth = 128, kHeight = 80;

std::filesystem::path castle() { return sharedAsset("castle_test_lights/test_lights.glb"); }

} // namespace

class CastleLights : public GpuTest {
  protected:
    Image8 renderCastle(const std::string& mode, std::vector<std::string> extra = {}) {
        std::vector<std::string> argv = {"--scene", castle().string(), "--mode", mode, "--camera", "0", "--size",
                                         std::to_string(kWidth) + "x" + std::to_string(kHeight)};
        argv.insert(argv.end(), extra.begin(), extra.end());
        request::Args args(argv, request::renderSwitchNames(), request::renderOptionNames());
        request::RenderRequest request = request::parseRenderRequest(args);
        return render(request.scene, request.settings, kWidth, kHeight);
    }
};

TEST_F(CastleLights, LoadsWithItsThreeLightsAndNoWarningAboutThem) {
    io::GltfScene scene = io::loadGltf(castle());
    ASSERT_EQ(scene.lights.size(), 3u);
    EXPECT_EQ(scene.lights[0].type, LightType::Point);
    EXPECT_EQ(scene.lights[1].type, LightType::Directional);
    EXPECT_EQ(scene.lights[2].type, LightType::Spot);
    EXPECT_FLOAT_EQ(scene.lights[0].intensity, 1000.0f);
    // The point light sits at its parent node's translation (the child only rotates).
    EXPECT_NEAR(glm::length(scene.lights[0].position - glm::vec3(9.0953131f, 5.9038620f, -6.7496533f)), 0.0f, 1e-4f);
    for (const std::string& warning : scene.warnings) EXPECT_EQ(warning.find("light"), std::string::npos) << warning;
}

TEST_F(CastleLights, RendersInEveryModeWithItsOwnLights) {
    for (const render::ModeInfo& mode : render::modes()) {
        Image8 image;
        ASSERT_NO_THROW(image = renderCastle(mode.name)) << mode.name;
        io::writeImage(outputDir("CastleLights-modes") / (mode.name + ".png"), image);
        const long long drawn = compare::count(compare::foregroundMask(image, 4));
        EXPECT_GT(drawn, kWidth * kHeight / 4) << mode.name << ": the model is not drawn";
    }
}

TEST_F(CastleLights, TheSameLightsOnTheCommandLineDrawTheSameImage) {
    const std::string lights = request::formatLightList(io::loadGltf(castle()).lights);
    Image8 own = renderCastle("normalmap-tangent");
    Image8 given = renderCastle("normalmap-tangent", {"--lights", lights});
    auto m = compare::compareImages(own, given);
    std::printf("file lights vs --lights: %s\n", compare::describe(m).c_str());
    // Measured 0 mean, max 0 (the 9-digit decimals round-trip the floats).
    EXPECT_LE(m.meanAbs, 0.01) << compare::describe(m);
    EXPECT_GT(m.pixels, kWidth * kHeight / 2);
}

TEST_F(CastleLights, MustFailTwinOneLightLeftOut) {
    std::vector<PunctualLight> lights = io::loadGltf(castle()).lights;
    lights.erase(lights.begin() + 2); // the blue spot
    Image8 own = renderCastle("normalmap-tangent");
    Image8 given = renderCastle("normalmap-tangent", {"--lights", request::formatLightList(lights)});
    auto m = compare::compareImages(own, given);
    std::printf("file lights vs --lights without the spot: %s\n", compare::describe(m).c_str());
    EXPECT_GT(m.meanAbs, 0.01) << compare::describe(m); // the bound above
    EXPECT_GT(m.pixels, kWidth * kHeight / 2);
}

} // namespace wrinkle::test
