// Slides "Bump Mapping", "Normal Mapping in object space / in tangent space": the three texture-space modes
// agree where the lecture says they must, and every wrong-way variant is caught by the same comparison.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "core/height_to_normal.h"
#include "core/procedural.h"
#include "core/procedural_textures.h"
#include "gpu/gpu_fixture.h"

namespace wrinkle::test {
namespace {

constexpr int kSize = 160;

render::Scene texturedScene(Mesh mesh, Pattern pattern, int textureSize = 256, float strength = 12.0f) {
    render::Scene scene;
    scene.camera.eye = {0.3f, 0.9f, 3.0f};
    scene.light.position = {2.0f, 3.0f, 4.0f};
    scene.light.intensity = 2.5f;
    render::SceneObject object;
    object.mesh = std::make_shared<Mesh>(std::move(mesh));
    object.material.baseColor = {0.7f, 0.7f, 0.7f};
    object.material.shininess = 24.0f;
    object.material.specular = 0.3f;
    object.maps.height = std::make_shared<ImageF>(makePatternHeight(pattern, textureSize));
    object.maps.normal = std::make_shared<Image8>(makePatternNormalMap(pattern, textureSize, strength));
    object.maps.heightStrength = strength;
    scene.objects.push_back(std::move(object));
    return scene;
}

// The normal map the converter bakes from the scene's own height map, as the renderer samples it (RGBA8).
std::shared_ptr<Image8> bakedNormalMap(const ImageF& height, float strength) {
    HeightToNormalOptions options;
    options.strength = strength;
    Image8 rgb = heightToNormal<std::uint8_t>(height, options);
    auto rgba = std::make_shared<Image8>(rgb.width, rgb.height, 4, 255);
    for (int y = 0; y < rgb.height; ++y)
        for (int x = 0; x < rgb.width; ++x)
            for (int c = 0; c < 3; ++c) rgba->at(x, y, c) = rgb.at(x, y, c);
    return rgba;
}

} // namespace

class TextureModes : public GpuTest {
  protected:
    compare::Metrics compareModes(const render::Scene& a, const render::DrawSettings& sa, const render::Scene& b,
                                  const render::DrawSettings& sb) {
        Image8 ia = render(a, sa, kSize, kSize), ib = render(b, sb, kSize, kSize);
        return compare::compareImages(ia, ib, compare::interiorMask(ia, ib, 1));
    }
};

TEST_F(TextureModes, ObjectAndTangentSpaceNormalMappingAgree) {
    for (bool torus : {false, true}) {
        render::Scene scene = texturedScene(torus ? makeTorus(192, 96) : makeUvSphere(192, 96), Pattern::Sine);
        for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
            auto m = compareModes(scene, {"normalmap-object", brdf, "none"}, scene, {"normalmap-tangent", brdf, "none"});
            RecordProperty(torus ? "torus_max" : "sphere_max", int(m.maxAbs));
            std::printf("object vs tangent, %s %s: %s\n", torus ? "torus" : "sphere", render::brdfName(brdf).c_str(),
                        compare::describe(m).c_str());
            // Measured 0.012-0.020 mean, max 1 (rounding where the two TBN paths differ in the last bit).
            EXPECT_LE(m.meanAbs, 0.04) << compare::describe(m);
            EXPECT_LE(m.maxAbs, 1.0) << compare::describe(m);
            EXPECT_GT(m.pixels, kSize * kSize / 2);
        }
    }
}

TEST_F(TextureModes, BumpFromHeightsAgreesWithTheBakedNormalMap) {
    for (Pattern pattern : {Pattern::Sine, Pattern::Rivets}) {
        render::Scene bump = texturedScene(makeUvSphere(192, 96), pattern);
        render::Scene baked = bump;
        baked.objects[0].maps.normal = bakedNormalMap(*bump.objects[0].maps.height, bump.objects[0].maps.heightStrength);
        for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
            auto m = compareModes(bump, {"bump", brdf, "none"}, baked, {"normalmap-tangent", brdf, "none"});
            std::printf("bump vs baked %s, %s: %s\n", toString(pattern).c_str(), render::brdfName(brdf).c_str(),
                        compare::describe(m).c_str());
            // Measured: sine 0.18-0.21, rivets 0.90-1.16 (the rivets' rims are sharper than one texel).
            EXPECT_LE(m.meanAbs, pattern == Pattern::Sine ? 0.35 : 1.6) << compare::describe(m);
            EXPECT_GT(m.pixels, kSize * kSize / 2);
        }
    }
}

