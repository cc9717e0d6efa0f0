// glTF 2.0 §3.9 materials as the spec defines them, on a hand-written quad against the CPU oracle: a
// metallic-roughness texture whose halves differ (each half matches the oracle with that half's values),
// occlusion strength 1 and 0, emission alone through the tone map (KHR_materials_emissive_strength; the factor,
// and an emissive texture with two halves), KHR_materials_unlit under a light. Each has a must-fail twin running
// the old rule (averaged metallic-roughness), strength 0, no tone map, or the material without unlit.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "request/render_request.h"
#include "compare/metrics.h"
#include "core/reference_renderer.h"
#include "core/srgb.h"
#include "core/tonemap.h"
#include "gpu/gpu_fixture.h"
#include "io/image_io.h"
#include "support/gltf_quad.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

constexpr int kSize = 96;
using Json = GltfBuilder::Json;
const glm::vec3 kBase{0.8f, 0.6f, 0.4f};
const glm::vec3 kEye{0.0f, 0.0f, 3.0f};
const char* kLight = "point pos=0.4,0.6,1.2 color=1,1,1 intensity=2";

// The quad of support/gltf_quad.h with `material` over the test's base colour.
std::filesystem::path quadWith(const std::filesystem::path& dir, Json material, const std::vector<Image8>& images) {
    material["pbrMetallicRoughness"]["baseColorFactor"] = {kBase.r, kBase.g, kBase.b, 1.0};
    return writeQuadFile(dir, material, images);
}

Image8 solid(int width, int height, std::function<glm::u8vec4(int x)> texel) {
    Image8 image(width, height, 4, 255);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 4; ++c) image.at(x, y, c) = texel(x)[c];
    return image;
}

ReferenceView oracle(Material m, float ambient) {
    ReferenceView view;
    view.camera.eye = kEye;
    view.width = view.height = kSize;
    view.brdf = Brdf::CookTorrance;
    view.tonemap = Tonemap::KhrPbrNeutral;
    view.material = m;
    view.light.ambient = glm::vec3(ambient);
    PunctualLight l;
    l.type = LightType::Point;
    l.position = {0.4f, 0.6f, 1.2f};
    l.intensity = 2.0f;
    view.lights = {l};
    return view;
}

// Pixels whose x lies in [x0, x1), the quad's interior only.
compare::Metrics band(const Image8& expected, const Image8& actual, int x0, int x1) {
    compare::Mask mask = compare::interiorMask(expected, actual, 1);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            if (x < x0 || x >= x1) mask[std::size_t(y) * kSize + std::size_t(x)] = false;
    return compare::compareImages(expected, actual, mask);
}

} // namespace

class GltfMaterials : public GpuTest {
  public:
    Image8 drawQuad(const std::filesystem::path& file, std::vector<std::string> extra) { return draw(file, extra); }

  protected:
    Image8 draw(const std::filesystem::path& file, std::vector<std::string> extra) {
        std::vector<std::string> argv = {"--scene", file.string(), "--mode", "fragment", "--size",
                                         std::to_string(kSize) + "x" + std::to_string(kSize), "--eye", "0,0,3",
                                         "--target", "0,0,0", "--fov", "40"};
        argv.insert(argv.end(), extra.begin(), extra.end());
        request::Args args(argv, request::renderSwitchNames(), request::renderOptionNames());
        request::RenderRequest request = request::parseRenderRequest(args);
        return render(request.scene, request.settings, kSize, kSize);
    }

    // Left half rough dielectric (G 230, B 0), right half smooth metal (G 51, B 255); factors 1.
    std::pair<compare::Metrics, compare::Metrics> metallicRoughnessHalves(const std::string& rule) {
        auto dir = outputDir("GltfMaterials-mr-" + rule);
        Image8 mr = solid(64, 64, [](int x) { return x < 32 ? glm::u8vec4(0, 230, 0, 255) : glm::u8vec4(0, 51, 255, 255); });
        Json material = {{"pbrMetallicRoughness", {{"metallicFactor", 1.0}, {"roughnessFactor", 1.0},
                                                   {"metallicRoughnessTexture", {{"index", 0}}}}}};
        Image8 gpu = draw(quadWith(dir, material, {mr}), {"--lights", kLight, "--metallic-roughness", rule});
        Material rough, metal;
        rough.baseColor = metal.baseColor = kBase;
        rough.metallic = 0.0f, rough.roughness = 230.0f / 255.0f;
        metal.metallic = 1.0f, metal.roughness = 51.0f / 255.0f;
        Image8 left = encodeSrgb8(renderReferenceQuad(oracle(rough, 0.03f), {}));
        Image8 right = encodeSrgb8(renderReferenceQuad(oracle(metal, 0.03f), {}));
        io::writeImage(dir / "gpu.png", gpu);
        auto l = band(left, gpu, 0, kSize / 2 - 3), r = band(right, gpu, kSize / 2 + 3, kSize);
        std::printf("metallic-roughness %s: left %s\n  right %s\n", rule.c_str(), compare::describe(l).c_str(),
                    compare::describe(r).c_str());
        return {l, r};
    }

