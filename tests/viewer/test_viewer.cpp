// `wrinkle view` in a real X server (Xvfb) on lavapipe, validation on: its screenshot matches `wrinkle
// render` of the same camera and mode, hot reload survives a broken shader and picks up a good edit, and a
// series of resizes recreates the swapchain with zero validation messages.
#include <fstream>

#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "io/image_io.h"
#include "support/test_env.h"
#include "viewer/viewer_process.h"

namespace wrinkle::test {

namespace {
const std::string kCamera = " --scene torus --mode normalmap-tangent --brdf cook-torrance --size 240x180"
                            " --eye 0.5,1.4,2.6 --light 2,3,2 ";

void replaceInFile(const std::filesystem::path& path, const std::string& from, const std::string& to) {
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from << " not in " << path;
    text.replace(at, from.size(), to);
    // Write beside and rename, as editors do, so the viewer never reads half a file.
    std::ofstream(path.string() + ".tmp") << text;
    std::filesystem::rename(path.string() + ".tmp", path);
}
} // namespace

class Viewer : public XvfbTest {};

// The on-screen panels show by default (issue 18): this screenshot is taken with them on screen, and matching
// the headless render is what shows they stay out of screenshots without --screenshot-ui (ViewerUi.*).
TEST_F(Viewer, ScreenshotMatchesTheHeadlessRender) {
    auto dir = outputDir("ViewerScreenshot");
    std::string out;
    int rc = runCommand("xvfb-run -a -s '-screen 0 1280x1024x24' " + wrinkleBinary().string() + " view" + kCamera +
                            "--frames 4 --screenshot " + (dir / "viewer.png").string(),
                        &out);
    ASSERT_EQ(rc, 0) << out;
    ASSERT_EQ(runCommand(wrinkleBinary().string() + " render" + kCamera + "-o " + (dir / "render.png").string(), &out), 0)
        << out;
    Image8 viewer = io::readImage8(dir / "viewer.png"), headless = io::readImage8(dir / "render.png");
    ASSERT_EQ(viewer.width, headless.width);
    ASSERT_EQ(viewer.height, headless.height);
    auto m = compare::compareImages(headless, viewer);
    std::printf("viewer vs render: %s\n", compare::describe(m).c_str());
    EXPECT_LE(m.meanAbs, 0.25) << compare::describe(m);
    EXPECT_LE(m.maxAbs, 2.0) << compare::describe(m);
    // The twin: another mode through the same comparison fails.
    ASSERT_EQ(runCommand(wrinkleBinary().string() + " render" + kCamera + "--mode fragment -o " +
                         (dir / "other.png").string()),
              0);
    auto twin = compare::compareImages(io::readImage8(dir / "other.png"), viewer);
    EXPECT_GT(twin.meanAbs, 1.0) << compare::describe(twin);
}

TEST_F(Viewer, HotReloadKeepsDrawingThroughABrokenShaderAndPicksUpAGoodEdit) {
    auto dir = outputDir("ViewerHotReload");
    std::filesystem::copy(sourceDir() / "shaders", dir / "shaders", std::filesystem::copy_options::recursive);
    auto shader = dir / "shaders" / "normalmap_tangent.frag";
    {
        ViewerProcess viewer(dir, kCamera + "--shader-dir " + (dir / "shaders").string());
        ASSERT_TRUE(viewer.command("frames 2")) << viewer.output();
        ASSERT_TRUE(viewer.command("screenshot " + (dir / "before.png").string())) << viewer.output();

        std::size_t mark = viewer.output().size();
        replaceInFile(shader, "vec3 V = perFragmentNormalize(inToEye);", "vec3 V = perFragmentNormalize(inToEye)");
        ASSERT_TRUE(viewer.waitFor("shader error", mark)) << viewer.output();
        EXPECT_NE(viewer.output().find("normalmap_tangent.frag:", mark), std::string::npos)
            << "the error names no file:line: " << viewer.output();
        ASSERT_TRUE(viewer.command("frames 2")) << viewer.output();
        ASSERT_TRUE(viewer.command("screenshot " + (dir / "broken.png").string())) << viewer.output();

        mark = viewer.output().size();
        replaceInFile(shader, "vec3 V = perFragmentNormalize(inToEye)",
                      "vec3 V = perFragmentNormalize(inToEye); base.rgb = vec3(0.1, 0.9, 0.2);");
        ASSERT_TRUE(viewer.waitFor("shaders reloaded", mark)) << viewer.output();
        ASSERT_TRUE(viewer.command("frames 2")) << viewer.output();
        ASSERT_TRUE(viewer.command("screenshot " + (dir / "edited.png").string())) << viewer.output();
        ASSERT_TRUE(viewer.command("quit")) << viewer.output();
        EXPECT_EQ(viewer.wait(), 0) << viewer.output();
    }
    Image8 before = io::readImage8(dir / "before.png");
    auto unchanged = compare::compareImages(before, io::readImage8(dir / "broken.png"));
    EXPECT_EQ(unchanged.maxAbs, 0.0) << "a broken shader changed the picture: " << compare::describe(unchanged);
    auto edited = compare::compareImages(before, io::readImage8(dir / "edited.png"));
    EXPECT_GT(edited.meanAbs, 5.0) << "the good edit did not show: " << compare::describe(edited);
}

TEST_F(Viewer, SurvivesResizesWithZeroValidationMessages) {
    auto dir = outputDir("ViewerResize");
    ViewerProcess viewer(dir, kCamera);
    ASSERT_TRUE(viewer.command("frames 2")) << viewer.output();
    for (const char* size : {"320 240", "97 61", "640 360", "200 300", "240 180"}) {
        ASSERT_TRUE(viewer.command(std::string("resize ") + size)) << viewer.output();
        ASSERT_TRUE(viewer.command("frames 3")) << viewer.output();
    }
    ASSERT_TRUE(viewer.command("screenshot " + (dir / "after.png").string())) << viewer.output();
    ASSERT_TRUE(viewer.command("quit")) << viewer.output();
    EXPECT_EQ(viewer.wait(), 0) << viewer.output(); // exit 1 on any validation message
    std::string out = viewer.output();
    EXPECT_EQ(out.find("validation"), std::string::npos) << out;
    auto at = out.find(" swapchain re-creations");
    ASSERT_NE(at, std::string::npos) << out;
    int recreations = std::atoi(out.substr(out.rfind(' ', at - 1) + 1).c_str());
    EXPECT_GE(recreations, 5) << out;
    EXPECT_EQ(io::readImage8(dir / "after.png").width, 240);
}

} // namespace wrinkle::test
