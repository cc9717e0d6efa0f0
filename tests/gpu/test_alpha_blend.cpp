// glTF 2.0 §3.9.4 alphaMode BLEND: "the rendered output is combined with the background using the normal
// painting operation (i.e. the Porter and Duff over operator)". Two half-transparent unlit quads overlap; in
// either file order the overlap must be the far one over the background, then the near one over that, worked
// out here by hand from the over operator. The twin draws them in the file's order (--blend-order file) with
// the near one first: the far one then lands on top.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/srgb.h"
#include "gpu/gpu_fixture.h"
#include "io/image_io.h"
#include "shading_constants.h"
#include "support/gltf_builder.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

constexpr int kSize = 96;
using Json = GltfBuilder::Json;
const glm::vec4 kFar{0.8f, 0.1f, 0.1f, 0.5f};   // linear RGBA, the quad at z = 0
const glm::vec4 kNear{0.1f, 0.2f, 0.9f, 0.6f};  // the quad at z = 0.5, shifted up and right

// Two unit quads scaled by 2 (far: [-1, 1]^2 at z = 0; near: [-0.5, 1.5]^2 at z = 0.5), each its own mesh,
// material (unlit, BLEND) and node; `nearFirst` puts the near one first in every list.
std::filesystem::path twoQuads(const std::filesystem::path& dir, bool nearFirst) {
    QuadData q;
    GltfBuilder b;
    Json attributes = {{"POSITION", b.floats(q.positions, "VEC3")}, {"NORMAL", b.floats(q.normals, "VEC3")},
                       {"TEXCOORD_0", b.floats(q.uvs, "VEC2")}};
    const int indices = b.add(q.indices, 5125, "SCALAR");
    b.doc()["materials"] = Json::array();
    std::vector<int> nodes;
    for (int k = 0; k < 2; ++k) {
        const bool isNear = (k == 0) == nearFirst;
        const glm::vec4 c = isNear ? kNear : kFar;
        b.doc()["materials"].push_back({{"alphaMode", "BLEND"},
                                        {"pbrMetallicRoughness", {{"baseColorFactor", {c.r, c.g, c.b, c.a}}}},
                                        {"extensions", {{"KHR_materials_unlit", Json::object()}}}});
        Json primitive = GltfBuilder::primitive(attributes, indices);
        primitive["material"] = k;
        const int mesh = b.mesh({primitive});
        const double offset = isNear ? -0.5 : -1.0, z = isNear ? 0.5 : 0.0;
        nodes.push_back(b.node({{"mesh", mesh}, {"translation", {offset, offset, z}}, {"scale", {2.0, 2.0, 2.0}}}));
    }
    b.scene(nodes);
    return b.write(dir, nearFirst ? "near-first" : "far-first");
}

// The over operator, by hand: C = a_n N + (1 - a_n) (a_f F + (1 - a_f) background), in linear light, encoded.
glm::vec3 expectedOverlap() {
    const glm::vec3 background(WRINKLE_BACKGROUND_R, WRINKLE_BACKGROUND_G, WRINKLE_BACKGROUND_B);
    const glm::vec3 far = kFar.a * glm::vec3(kFar) + (1.0f - kFar.a) * background;
    const glm::vec3 both = kNear.a * glm::vec3(kNear) + (1.0f - kNear.a) * far;
    return 255.0f * srgbEncode(both);
}

} // namespace

class AlphaBlend : public GpuTest {
  protected:
    // The largest channel difference from the hand-worked overlap over the 11 x 11 pixels at the image centre
    // (inside both quads), in 8-bit steps.
    float overlapError(bool nearFirst, const std::string& order) {
        auto dir = outputDir("AlphaBlend-" + std::string(nearFirst ? "near-first-" : "far-first-") + order);
        Image8 image = renderFlags({"--scene", twoQuads(dir, nearFirst).string(), "--mode", "fragment", "--size",
                                    std::to_string(kSize) + "x" + std::to_string(kSize), "--eye", "0,0,3", "--target",
                                    "0,0,0", "--fov", "40", "--tonemap", "none", "--blend-order", order},
                                   kSize);
        io::writeImage(dir / "image.png", image);
        const glm::vec3 expected = expectedOverlap();
        float worst = 0.0f;
        for (int y = kSize / 2 - 5; y <= kSize / 2 + 5; ++y)
            for (int x = kSize / 2 - 5; x <= kSize / 2 + 5; ++x)
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(float(image.at(x, y, c)) - expected[c]));
        std::printf("%s, %s: centre (%d, %d, %d), expected (%.1f, %.1f, %.1f), worst %.2f\n",
                    nearFirst ? "near first" : "far first", order.c_str(), image.at(kSize / 2, kSize / 2, 0),
                    image.at(kSize / 2, kSize / 2, 1), image.at(kSize / 2, kSize / 2, 2), expected.r, expected.g,
                    expected.b, worst);
        return worst;
    }
};

TEST_F(AlphaBlend, OverlapIsTheOverOperatorInEitherFileOrder) {
    // Measured worst 0.21 steps in both orders (the target's 8-bit rounding); bound one step.
    EXPECT_LE(overlapError(false, "back-to-front"), 1.0f);
    EXPECT_LE(overlapError(true, "back-to-front"), 1.0f);
}

TEST_F(AlphaBlend, MustFailTwinFileOrderDrawsTheFarQuadOverTheNearOne) {
    EXPECT_GT(overlapError(true, "file"), 1.0f); // measured 45.8 steps
}

} // namespace wrinkle::test
