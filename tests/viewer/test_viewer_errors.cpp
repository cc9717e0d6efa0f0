// The viewer cannot be wedged (issue 13): every request that fails mid-session — a variant for another mode,
// an unknown mode or BRDF, malformed control lines, an unreadable or corrupt texture, a shader that does not
// compile — is reported, the last good state goes on drawing, later commands are still served, and a
// screenshot still matches the headless render. Before the fix the first failed draw left a reset fence
// that nothing signalled: every later command timed out.
#include <fstream>

#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "io/image_io.h"
#include "support/test_env.h"
#include "viewer/viewer_process.h"

namespace wrinkle::test {

namespace {
const std::string kView = " --scene sphere --size 200x150 --eye 0.4,0.9,3 --light 2,3,2 ";
constexpr auto kPatience = std::chrono::seconds(30); // a wedged viewer never answers

compare::Metrics againstHeadless(const std::filesystem::path& dir, const std::string& settings,
                                 const std::filesystem::path& screenshot) {
    auto render = dir / ("headless" + std::to_string(std::hash<std::string>{}(settings)) + ".png");
    std::string out;
    EXPECT_EQ(runCommand(wrinkleBinary().string() + " render" + kView + settings + " -o " + render.string(), &out), 0)
        << out;
    return compare::compareImages(io::readImage8(render), io::readImage8(screenshot));
}
} // namespace

class ViewerErrors : public XvfbTest {};

TEST_F(ViewerErrors, FailedRequestsAreReportedAndTheLastGoodStateGoesOnDrawing) {
    auto dir = outputDir("ViewerErrorsRequests");
    std::ofstream(dir / "corrupt.png") << "\x89PNG\r\n\x1a\n this is not a PNG stream";
    ViewerProcess viewer(dir, kView + "--mode fragment");
    ASSERT_TRUE(viewer.command("frames 2", kPatience)) << viewer.output();
    const std::vector<std::pair<std::string, std::string>> failing = {
        {"variant flip-green", "cannot draw fragment: variant 'flip-green' does not apply"},
        {"mode nosuch", "unknown mode 'nosuch'"},
        {"brdf nosuch", "unknown BRDF 'nosuch'"},
        {"resize abc 3", "'abc' is not a whole number"},
        {"frames -1", "'-1' is not a whole number"},
        {"bogus", "unknown command 'bogus'"},
        {"set normal " + (dir / "missing.png").string(), "missing.png: no such file"},
        {"set normal " + (dir / "corrupt.png").string(), "corrupt.png"},
        {"set texture nosuch", "unknown --texture 'nosuch'"},
        // the split (issue 18): a right side that cannot draw leaves the split off, as it was
        {"split variant flip-green", "cannot draw the split: the split's right side: variant 'flip-green'"},
        {"split nosuch", "unknown mode 'nosuch'"},
        {"split brdf nosuch", "unknown BRDF 'nosuch'"},
        {"split sideways x", "split takes off, MODE"},
        {"split-at 1.5", "'1.5' is not a number from 0 to 1"},
    };
    for (const auto& [line, reason] : failing) {
        std::size_t mark = viewer.output().size();
        ASSERT_TRUE(viewer.command(line, kPatience)) << "no answer to '" << line << "' after a failure:\n"
                                                     << viewer.output();
        EXPECT_NE(viewer.output().find(reason, mark), std::string::npos)
            << "'" << line << "' did not say why it failed: " << viewer.output().substr(mark);
        ASSERT_TRUE(viewer.command("frames 2", kPatience)) << "no frames after '" << line << "':\n" << viewer.output();
    }
    ASSERT_TRUE(viewer.command("screenshot " + (dir / "after-errors.png").string(), kPatience)) << viewer.output();
    // A good request after all of that is taken at once: the viewer was not merely frozen on its last frame.
    // (A textured mode: the viewer rebuilds the scene with the default pattern, as `render --mode` builds it.)
    ASSERT_TRUE(viewer.command("mode normalmap-tangent", kPatience)) << viewer.output();
    ASSERT_TRUE(viewer.command("frames 2", kPatience)) << viewer.output();
    ASSERT_TRUE(viewer.command("screenshot " + (dir / "tangent.png").string(), kPatience)) << viewer.output();
    ASSERT_TRUE(viewer.command("quit", kPatience)) << viewer.output();
    EXPECT_EQ(viewer.wait(), 0) << viewer.output(); // 1 on any validation message, synchronization included

    // Measured: viewer vs headless 0.0 mean, 0 max (the same draw code); 1/255 allows a driver's rounding.
    auto fragment = againstHeadless(dir, "--mode fragment", dir / "after-errors.png");
    EXPECT_LE(fragment.meanAbs, 0.05) << compare::describe(fragment);
    EXPECT_LE(fragment.maxAbs, 1.0) << compare::describe(fragment);
    auto tangent = againstHeadless(dir, "--mode normalmap-tangent", dir / "tangent.png");
    EXPECT_LE(tangent.meanAbs, 0.05) << compare::describe(tangent);
    // The twin: the screenshot taken after the errors is not the normal-mapped picture (it can fail).
    auto twin = againstHeadless(dir, "--mode normalmap-tangent", dir / "after-errors.png");
    EXPECT_GT(twin.meanAbs, 0.5) << compare::describe(twin);
}

TEST_F(ViewerErrors, AShaderThatDoesNotCompileIsRefusedAndTheModeBeforeGoesOn) {
    auto dir = outputDir("ViewerErrorsShader");
    std::filesystem::copy(sourceDir() / "shaders", dir / "shaders", std::filesystem::copy_options::recursive);
    auto bump = dir / "shaders" / "bump.frag";
    std::filesystem::copy_file(bump, dir / "bump.frag.good");
    std::ofstream(bump, std::ios::app) << "\nthis line is not GLSL\n";
    ViewerProcess viewer(dir, kView + "--mode fragment --shader-dir " + (dir / "shaders").string());
    ASSERT_TRUE(viewer.command("frames 2", kPatience)) << viewer.output();
    std::size_t mark = viewer.output().size();
    ASSERT_TRUE(viewer.command("mode bump", kPatience)) << viewer.output();
    EXPECT_NE(viewer.output().find("cannot draw bump", mark), std::string::npos) << viewer.output();
    EXPECT_NE(viewer.output().find("bump.frag:", mark), std::string::npos) << "no file:line: " << viewer.output();
    ASSERT_TRUE(viewer.command("frames 2", kPatience)) << viewer.output();
    ASSERT_TRUE(viewer.command("screenshot " + (dir / "refused.png").string(), kPatience)) << viewer.output();

    std::filesystem::copy_file(dir / "bump.frag.good", bump, std::filesystem::copy_options::overwrite_existing);
    ASSERT_TRUE(viewer.command("mode bump", kPatience)) << viewer.output();
    ASSERT_TRUE(viewer.command("frames 2", kPatience)) << viewer.output();
    ASSERT_TRUE(viewer.command("screenshot " + (dir / "bump.png").string(), kPatience)) << viewer.output();
    ASSERT_TRUE(viewer.command("quit", kPatience)) << viewer.output();
    EXPECT_EQ(viewer.wait(), 0) << viewer.output();

    auto refused = againstHeadless(dir, "--mode fragment", dir / "refused.png");
    EXPECT_LE(refused.meanAbs, 0.05) << compare::describe(refused);
    auto bumped = againstHeadless(dir, "--mode bump", dir / "bump.png");
    EXPECT_LE(bumped.meanAbs, 0.05) << compare::describe(bumped);
    auto twin = againstHeadless(dir, "--mode bump", dir / "refused.png"); // the refused mode was not drawn
    EXPECT_GT(twin.meanAbs, 0.5) << compare::describe(twin);
}

} // namespace wrinkle::test
