// KHR_lights_punctual on the GPU against the CPU oracle (core/punctual_light.h, shaded in world space there,
// in model space here): a directional light's N.L on the ray-cast sphere, a spot light's cone edge at the
// spec's angles, the range window, several lights at once in the per-vertex-L modes, and tone mapping.
// Each comparison has a must-fail twin that runs the same code with the classic mistake.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "core/procedural.h"
#include "core/reference_renderer.h"
#include "core/srgb.h"
#include "gpu/gpu_fixture.h"
#include "io/image_io.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

constexpr int kSize = 128;

render::Scene litScene(std::shared_ptr<Mesh> mesh, std::vector<PunctualLight> lights, glm::vec3 eye) {
    render::Scene scene;
    scene.camera.eye = eye;
    scene.ambient = glm::vec3(0.02f);
    scene.lights = std::move(lights);
    render::SceneObject object;
    object.mesh = std::move(mesh);
    object.material.baseColor = {0.6f, 0.45f, 0.3f};
    object.material.roughness = 0.5f;
    object.material.metallic = 0.0f;
    scene.objects.push_back(std::move(object));
    return scene;
}

ReferenceView oracleView(const render::Scene& scene, std::vector<PunctualLight> lights) {
    ReferenceView view;
    view.camera = scene.camera;
    view.width = view.height = kSize;
    view.lights = std::move(lights);
    view.light.ambient = scene.ambient;
    view.material = scene.objects[0].material;
    view.brdf = Brdf::CookTorrance;
    view.tonemap = scene.tonemap;
    view.exposureEv = scene.exposureEv;
    return view;
}

PunctualLight directional(glm::vec3 direction, float lux) {
    PunctualLight l;
    l.type = LightType::Directional;
    l.direction = glm::normalize(direction);
    l.intensity = lux;
    return l;
}

PunctualLight spotDown(float height, float inner, float outer, float candela) {
    PunctualLight l;
    l.type = LightType::Spot;
    l.position = {0.1f, -0.05f, height};
    l.direction = {0.0f, 0.0f, -1.0f};
    l.intensity = candela;
    l.innerConeAngle = inner;
    l.outerConeAngle = outer;
    return l;
}

// A point light close over the quad whose range ends on it: the window shapes the whole picture.
PunctualLight rangedPoint() {
    PunctualLight point;
    point.type = LightType::Point;
    point.position = {0.2f, 0.1f, 0.6f};
    point.intensity = 0.8f;
    point.range = 1.1f;
    return point;
}

} // namespace

class PunctualLights : public GpuTest {
  protected:
    // The GPU drawing `gpuLights` against the oracle lit by `oracleLights`, on the sphere or the quad.
    compare::Metrics versusOracle(bool sphere, const std::string& mode, std::vector<PunctualLight> gpuLights,
                                  std::vector<PunctualLight> oracleLights, const std::string& name,
                                  Tonemap tonemap = Tonemap::None) {
        auto mesh = std::make_shared<Mesh>(sphere ? makeUvSphere(512, 256) : makePlane(1));
        render::Scene scene = litScene(mesh, std::move(gpuLights), sphere ? glm::vec3(0.4f, 0.7f, 3.4f)
                                                                          : glm::vec3(0.0f, -0.2f, 3.0f));
        scene.tonemap = tonemap;
        ReferenceView view = oracleView(scene, std::move(oracleLights));
        Image8 exact = encodeSrgb8(sphere ? renderReferenceSphere(view, {}) : renderReferenceQuad(view, {}));
        Image8 gpu = render(scene, {mode, Brdf::CookTorrance, "none"}, kSize, kSize);
        io::writeImage(outputDir("PunctualLights-" + name) / "gpu.png", gpu);
        io::writeImage(outputDir("PunctualLights-" + name) / "oracle.png", exact);
        auto m = compare::compareImages(exact, gpu, compare::interiorMask(exact, gpu, 1));
        std::printf("%s: %s\n", name.c_str(), compare::describe(m).c_str());
        return m;
    }
};

TEST_F(PunctualLights, DirectionalLightNDotLMatchesTheOracle) {
    const PunctualLight sun = directional({-0.4f, -0.6f, -0.7f}, 2.5f);
    auto m = versusOracle(true, "fragment", {sun}, {sun}, "directional");
    // Measured 0.062 mean, max 1 (8-bit rounding of the same value on two paths): bound 2x that.
    EXPECT_LE(m.meanAbs, 0.12) << compare::describe(m);
    EXPECT_GT(m.pixels, kSize * kSize / 3);
}

