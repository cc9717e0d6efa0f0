// Render-level check of the MikkTSpace builder (core/mikktspace.h): a model drawn with the tangents our
// builder makes from its input must look like the same model drawn with the tangents the reference
// implementation wrote (../shared/assets/mikktspace_reference, loaded as supplied), with
// `--mode normalmap-tangent`, through the real render path (lavapipe). The must-fail twin draws the input
// with the per-vertex average builder, the default before, which the reference's frames tell apart.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "gpu/gpu_fixture.h"
#include "io/image_io.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

constexpr int kSize = 256;

class MikkTSpaceRender : public GpuTest {
  protected:
    std::filesystem::path out_ = outputDir("MikkTSpaceRender");

    Image8 draw(const std::string& file, std::vector<std::string> extra, const std::string& name) {
        std::vector<std::string> argv = {"--scene", sharedAsset("mikktspace_reference/" + file).string(), "--mode",
                                         "normalmap-tangent", "--size", std::to_string(kSize) + "x" + std::to_string(kSize)};
        argv.insert(argv.end(), extra.begin(), extra.end());
        Image8 image = renderFlags(argv, kSize);
        io::writeImage(out_ / (name + ".png"), image);
        return image;
    }
};

struct Case {
    const char* name;
    const char* label;
    std::vector<std::string> view; // camera and light flags
    double perVertexMeanAtLeast;   // the per-vertex twin's measured mean difference with a margin; 0: none
};

// Measured (lavapipe, 256x256, mean |difference| in 8-bit steps over the object's pixels): ours against
// the reference's tangents 0 (max 1) on every view. The flip-green twin 8.7 to 26.7. The per-vertex twin:
// 17.0 at the fan apexes, 8.7 on the plane wound against its normals (seen from below, the light above:
// only there are its bumps lit); elsewhere it differs at a handful of vertices only (displaced_sphere:
// 0.001), so there the flip-green twin alone shows that the comparison sees frames.
const Case kCases[] = {
    {"fan_apex", "fan_apex", {}, 8.0},
    {"normals_against_winding", "normals_against_winding-above", {"--eye", "2.5,13,3", "--target", "2.5,0,0", "--light", "2.5,8,4"}, 0.0},
    {"normals_against_winding", "normals_against_winding-below", {"--eye", "2.5,-13,3", "--target", "2.5,0,0", "--light", "2.5,8,4"}, 4.0},
    {"displaced_sphere", "displaced_sphere", {}, 0.0},
};

std::vector<std::string> plus(std::vector<std::string> flags, std::initializer_list<const char*> more) {
    flags.insert(flags.end(), more.begin(), more.end());
    return flags;
}

TEST_F(MikkTSpaceRender, GeneratedTangentsDrawWhatTheReferenceTangentsDraw) {
    for (const Case& c : kCases) {
        const std::string name = c.name, label = c.label;
        const Image8 reference = draw(name + "_mikktspace.glb", c.view, label + "-reference");
        const Image8 ours = draw(name + "_input.glb", c.view, label + "-ours");
        const compare::Mask object = compare::foregroundMask(reference);
        ASSERT_GT(compare::count(object), kSize * kSize / 50) << label; // measured 4.6 % (fan_apex) to 22 %
        const compare::Metrics same = compare::compareImages(reference, ours, object);
        std::printf("%s: ours %s\n", c.label, compare::describe(same).c_str());
        EXPECT_LE(same.maxAbs, 2.0) << label; // one rounding of a frame's last bit may move a texel
        EXPECT_LT(same.meanAbs, 0.01) << label;
        // Must-fail twin: our tangents drawn with the normal map's green flipped, i.e. every handedness turned.
        const compare::Metrics flipped =
            compare::compareImages(reference, draw(name + "_input.glb", plus(c.view, {"--variant", "flip-green"}), label + "-flip-green"), object);
        std::printf("  flip-green twin %s\n", compare::describe(flipped).c_str());
        EXPECT_GT(flipped.meanAbs, 4.0) << label;
        if (c.perVertexMeanAtLeast == 0.0) continue;
        // Must-fail twin: the per-vertex average builder, the default before MikkTSpace.
        const compare::Metrics other =
            compare::compareImages(reference, draw(name + "_input.glb", plus(c.view, {"--tangents", "per-vertex"}), label + "-per-vertex"), object);
        std::printf("  per-vertex twin %s\n", compare::describe(other).c_str());
        EXPECT_GT(other.meanAbs, c.perVertexMeanAtLeast) << label;
    }
}

} // namespace
} // namespace wrinkle::test
