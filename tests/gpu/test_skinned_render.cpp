// The animation issue's claim through the real render path (lavapipe): a normal-mapped strip skinned to two
// bones and bent 90 degrees by its animation is lit exactly like the same strip modelled bent — its
// tangent frames move with the surface (skinning.h: T by M, N by M^-T, w kept). The must-fail twin runs the
// loader with tangents left in the bind pose (--unskinned-tangents), the classic bug.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "core/procedural_textures.h"
#include "gpu/gpu_fixture.h"
#include "io/image_io.h"
#include "support/gltf_rig_files.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

using compare::compareImages;
using compare::describe;
using compare::Metrics;

constexpr int kSize = 160;

class SkinnedRender : public GpuTest {
  protected:
    std::filesystem::path out_ =
        outputDir(std::string("SkinnedRender_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());

    Image8 draw(const std::filesystem::path& file, std::vector<std::string> extra, const std::string& name) {
        std::filesystem::path normalMap = out_ / "rivets-normal.png";
        if (!std::filesystem::exists(normalMap)) io::writeImage(normalMap, makePatternNormalMap(Pattern::Rivets, 128, 4.0f));
        std::vector<std::string> argv = {"--scene", file.string(), "--mode", "normalmap-tangent", "--normal",
                                         normalMap.string(), "--eye", "3.2,1.6,3.4", "--target", "1,0,-0.4",
                                         "--light", "4,3,2", "--size", std::to_string(kSize) + "x" + std::to_string(kSize)};
        argv.insert(argv.end(), extra.begin(), extra.end());
        Image8 image = renderFlags(argv, kSize);
        io::writeImage(out_ / (name + ".png"), image);
        return image;
    }
};

// Measured (lavapipe, 160x160, 8-bit steps over the strip's 2726 pixels): skinned vs modelled 0.000 mean,
// max 1 (the skinned vertices are the modelled ones to float rounding); the unskinned-tangents twin 5.75
// mean, max 140 (the bent half's bumps lit from the wrong side).
TEST_F(SkinnedRender, BentSkinIsLitLikeTheStripModelledBent) {
    auto skinned = writeTwoBoneStrip(out_, "strip", false, 9);
    auto modelled = writeStripModelledBent(out_, "strip-bent", 90.0f, 9);
    Image8 reference = draw(modelled, {}, "modelled");
    Image8 posed = draw(skinned, {"--animation", "bend", "--time", "1"}, "skinned");
    Image8 wrong = draw(skinned, {"--animation", "bend", "--time", "1", "--unskinned-tangents"}, "unskinned-tangents");
    compare::Mask strip = compare::foregroundMask(reference);
    ASSERT_GT(compare::count(strip), 2200); // the strip's pixels: measured 2726
    Metrics good = compareImages(reference, posed, strip);
    Metrics bad = compareImages(reference, wrong, strip);
    RecordProperty("skinned", describe(good));
    RecordProperty("unskinned_tangents", describe(bad));
    EXPECT_LE(good.meanAbs, 0.05) << describe(good);
    EXPECT_GT(bad.meanAbs, 4.0) << describe(bad);
}

// Time moves the pose: the rest pose (t = 0) and the bent one differ; the same time twice is byte-identical.
TEST_F(SkinnedRender, TimeMovesThePoseAndRepeatsExactly) {
    auto skinned = writeTwoBoneStrip(out_, "strip-time", true, 9);
    Image8 rest = draw(skinned, {"--animation", "bend", "--time", "0"}, "t0");
    Image8 half = draw(skinned, {"--animation", "bend", "--time", "0.5"}, "t05");
    Image8 again = draw(skinned, {"--animation", "bend", "--time", "0.5"}, "t05-again");
    EXPECT_EQ(half.pixels, again.pixels);
    Metrics moved = compareImages(rest, half);
    EXPECT_GT(moved.meanAbs, 1.0) << describe(moved);
}

} // namespace
} // namespace wrinkle::test
