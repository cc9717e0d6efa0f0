// The viewer plays an animated model (issue 21): the Khronos Fox's clips driven from the control file —
// `animation NAME`, `pause`, `time T` — give the picture `wrinkle render --animation NAME --time T` gives,
// and playing moves it. (A fixed camera: framing follows the bounds of the pose a scene was built at.) Zero validation messages (synchronization included) across the session.
#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "io/image_io.h"
#include "support/test_env.h"
#include "viewer/viewer_process.h"

namespace wrinkle::test {

namespace {
constexpr auto kPatience = std::chrono::seconds(60);

std::string foxView() {
    return " --scene " + quoted(sharedAsset("Khronos_Fox/Fox.gltf")) + " --mode fragment --size 160x120 --eye 260,70,-10 --target 0,35,-10 ";
}

compare::Metrics againstHeadless(const std::filesystem::path& dir, const std::string& flags,
                                 const std::filesystem::path& screenshot) {
    auto render = dir / ("headless" + std::to_string(std::hash<std::string>{}(flags)) + ".png");
    std::string out;
    EXPECT_EQ(runCommand(wrinkleBinary().string() + " render" + foxView() + flags + " -o " + render.string(), &out), 0)
        << out;
    return compare::compareImages(io::readImage8(render), io::readImage8(screenshot));
}
} // namespace

TEST(ViewerAnimation, ScrubbedFrameEqualsTheHeadlessRenderOfThatTime) {
    if (!haveXvfb()) FAIL() << "xvfb-run is missing: apt-get install xvfb (scripts/setup.sh does)";
    auto dir = outputDir("ViewerAnimationFox");
    ViewerProcess viewer(dir, foxView() + "--dt 0.05");
    ASSERT_TRUE(viewer.command("frames 3", kPatience)) << viewer.output(); // playing the first clip
    for (const char* line : {"animation Walk", "pause", "time 0.4", "frames 2"})
        ASSERT_TRUE(viewer.command(line, kPatience)) << line << ":\n" << viewer.output();
    ASSERT_TRUE(viewer.command("screenshot " + (dir / "walk-0.4.png").string(), kPatience)) << viewer.output();
    ASSERT_TRUE(viewer.command("play", kPatience)) << viewer.output();
    ASSERT_TRUE(viewer.command("frames 4", kPatience)) << viewer.output(); // 4 x 0.05 s on
    ASSERT_TRUE(viewer.command("screenshot " + (dir / "walk-later.png").string(), kPatience)) << viewer.output();
    std::size_t mark = viewer.output().size();
    ASSERT_TRUE(viewer.command("animation Dance", kPatience)) << viewer.output();
    EXPECT_NE(viewer.output().find("no animation 'Dance'", mark), std::string::npos) << viewer.output().substr(mark);
    ASSERT_TRUE(viewer.command("quit", kPatience)) << viewer.output();
    EXPECT_EQ(viewer.wait(), 0) << viewer.output(); // 1 on any validation message

    // Measured: 0.0 mean, 0 max against the headless render of the same time (the same pose code).
    auto paused = againstHeadless(dir, "--animation Walk --time 0.4", dir / "walk-0.4.png");
    EXPECT_LE(paused.meanAbs, 0.05) << compare::describe(paused);
    // The twins: a later frame of the clip is another picture, and so is the rest pose.
    auto later = againstHeadless(dir, "--animation Walk --time 0.4", dir / "walk-later.png");
    EXPECT_GT(later.meanAbs, 0.3) << compare::describe(later);
    auto rest = againstHeadless(dir, "", dir / "walk-0.4.png");
    EXPECT_GT(rest.meanAbs, 0.3) << compare::describe(rest);
}

} // namespace wrinkle::test
