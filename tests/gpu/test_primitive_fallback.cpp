// A primitive that cannot take the requested mode (no TEXCOORD_0 in a mode that samples textures) is drawn
// in the fallback mode with its geometric normal, the rest of the model in the requested one, and the model
// gets one warning naming it, instead of being refused. The twin compares the uv-less quad's pixels with
// a render in another mode (vertex), which must differ.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "request/render_request.h"
#include "compare/metrics.h"
#include "gpu/gpu_fixture.h"
#include "render/renderer.h"
#include "support/gltf_builder.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

constexpr int kWidth = 128, kHeight = 64;
using Json = GltfBuilder::Json;

// Two unit quads side by side (x in [-1.1, -0.1] and [0.1, 1.1]); the right one has no TEXCOORD_0.
std::filesystem::path twoQuads(const std::filesystem::path& dir) {
    QuadData q;
    GltfBuilder b;
    std::vector<float> left = q.positions, right = q.positions;
    for (std::size_t i = 0; i < left.size(); i += 3) left[i] -= 1.1f, right[i] += 0.1f;
    for (std::size_t i = 1; i < left.size(); i += 3) left[i] -= 0.5f, right[i] -= 0.5f;
    int normals = b.floats(q.normals, "VEC3"), indices = b.add(q.indices, 5125, "SCALAR");
    Json withUvs = {{"POSITION", b.floats(left, "VEC3")}, {"NORMAL", normals}, {"TEXCOORD_0", b.floats(q.uvs, "VEC2")}};
    Json withoutUvs = {{"POSITION", b.floats(right, "VEC3")}, {"NORMAL", normals}};
    b.mesh({GltfBuilder::primitive(withUvs, indices), GltfBuilder::primitive(withoutUvs, indices)});
    b.scene({b.node({{"mesh", 0}})});
    return b.write(dir, "two_quads");
}

std::vector<std::string> flags(const std::filesystem::path& file, const std::string& mode) {
    return {"--scene", file.string(), "--mode", mode, "--size", std::to_string(kWidth) + "x" + std::to_string(kHeight),
            "--eye", "0.3,0.2,2.2", "--target", "0,0,0", "--light", "0.5,0.8,1.5"};
}

} // namespace

class PrimitiveFallback : public GpuTest {
  protected:
    Image8 draw(const std::filesystem::path& file, const std::string& mode) {
        request::Args args(flags(file, mode), request::renderSwitchNames(), request::renderOptionNames());
        request::RenderRequest request = request::parseRenderRequest(args);
        return render(request.scene, request.settings, kWidth, kHeight);
    }
    // The right half of the image: the quad without uvs.
    static compare::Metrics rightHalf(const Image8& a, const Image8& b) {
        compare::Mask mask = compare::interiorMask(a, b, 1);
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth / 2 + 4; ++x) mask[std::size_t(y) * kWidth + std::size_t(x)] = 0;
        return compare::compareImages(a, b, mask);
    }
};

TEST_F(PrimitiveFallback, AUvLessPrimitiveIsDrawnInFragmentModeWithOneWarning) {
    auto file = twoQuads(outputDir("PrimitiveFallback"));
    std::string command;
    for (const std::string& f : flags(file, "normalmap-tangent")) command += " " + test::quoted(std::filesystem::path(f));
    CliRun run = runWrinkle("render" + command + " -o " + quoted(outputDir("PrimitiveFallback-cli") / "out.png"));
    EXPECT_EQ(run.code, 0) << run.output;
    std::size_t warnings = 0;
    for (std::size_t at = run.output.find("warning:"); at != std::string::npos; at = run.output.find("warning:", at + 1))
        ++warnings;
    EXPECT_EQ(warnings, 1u) << run.output;
    EXPECT_NE(run.output.find("mesh/primitive 0/1"), std::string::npos) << run.output;

    Image8 mixed = draw(file, "normalmap-tangent");
    Image8 fragment = draw(file, "fragment");
    auto m = rightHalf(fragment, mixed);
    std::printf("uv-less quad, normalmap-tangent vs fragment: %s\n", compare::describe(m).c_str());
    EXPECT_EQ(m.maxAbs, 0.0) << compare::describe(m); // measured 0: the same pipeline draws it
    EXPECT_GT(m.pixels, kWidth * kHeight / 8);
}

TEST_F(PrimitiveFallback, MustFailTwinTheQuadIsNotDrawnPerVertex) {
    auto file = twoQuads(outputDir("PrimitiveFallback-twin"));
    auto m = rightHalf(draw(file, "vertex"), draw(file, "normalmap-tangent"));
    EXPECT_GT(m.maxAbs, 0.0) << compare::describe(m);
    EXPECT_GT(m.pixels, kWidth * kHeight / 8);
}

} // namespace wrinkle::test
