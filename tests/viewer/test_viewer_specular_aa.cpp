// Beyond the lecture: the viewer switches specular anti-aliasing (the `specular-aa` control verb, which the panel's
// radio buttons send) and then draws what `wrinkle render --specular-aa` draws; its A/B split compares two methods.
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
        // The A/B split: left without, right with Toksvig.
        ASSERT_TRUE(viewer.command("specular-aa none")) << viewer.output();
        ASSERT_TRUE(viewer.command("split specular-aa toksvig")) << viewer.output();
        ASSERT_TRUE(viewer.command("frames 2")) << viewer.output();
        ASSERT_TRUE(viewer.command("screenshot " + (dir / "split.png").string())) << viewer.output();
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

    // Each half of the split is its render (the divider at column 100 of 200; bounds as above), and the right
    // half is not the left's settings (the twin).
    Image8 split = io::readImage8(dir / "split.png");
    auto half = [](const Image8& image, int begin) {
        Image8 crop(100, image.height, image.channels);
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < 100; ++x)
                for (int c = 0; c < image.channels; ++c) crop.at(x, y, c) = image.at(begin + x, y, c);
        return crop;
    };
    Image8 none = io::readImage8(dir / "none.png"), toksvig = io::readImage8(dir / "toksvig.png");
    auto left = compare::compareImages(half(none, 0), half(split, 0));
    auto right = compare::compareImages(half(toksvig, 100), half(split, 100));
    auto rightTwin = compare::compareImages(half(none, 100), half(split, 100));
    std::printf("split: left vs none %s; right vs toksvig %s; right vs none %s\n", compare::describe(left).c_str(),
                compare::describe(right).c_str(), compare::describe(rightTwin).c_str());
    EXPECT_LE(left.maxAbs, 2.0) << compare::describe(left);
    EXPECT_LE(right.maxAbs, 2.0) << compare::describe(right);
    EXPECT_GT(rightTwin.maxAbs, 2.0) << compare::describe(rightTwin);
}

} // namespace wrinkle::test