    // A uniform occlusion texel R = 64 (0.25), lit by ambient alone.
    Image8 occluded(const std::string& name, double strength) {
        Image8 ao = solid(8, 8, [](int) { return glm::u8vec4(64, 64, 64, 255); });
        Json material = {{"occlusionTexture", {{"index", 0}, {"strength", strength}}},
                         {"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 0.5}}}};
        return draw(quadWith(outputDir("GltfMaterials-" + name), material, {ao}),
                    {"--intensity", "0", "--ambient", "0.9", "--tonemap", "none"});
    }

    // Emission alone: black base, no light, no ambient; emissiveFactor (0.5, 0.25, 0.125) x strength 3.
    glm::vec3 emittedPixel(const std::string& tonemap) {
        Json material = {{"emissiveFactor", {0.5, 0.25, 0.125}},
                         {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 3.0}}}}}};
        auto dir = outputDir("GltfMaterials-emission-" + tonemap);
        Image8 gpu = draw(quadWith(dir, material, {}), {"--intensity", "0", "--ambient", "0", "--tonemap", tonemap});
        return {gpu.at(kSize / 2, kSize / 2, 0), gpu.at(kSize / 2, kSize / 2, 1), gpu.at(kSize / 2, kSize / 2, 2)};
    }
};

// Emission through an emissive texture whose halves differ, alone (black base, no light, no ambient): each half
// is emissiveFactor x strength x the texel decoded from sRGB, then tone mapped. Returns the largest channel
// difference in 8-bit steps over the interior of both halves, and the pixels compared.
static std::pair<float, long long> emissiveTextureError(GltfMaterials& test, const std::string& tonemap) {
    const glm::u8vec4 left(255, 128, 0, 255), right(64, 255, 200, 255);
    Image8 texture = solid(64, 64, [&](int x) { return x < 32 ? left : right; });
    const glm::vec3 factor(1.0f, 0.5f, 0.25f);
    const float strength = 2.0f;
    Json material = {{"emissiveFactor", {factor.r, factor.g, factor.b}},
                     {"emissiveTexture", {{"index", 0}}},
                     {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", strength}}}}},
                     {"pbrMetallicRoughness", {{"baseColorFactor", {0.0, 0.0, 0.0, 1.0}}}}};
    auto dir = outputDir("GltfMaterials-emissive-texture-" + tonemap);
    Image8 gpu = test.drawQuad(writeQuadFile(dir, material, {texture}),
                               {"--intensity", "0", "--ambient", "0", "--tonemap", tonemap});
    io::writeImage(dir / "gpu.png", gpu);
    auto expected = [&](glm::u8vec4 texel) {
        const glm::vec3 linear = factor * strength * srgbDecode(glm::vec3(texel) / 255.0f);
        return 255.0f * srgbEncode(toneMap(Tonemap::KhrPbrNeutral, 0.0f, linear));
    };
    const compare::Mask interior = compare::interiorMask(gpu, gpu, 1);
    float worst = 0.0f;
    long long pixels = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            if (!interior[std::size_t(y) * kSize + std::size_t(x)] || std::abs(x - kSize / 2) < 3) continue;
            const glm::vec3 want = expected(x < kSize / 2 ? left : right);
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(float(gpu.at(x, y, c)) - want[c]));
            ++pixels;
        }
    std::printf("emissive texture, tone map %s: worst %.2f steps over %lld pixels\n", tonemap.c_str(), worst, pixels);
    return {worst, pixels};
}

TEST_F(GltfMaterials, MetallicRoughnessTextureHalvesMatchTheOraclePerHalf) {
    auto [left, right] = metallicRoughnessHalves("per-texel");
    // Measured 0.100 (left) and 0.062 (right) mean, max 1: bound 2x the larger.
    EXPECT_LE(left.meanAbs, 0.2) << compare::describe(left);
    EXPECT_LE(right.meanAbs, 0.2) << compare::describe(right);
    EXPECT_GT(left.pixels, kSize * kSize / 4);
    EXPECT_GT(right.pixels, kSize * kSize / 4);
}

TEST_F(GltfMaterials, MustFailTwinMetallicRoughnessAveraged) {
    auto [left, right] = metallicRoughnessHalves("averaged");
    EXPECT_GT(std::max(left.meanAbs, right.meanAbs), 0.2); // measured 21 and 52
}

