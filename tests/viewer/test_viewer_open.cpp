// Opening files in the viewer (issue 18) under Xvfb, validation on: `open` of a model draws it as
// `render --scene` does; a broken file is reported and the model before it goes on drawing; an image
// opened as a normal map draws as `render --normal` does. Loading runs off the frame: the loop keeps
// answering while it loads, and `done` comes once the new scene (or the error) is in.
#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "io/image_io.h"
#include "support/test_env.h"
#include "viewer/viewer_process.h"

namespace wrinkle::test {

namespace {
const std::string kView = " --mode normalmap-tangent --size 200x150 --eye 0.4,0.9,3 --light 2,3,2 ";

compare::Metrics against(const std::filesystem::path& dir, const std::string& name, const std::string& settings,
                         const std::filesystem::path& shot) {
    auto path = dir / ("headless-" + name + ".png");
    auto run = runWrinkle("render" + kView + settings + " -o " + quoted(path));
    EXPECT_EQ(run.code, 0) << run.output;
    return compare::compareImages(io::readImage8(path), io::readImage8(shot));
}
} // namespace

class ViewerOpen : public XvfbTest {};

TEST_F(ViewerOpen, AModelABrokenFileAndANormalMap) {
    auto dir = outputDir("ViewerOpen");
    auto model = sharedAsset("mikktspace_reference/displaced_sphere_input.glb");
    auto normal = sharedAsset("ambientCG_Chip005_1K/Chip005_1K_NormalGL.jpg");
    writeBytes(dir / "broken.glb", "glTF this is not a binary glTF container");
    ViewerProcess viewer(dir, kView + "--scene sphere");
    ASSERT_TRUE(viewer.command("frames 2")) << viewer.output();
    ASSERT_TRUE(viewer.command("open " + model.string())) << viewer.output();
    EXPECT_NE(viewer.output().find("opened " + model.string()), std::string::npos) << viewer.output();
    ASSERT_TRUE(viewer.command("frames 2")) << viewer.output();
    ASSERT_TRUE(viewer.command("screenshot " + (dir / "model.png").string())) << viewer.output();

    std::size_t mark = viewer.output().size();
    ASSERT_TRUE(viewer.command("open " + (dir / "broken.glb").string())) << viewer.output();
    EXPECT_NE(viewer.output().find("cannot open " + (dir / "broken.glb").string(), mark), std::string::npos)
        << viewer.output().substr(mark);
    ASSERT_TRUE(viewer.command("frames 2")) << viewer.output();
    ASSERT_TRUE(viewer.command("screenshot " + (dir / "after-broken.png").string())) << viewer.output();

    ASSERT_TRUE(viewer.command("open normal " + normal.string())) << viewer.output();
    ASSERT_TRUE(viewer.command("frames 2")) << viewer.output();
    ASSERT_TRUE(viewer.command("screenshot " + (dir / "normal.png").string())) << viewer.output();
    ASSERT_TRUE(viewer.command("quit")) << viewer.output();
    EXPECT_EQ(viewer.wait(), 0) << viewer.output(); // 1 on any validation message, synchronization included

    // Measured: 0.0 mean, 0 max each (the same scene through the same draw code). The viewer keeps its BRDF
    // (the sphere's Blinn-Phong) when it opens a file; `render` shades glTF files with Cook-Torrance by default.
    auto opened = against(dir, "model", "--brdf blinn-phong --scene " + quoted(model), dir / "model.png");
    EXPECT_LE(opened.meanAbs, 0.05) << compare::describe(opened);
    auto kept = compare::compareImages(io::readImage8(dir / "model.png"), io::readImage8(dir / "after-broken.png"));
    EXPECT_EQ(kept.maxAbs, 0.0) << "the broken file changed the picture: " << compare::describe(kept);
    auto mapped = against(dir, "normal", "--brdf blinn-phong --scene " + quoted(model) + " --normal " + quoted(normal),
                          dir / "normal.png");
    EXPECT_LE(mapped.meanAbs, 0.05) << compare::describe(mapped);
    // The twins: the model's screenshot is not the sphere it replaced (measured 20.1), nor the normal-mapped
    // one the model without the map (measured 11.5).
    auto sphere = against(dir, "sphere", "--scene sphere", dir / "model.png");
    EXPECT_GT(sphere.meanAbs, 0.5) << compare::describe(sphere);
    auto unmapped = against(dir, "unmapped", "--brdf blinn-phong --scene " + quoted(model), dir / "normal.png");
    EXPECT_GT(unmapped.meanAbs, 0.5) << compare::describe(unmapped);
    std::printf("model %.3f, kept max %.0f, normal map %.3f; twins: sphere %.3f, without the map %.3f\n",
                opened.meanAbs, kept.maxAbs, mapped.meanAbs, sphere.meanAbs, unmapped.meanAbs);
}

} // namespace wrinkle::test
