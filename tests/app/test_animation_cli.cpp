// `wrinkle render --animation/--time` through the real binary on the Khronos Fox (skinned, 24 joints,
// three animations): every animation renders at several times without a warning about skins or
// animations, a time renders byte-identically twice, and different times of one animation differ.
#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "io/image_io.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

std::string foxRender(const std::string& flags, const std::filesystem::path& out) {
    return "render --scene " + quoted(sharedAsset("Khronos_Fox/Fox.gltf")) + " --mode fragment --size 96x96 --eye 260,70,-10 --target 0,35,-10 " + flags +
           " -o " + quoted(out);
}

TEST(AnimationCli, FoxRendersEveryAnimationDeterministically) {
    auto dir = outputDir("AnimationCliFox");
    Image8 previous;
    for (const char* animation : {"Survey", "Walk", "Run"})
        for (const char* time : {"0.3", "0.8"}) {
            SCOPED_TRACE(std::string(animation) + " " + time);
            auto path = dir / (std::string(animation) + "-" + time + ".png");
            CliRun run = runWrinkle(foxRender(std::string("--animation ") + animation + " --time " + time, path));
            ASSERT_EQ(run.code, 0) << run.output;
            EXPECT_EQ(run.output.find("ignored"), std::string::npos) << run.output;
            Image8 image = io::readImage8(path);
            // The fox seen from its side: measured 1111-1291 of 9216 pixels over these poses.
            EXPECT_GT(compare::count(compare::foregroundMask(image)), 950);
            if (!previous.empty()) {
                compare::Metrics moved = compare::compareImages(previous, image);
                EXPECT_GT(moved.meanAbs, 0.3) << "the pose did not change: " << compare::describe(moved);
            }
            previous = image;
        }
    auto again = dir / "Run-0.8-again.png";
    ASSERT_EQ(runWrinkle(foxRender("--animation Run --time 0.8", again)).code, 0);
    EXPECT_EQ(readBytes(again), readBytes(dir / "Run-0.8.png"));
}

TEST(AnimationCli, UnknownAnimationIsOneLineAndWritesNothing) {
    auto dir = outputDir("AnimationCliUnknown");
    CliRun run = runWrinkle(foxRender("--animation Dance", dir / "x.png"));
    EXPECT_EQ(run.code, 1) << run.output;
    EXPECT_NE(run.output.find("Fox.gltf: no animation 'Dance'; it has 0 'Survey', 1 'Walk', 2 'Run'"),
              std::string::npos)
        << run.output;
    EXPECT_TRUE(filesIn(dir).empty());
}

} // namespace
} // namespace wrinkle::test