TEST_F(GltfMaterials, OcclusionStrengthOneDarkensTheAmbientAndZeroDoesNot) {
    Image8 full = occluded("ao-1", 1.0), none = occluded("ao-0", 0.0);
    Material m;
    m.baseColor = kBase;
    m.metallic = 0.0f, m.roughness = 0.5f;
    ReferenceView view = oracle(m, 0.9f * (64.0f / 255.0f));
    view.tonemap = Tonemap::None;
    view.lights[0].intensity = 0.0f;
    Image8 expectedFull = encodeSrgb8(renderReferenceQuad(view, {}));
    view.light.ambient = glm::vec3(0.9f);
    Image8 expectedNone = encodeSrgb8(renderReferenceQuad(view, {}));
    auto f = band(expectedFull, full, 0, kSize), n = band(expectedNone, none, 0, kSize);
    std::printf("occlusion 1: %s\nocclusion 0: %s\n", compare::describe(f).c_str(), compare::describe(n).c_str());
    // Measured 0 and 0.33 mean (constant colours; one channel one step apart at 0): bound half a step.
    EXPECT_LE(f.meanAbs, 0.5) << compare::describe(f);
    EXPECT_LE(n.meanAbs, 0.5) << compare::describe(n);
    EXPECT_GT(f.pixels, kSize * kSize / 2);
    // The twin: strength 0 is the occlusion ignored, and misses the occluded oracle.
    auto twin = band(expectedFull, none, 0, kSize);
    EXPECT_GT(twin.meanAbs, 0.5) << compare::describe(twin);
}

TEST_F(GltfMaterials, EmissionAloneIsItsColourAfterTheToneMap) {
    const glm::vec3 expected = toneMap(Tonemap::KhrPbrNeutral, 0.0f, glm::vec3(1.5f, 0.75f, 0.375f));
    glm::vec3 bytes = emittedPixel("khr-pbr-neutral");
    for (int c = 0; c < 3; ++c) {
        const float want = float(toUnorm8(srgbEncode(expected[c])));
        EXPECT_NEAR(bytes[c], want, 1.0f) << "channel " << c; // measured 0 steps apart
    }
}

TEST_F(GltfMaterials, MustFailTwinEmissionWithoutTheToneMap) {
    const glm::vec3 expected = toneMap(Tonemap::KhrPbrNeutral, 0.0f, glm::vec3(1.5f, 0.75f, 0.375f));
    glm::vec3 bytes = emittedPixel("none");
    float worst = 0.0f;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(bytes[c] - float(toUnorm8(srgbEncode(expected[c])))));
    EXPECT_GT(worst, 1.0f);
}


TEST_F(GltfMaterials, EmissiveTextureAloneIsItsColourAfterTheToneMap) {
    auto [worst, pixels] = emissiveTextureError(*this, "khr-pbr-neutral");
    EXPECT_LE(worst, 1.0f); // measured 0.50 steps (the expected value unrounded); bound one step
    EXPECT_GT(pixels, kSize * kSize / 2);
}

TEST_F(GltfMaterials, MustFailTwinEmissiveTextureWithoutTheToneMap) {
    EXPECT_GT(emissiveTextureError(*this, "none").first, 1.0f); // measured 100.8 steps
}

// KHR_materials_unlit: the base colour is the result, whatever the light; tone map none, so the pixel is the
// factor encoded. The twin is the same material without the extension, lit by the same light.
static float unlitError(GltfMaterials& test, bool unlit) {
    Json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {kBase.r, kBase.g, kBase.b, 1.0}},
                                               {"metallicFactor", 0.0}, {"roughnessFactor", 0.5}}}};
    if (unlit) material["extensions"] = {{"KHR_materials_unlit", Json::object()}};
    auto dir = outputDir(std::string("GltfMaterials-") + (unlit ? "unlit" : "lit"));
    Image8 gpu = test.drawQuad(writeQuadFile(dir, material, {}), {"--lights", kLight, "--tonemap", "none"});
    io::writeImage(dir / "gpu.png", gpu);
    const glm::vec3 want = 255.0f * srgbEncode(kBase);
    const compare::Mask interior = compare::interiorMask(gpu, gpu, 1);
    float worst = 0.0f;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            if (interior[std::size_t(y) * kSize + std::size_t(x)])
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(float(gpu.at(x, y, c)) - want[c]));
    std::printf("%s: worst %.2f steps off the base colour over %lld pixels\n", unlit ? "unlit" : "lit", worst,
                compare::count(interior));
    EXPECT_GT(compare::count(interior), kSize * kSize / 2);
    return worst;
}

TEST_F(GltfMaterials, UnlitIsItsBaseColourUnderAnyLight) {
    EXPECT_LE(unlitError(*this, true), 1.0f); // measured 0.42 steps; bound one step
}

TEST_F(GltfMaterials, MustFailTwinTheSameMaterialLit) {
    EXPECT_GT(unlitError(*this, false), 1.0f); // measured 158.1 steps
}

} // namespace wrinkle::test