TEST_F(TextureModes, EveryVariantDiffersMeasurablyFromTheCorrectMode) {
    // A light close to a quad of two triangles makes the per-vertex normalisation error large; mirrored UVs
    // make the handedness matter; everything else shows on the rivets.
    render::Scene sphere = texturedScene(makeUvSphere(24, 12), Pattern::Rivets);
    sphere.light.position = {0.6f, 0.8f, 1.6f};
    render::Scene closeLight = texturedScene(makePlane(1), Pattern::Sine, 256, 2.0f);
    closeLight.camera.eye = {0.0f, 0.0f, 3.0f};
    closeLight.light.position = {0.2f, 0.1f, 0.3f};
    render::Scene mirrored = texturedScene(makeMirroredStrip(16), Pattern::Rivets);
    mirrored.camera.eye = {0.0f, 0.0f, 3.2f};
    // Each variant's own floor, about 70 % of the smallest mean measured over its modes (lavapipe, 256-bit):
    const std::map<std::string, double> floors = {
        {"normalize-per-vertex", 5.0},   // measured 7.03-7.05
        {"no-fragment-normalize", 6.5},  // measured 9.37 (fragment) - 18.7 (bump)
        {"srgb-normalmap", 40.0},        // measured 56.8-57.2
        {"flip-green", 13.0},            // measured 18.2-20.1
        {"ignore-handedness", 10.0},     // measured 14.6-17.1
        {"no-offset-limit", 7.0},        // measured 10.6 (parallax)
        {"fixed-low-steps", 1.4},        // measured 1.99 (parallax-occlusion: the secant step hides most) - 6.13
        {"no-self-shadow", 6.0},         // measured 8.69
        {"unrotated-normal-frame", 14.0}, // measured 20.4 (normalmap-tangent) - 28.8 (parallax-steep), a quarter turn
    };
    // The unrotated frame only shows where a texture transform turns the normal map: a quarter turn here.
    render::Scene turned = sphere;
    for (render::SceneObject& object : turned.objects) object.maps.uvTransforms[1].rotation = 1.5707963f;
    for (const auto& variant : render::variants()) {
        bool tracedOnly = std::all_of(variant.modes.begin(), variant.modes.end(),
                                      [](const std::string& m) { return render::findMode(m).traced; });
        if (tracedOnly) continue; // the ray tracers' variants are the twins of test_ray_tracing.cpp
        // Only mips show it, and only through Toksvig's specular AA: test_specular_aa.cpp measures it on a distant map.
        if (variant.name == "renormalised-mips") continue;
        ASSERT_TRUE(floors.count(variant.name)) << "no floor for the new variant " << variant.name;
        double floor = floors.at(variant.name);
        const render::Scene& scene = variant.name == "ignore-handedness"        ? mirrored
                                     : variant.name == "normalize-per-vertex"   ? closeLight
                                     : variant.name == "unrotated-normal-frame" ? turned
                                                                                : sphere;
        for (const auto& mode : variant.modes) {
            if (render::findMode(mode).debugView) continue; // the debug views' twins are golden cases
            auto m = compareModes(scene, {mode, Brdf::BlinnPhong, "none"}, scene, {mode, Brdf::BlinnPhong, variant.name});
            std::printf("%s in %s: %s\n", variant.name.c_str(), mode.c_str(), compare::describe(m).c_str());
            EXPECT_GT(m.meanAbs, floor) << variant.name << " in " << mode << " is weaker than measured: "
                                        << compare::describe(m);
        }
    }
}

TEST_F(TextureModes, FlippedGreenLightsAnAsymmetricBumpFromBelow) {
    // The rivet quad exactly filling the image (4x4 rivets, 32 px cells), the light far above the image's
    // top edge: with green = +Y the upper half of every rivet faces the light and is brighter; a flipped
    // green channel reverses that.
    render::Scene scene = texturedScene(makePlane(1), Pattern::Rivets, 64, 24.0f);
    scene.camera.eye = {0.0f, 0.0f, 1.0f / std::tan(glm::radians(scene.camera.fovYDegrees / 2.0f))};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.light.position = {0.0f, 6.0f, 1.0f};
    scene.objects[0].material.specular = 0.0f;
    auto upperMinusLowerHalves = [&](const std::string& mode, const std::string& variant) {
        Image8 image = render(scene, {mode, Brdf::BlinnPhong, variant}, 128, 128);
        double upper = 0, lower = 0;
        for (int y = 0; y < 128; ++y)
            for (int x = 0; x < 128; ++x) (y % 32 < 16 ? upper : lower) += image.at(x, y, 1);
        return upper - lower;
    };
    for (const char* mode : {"bump", "normalmap-object", "normalmap-tangent"}) {
        double correct = upperMinusLowerHalves(mode, "none"), flipped = upperMinusLowerHalves(mode, "flip-green");
        EXPECT_GT(correct, 0.0) << mode << ": the rivets' upper halves must face the light";
        EXPECT_LT(flipped, 0.0) << mode << ": flip-green must light the rivets from below";
    }
}

} // namespace wrinkle::test
