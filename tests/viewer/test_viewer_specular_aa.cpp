// Beyond the lecture: the viewer switches specular anti-aliasing (the `specular-aa` control verb, which the panel's
// radio buttons send) and then draws what `wrinkle render --specular-aa` draws.
#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "io/image_io.h"
#include "support/test_env.h"
#include "viewer/viewer_process.h"

namespace wrinkle::test {

namespace {
// A noise map far enough away that Toksvig's lobe differs visibly from the plain one.
const std::string kScene = " --scene torus --mode normalmap-tangent --brdf cook-torrance --size 200x150"
                           " --texture noise --texture-size 128 --eye 0,2.2,4.5 --light 2,3,2 --roughness 0.15 ";
} // namespace

class ViewerSpecularAa : public XvfbTest {};

TEST_F(ViewerSpecularAa, TheVerbDrawsWhatRenderDraws) {
    auto dir = outputDir("ViewerSpecularAa");
    {
        ViewerProcess viewer(dir, kScene);
        ASSERT_TRUE(viewer.command("specular-aa toksvig")) << viewer.output();
        ASSERT_TRUE(viewer.command("frames 2")) << viewer.output();
        ASSERT_TRUE(viewer.command("screenshot " + (dir / "viewer.png").string())) << viewer.output();
        ASSERT_TRUE(viewer.command("specular-aa smooth")) << viewer.output();
        EXPECT_NE(viewer.output().find("cannot use that specular anti-aliasing"), std::string::npos) << viewer.output();
    }
    std::string out;
    for (const char* method : {"toksvig", "none"})
        ASSERT_EQ(runCommand(wrinkleBinary().string() + " render" + kScene + "--specular-aa " + method + " -o " +
                                 (dir / (std::string(method) + ".png")).string(),
                             &out),
                  0)
            << out;
    Image8 viewer = io::readImage8(dir / "viewer.png");
    auto m = compare::compareImages(io::readImage8(dir / "toksvig.png"), viewer);
    std::printf("viewer toksvig vs render --specular-aa toksvig: %s\n", compare::describe(m).c_str());
    EXPECT_GT(m.pixels, 10000);
    // Measured: the same bytes (mean 0, max 0). Bounds: mean 0.02, max 2 (Viewer.Screenshot... allows 2 steps).
    EXPECT_LE(m.meanAbs, 0.02) << compare::describe(m);
    EXPECT_LE(m.maxAbs, 2.0) << compare::describe(m);
    // The twin: the render without anti-aliasing through the same comparison fails (measured mean 0.084, max 44:
    // the lobe differs only where the map is minified, a band of the torus).
    auto twin = compare::compareImages(io::readImage8(dir / "none.png"), viewer);
    std::printf("viewer toksvig vs render --specular-aa none: %s\n", compare::describe(twin).c_str());
    EXPECT_GT(twin.meanAbs, 0.02) << compare::describe(twin);
    EXPECT_GT(twin.maxAbs, 2.0) << compare::describe(twin);
}

} // namespace wrinkle::test
