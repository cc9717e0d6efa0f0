// Khronos NormalTangentTest and NormalTangentMirrorTest (CC-BY 4.0, Ed Mackey / Analytical Graphics, Inc.):
// every flat normal-mapped cell must shade like the real hemisphere beside it. Rendered straight on,
// from far away with a narrow lens and a far light, so both cells of a pair see the same L and V.
#include <algorithm>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "request/render_request.h"
#include "core/error.h"
#include "gpu/gltf_cells.h"
#include "gpu/gpu_fixture.h"
#include "io/image_io.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

constexpr int kSize = 768;

struct PairReport {
    double worstMean = 0.0; // mean abs difference (8-bit units) inside the worst pair's cells
    std::string worstPair;
    int pairs = 0;
};

class GltfPairs : public GpuTest {
  protected:
    // Renders `file` and measures every cell pair; `extra` are further render flags.
    PairReport measure(const std::string& file, const std::string& name, std::vector<std::string> extra) {
        const auto path = sharedAsset(file);
        io::GltfLoadOptions options;
        options.regenerateTangents = std::find(extra.begin(), extra.end(), "--regenerate-tangents") != extra.end();
        io::GltfScene gltf = io::loadGltf(path, options);
        std::vector<CellPair> pairs = findCellPairs(gltf);
        glm::vec3 centre = (gltf.boundsMin + gltf.boundsMax) * 0.5f;
        float span = std::max(gltf.boundsMax.x - gltf.boundsMin.x, gltf.boundsMax.y - gltf.boundsMin.y) * 1.1f;
        constexpr float kDistance = 40.0f;
        float fov = glm::degrees(2.0f * std::atan(span * 0.5f / kDistance));
        auto vec = [](glm::vec3 v) {
            return std::to_string(v.x) + "," + std::to_string(v.y) + "," + std::to_string(v.z);
        };
        std::vector<std::string> argv = {"--scene", path.string(), "--mode", "normalmap-tangent", "--size",
                                         std::to_string(kSize) + "x" + std::to_string(kSize), "--eye",
                                         vec(centre + glm::vec3(0, 0, kDistance)), "--target", vec(centre),
                                         "--fov", std::to_string(fov), "--light", vec(centre + glm::vec3(30, 40, 50))};
        argv.insert(argv.end(), extra.begin(), extra.end());
        request::Args args(argv, request::renderSwitchNames(), request::renderOptionNames());
        request::RenderRequest request = request::parseRenderRequest(args);
        Image8 image = render(request.scene, request.settings, kSize, kSize);
        io::writeImage(outputDir("GltfPairs-" + name) / "render.png", image);

        const glm::mat4 viewProjection = request.scene.camera.viewProjection(1.0f);
        auto toPixel = [&](glm::vec3 world) {
            glm::vec4 clip = viewProjection * glm::vec4(world, 1.0f);
            return (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * float(kSize); // Vulkan: +y is down already
        };
        PairReport report;
        for (const CellPair& pair : pairs) {
            glm::vec2 a = toPixel(pair.geometry.centre()), b = toPixel(pair.mapped.centre());
            glm::vec2 corner = toPixel(pair.geometry.hi);
            // The hemisphere's disc, its rim left out; the plates' corners carry uv-orientation arrows
            // that differ from cell to cell on purpose.
            const float radius = std::abs(corner.x - a.x) * 0.5f;
            const glm::ivec2 offset = glm::ivec2(glm::round(b - a));
            double sum = 0.0;
            int count = 0;
            for (int y = int(a.y - radius); y <= int(a.y + radius); ++y)
                for (int x = int(a.x - radius); x <= int(a.x + radius); ++x) {
                    if (glm::length(glm::vec2(float(x) + 0.5f, float(y) + 0.5f) - a) > radius) continue;
                    for (int c = 0; c < 3; ++c, ++count)
                        sum += std::abs(int(image.at(x, y, c)) - int(image.at(x + offset.x, y + offset.y, c)));
                }
            double mean = sum / std::max(count, 1);
            ++report.pairs;
            if (mean >= report.worstMean) {
                report.worstMean = mean;
                char where[96];
                std::snprintf(where, sizeof where, "geometry (%.2f, %.2f) vs mapped (%.2f, %.2f)", pair.geometry.centre().x,
                              pair.geometry.centre().y, pair.mapped.centre().x, pair.mapped.centre().y);
                report.worstPair = where;
            }
        }
        std::printf("%s: %d pairs, worst %s: mean |diff| %.2f/255\n", name.c_str(), report.pairs,
                    report.worstPair.c_str(), report.worstMean);
        RecordProperty(name + "_worst_mean", std::to_string(report.worstMean));
        return report;
    }
};

constexpr const char* kTangentTest = "NormalTangentTest/NormalTangentTest.glb";
constexpr const char* kMirrorTest = "NormalTangentMirrorTest/NormalTangentMirrorTest.glb";
// Measured worst pairs 2.7-4.7/255 (the hemisphere is 261 vertices of interpolated normals, the map 8-bit
// texels); the must-fail twins measure 75/255.
constexpr double kPairTolerance = 6.0;

TEST_F(GltfPairs, GeneratedTangentsShadeEveryPairAlike) {
    for (const char* brdf : {"blinn-phong", "cook-torrance"}) {
        PairReport r = measure(kTangentTest, std::string("tangent-test-") + brdf, {"--brdf", brdf});
        EXPECT_EQ(r.pairs, 15);
        EXPECT_LT(r.worstMean, kPairTolerance) << brdf << ": worst pair " << r.worstPair;
    }
}

TEST_F(GltfPairs, MustFailTwinFlippedGreenBreaksThePairs) {
    PairReport r = measure(kTangentTest, "tangent-test-flip-green", {"--variant", "flip-green"});
    EXPECT_EQ(r.pairs, 15) << "the twin found other cells: it compares nothing";
    EXPECT_GT(r.worstMean, 5.0 * kPairTolerance);
}

TEST_F(GltfPairs, MirrorTestWithSuppliedAndWithRegeneratedTangents) {
    PairReport supplied = measure(kMirrorTest, "mirror-test-supplied", {});
    EXPECT_EQ(supplied.pairs, 30);
    EXPECT_LT(supplied.worstMean, kPairTolerance) << "worst pair " << supplied.worstPair;
    PairReport ours = measure(kMirrorTest, "mirror-test-regenerated", {"--regenerate-tangents"});
    EXPECT_EQ(ours.pairs, 30);
    EXPECT_LT(ours.worstMean, kPairTolerance) << "worst pair " << ours.worstPair;
}

TEST_F(GltfPairs, MustFailTwinIgnoringHandednessBreaksTheMirroredPairs) {
    PairReport r = measure(kMirrorTest, "mirror-test-ignore-handedness", {"--variant", "ignore-handedness"});
    EXPECT_EQ(r.pairs, 30) << "the twin found other cells: it compares nothing";
    EXPECT_GT(r.worstMean, 5.0 * kPairTolerance);
}

} // namespace
} // namespace wrinkle::test