TEST_F(PunctualLights, MustFailTwinDirectionalLightTakenAsPointingTowardTheLight) {
    const PunctualLight sun = directional({-0.4f, -0.6f, -0.7f}, 2.5f);
    PunctualLight flipped = sun; // the spec's direction is where the light travels, not where it comes from
    flipped.direction = -sun.direction;
    auto m = versusOracle(true, "fragment", {flipped}, {sun}, "directional-flipped");
    EXPECT_GT(m.meanAbs, 0.12) << compare::describe(m); // measured 110
}

TEST_F(PunctualLights, SpotConeEdgeAtTheSpecsAnglesMatchesTheOracle) {
    const PunctualLight spot = spotDown(1.2f, 0.25f, 0.45f, 3.0f);
    auto m = versusOracle(false, "fragment", {spot}, {spot}, "spot");
    // Measured 0.021 mean, max 1: bound 2.5x that.
    EXPECT_LE(m.meanAbs, 0.05) << compare::describe(m);
    EXPECT_GT(m.pixels, kSize * kSize / 4);
}

TEST_F(PunctualLights, MustFailTwinSpotConeReadAsTheFullAngle) {
    const PunctualLight spot = spotDown(1.2f, 0.25f, 0.45f, 3.0f);
    PunctualLight wide = spot; // the spec's angles are from the axis: doubling them is the full-angle mistake
    wide.innerConeAngle *= 2.0f, wide.outerConeAngle *= 2.0f;
    auto m = versusOracle(false, "fragment", {wide}, {spot}, "spot-full-angle");
    EXPECT_GT(m.meanAbs, 0.05) << compare::describe(m); // measured 56
}

TEST_F(PunctualLights, RangeWindowMatchesTheOracle) {
    const PunctualLight point = rangedPoint();
    auto m = versusOracle(false, "fragment", {point}, {point}, "range");
    // Measured 0.061 mean, max 1: bound 2x that.
    EXPECT_LE(m.meanAbs, 0.12) << compare::describe(m);
}

TEST_F(PunctualLights, MustFailTwinRangeIgnored) {
    const PunctualLight point = rangedPoint();
    PunctualLight unbounded = point;
    unbounded.range = 0.0f;
    auto m = versusOracle(false, "fragment", {unbounded}, {point}, "range-ignored");
    EXPECT_GT(m.meanAbs, 0.12) << compare::describe(m); // measured 25
}

// Eight lights of every type at once, each mode moving L its own way (tangent space per vertex included),
// tone mapped: the sum on the GPU against the oracle's sum.
TEST_F(PunctualLights, EightLightsInEveryPerFragmentModeMatchTheOracle) {
    std::vector<PunctualLight> lights;
    for (int i = 0; i < 8; ++i) {
        const float a = float(i) * 0.785f;
        if (i % 3 == 0) lights.push_back(directional({std::cos(a), std::sin(a), -1.5f}, 0.4f));
        else {
            PunctualLight l = spotDown(1.0f + 0.1f * float(i), 0.1f, 0.5f + 0.05f * float(i), 0.6f);
            l.type = i % 3 == 1 ? LightType::Point : LightType::Spot;
            l.position = {0.6f * std::cos(a), 0.6f * std::sin(a), l.position.z};
            l.direction = glm::normalize(glm::vec3(-0.3f * std::cos(a), -0.3f * std::sin(a), -1.0f));
            l.range = i % 2 ? 3.0f : 0.0f;
            l.color = {0.5f + 0.5f * std::cos(a), 0.7f, 0.5f + 0.5f * std::sin(a)};
            lights.push_back(l);
        }
    }
    for (const char* mode : {"fragment", "bump", "normalmap-object", "normalmap-tangent"}) {
        auto m = versusOracle(false, mode, lights, lights, std::string("eight-") + mode, Tonemap::KhrPbrNeutral);
        // Measured 0.040 (fragment, bump) and 0.068 (normalmap-*: the flat texel 128/255 tilts N by 0.2
        // degrees) mean, max 1: bound 2x the larger.
        EXPECT_LE(m.meanAbs, 0.14) << mode << ": " << compare::describe(m);
    }
}

TEST_F(PunctualLights, MustFailTwinOnlyTheFirstLightDrawn) {
    std::vector<PunctualLight> lights = {directional({0.3f, 0.2f, -1.0f}, 0.8f), spotDown(1.0f, 0.1f, 0.5f, 1.5f)};
    auto m = versusOracle(false, "normalmap-tangent", {lights[0]}, lights, "first-light-only", Tonemap::KhrPbrNeutral);
    EXPECT_GT(m.meanAbs, 0.14) << compare::describe(m); // measured 6.3
}

} // namespace wrinkle::test
