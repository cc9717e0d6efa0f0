// `wrinkle render` and `wrinkle compare` through the real binary: exit codes, messages a person can act
// on, nothing left behind on failure, determinism across lavapipe thread counts, and the installed tree.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "io/image_io.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

std::string wrinkle(const std::string& args) { return wrinkleBinary().string() + " " + args; }

int run(const std::string& args, std::string* output = nullptr) { return runCommand(wrinkle(args), output); }

// The w x h block of `image` with its top-left corner at (x0, y0).
Image8 crop(const Image8& image, int x0, int y0, int w, int h) {
    Image8 out(w, h, image.channels);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < image.channels; ++c) out.at(x, y, c) = image.at(x0 + x, y0 + y, c);
    return out;
}

} // namespace

TEST(RenderCli, RendersAPngAndSaysWhereItWent) {
    auto dir = outputDir("RenderCliPng");
    std::string out;
    ASSERT_EQ(run("render --mode fragment --size 64x48 -o " + (dir / "a.png").string(), &out), 0) << out;
    EXPECT_NE(out.find("a.png"), std::string::npos) << out;
    Image8 image = io::readImage8(dir / "a.png");
    EXPECT_EQ(image.width, 64);
    EXPECT_EQ(image.height, 48);
    // The default sphere's silhouette: measured 1388 pixels (45 % of the image); 5 % either way.
    EXPECT_NEAR(double(compare::count(compare::foregroundMask(image))), 1388.0, 70.0);
}

TEST(RenderCli, WritesLinearExrAndAContactSheet) {
    auto dir = outputDir("RenderCliExrSheet");
    std::string out;
    ASSERT_EQ(run("render --size 32x32 -o " + (dir / "a.exr").string(), &out), 0) << out;
    EXPECT_EQ(io::readImageInfo(dir / "a.exr").pixelType, io::PixelType::Float);
    ASSERT_EQ(run("render --all-modes --size 48x48 -o " + (dir / "sheet.png").string(), &out), 0) << out;
    Image8 sheet = io::readImage8(dir / "sheet.png");
    // 33 cells: flat (unlit, one BRDF), 5 lit modes x 2 BRDFs, 7 debug views, raytrace and pathtrace x 2 BRDFs,
    // the 3 parallax modes x 2 BRDFs and their shadow view, normalmap-tangent with the 2 specular anti-aliasing
    // methods x 2 BRDFs; 4 per row, so 9 rows, each a 48-pixel image under a 19-pixel label strip (11-pixel font + 8).
    const int cells = 33, columns = 4, rows = 9, strip = 19;
    EXPECT_EQ(sheet.width, columns * 48);
    ASSERT_EQ(sheet.height, rows * (strip + 48));
    // Every cell holds the sphere, measured 1388 pixels in each (the 64x48 render's silhouette: the same
    // height and field of view); the slots after the last are empty.
    for (int i = 0; i < columns * rows; ++i) {
        Image8 cell = crop(sheet, i % columns * 48, i / columns * (strip + 48) + strip, 48, 48);
        long long foreground = compare::count(compare::foregroundMask(cell));
        if (i < cells) EXPECT_NEAR(double(foreground), 1388.0, 70.0) << "cell " << i;
        else EXPECT_EQ(foreground, 0) << "slot " << i;
    }
}

TEST(RenderCli, UsageErrorsExitTwoAndListTheValidChoices) {
    std::string out;
    EXPECT_EQ(run("render --mode shiny -o /tmp/x.png", &out), 2);
    EXPECT_NE(out.find("normalmap-tangent"), std::string::npos) << out;
    EXPECT_EQ(run("render --brdf phong -o /tmp/x.png", &out), 2);
    EXPECT_NE(out.find("cook-torrance"), std::string::npos) << out;
    EXPECT_EQ(run("render --size 0x10 -o /tmp/x.png", &out), 2);
    EXPECT_EQ(run("render --variant flip-green --mode fragment -o /tmp/x.png", &out), 2);
    EXPECT_NE(out.find("does not apply"), std::string::npos) << out;
    EXPECT_EQ(run("render --size 64x64", &out), 2); // no output
    EXPECT_EQ(run("render --bogus 1 -o /tmp/x.png", &out), 2);
    EXPECT_EQ(run("frobnicate", &out), 2);
}

TEST(RenderCli, SizeAboveTheDeviceLimitIsAClearError) {
    std::string out;
    EXPECT_EQ(run("render --size 60000x16 -o /tmp/wrinkle-too-big.png", &out), 1);
    EXPECT_NE(out.find("exceeds"), std::string::npos) << out;
    EXPECT_FALSE(std::filesystem::exists("/tmp/wrinkle-too-big.png"));
}

TEST(RenderCli, UnwritableOutputFailsAndLeavesNoPartialFile) {
    auto dir = outputDir("RenderCliUnwritable");
    std::string out;
    EXPECT_EQ(run("render --size 16x16 -o " + (dir / "missing-folder" / "a.png").string(), &out), 1);
    EXPECT_NE(out.find("missing-folder"), std::string::npos) << out;
    EXPECT_TRUE(std::filesystem::is_empty(dir)) << "a partial file was left behind";
}

TEST(RenderCli, MissingShaderFolderNamesWhereItLooked) {
    std::string out;
    EXPECT_EQ(run("render --shader-dir /nonexistent/wrinkle-shaders -o /tmp/x.png", &out), 1);
    EXPECT_NE(out.find("/nonexistent/wrinkle-shaders"), std::string::npos) << out;
}

TEST(RenderCli, LavapipeThreadCountDoesNotChangeTheImage) {
    auto dir = outputDir("RenderCliThreads");
    std::string args = " render --mode normalmap-tangent --brdf cook-torrance --size 96x96 -o ";
    ASSERT_EQ(runCommand("LP_NUM_THREADS=1 " + wrinkle(args + (dir / "one.png").string())), 0);
    ASSERT_EQ(runCommand(wrinkle(args + (dir / "default.png").string())), 0);
    Image8 one = io::readImage8(dir / "one.png"), many = io::readImage8(dir / "default.png");
    EXPECT_EQ(one.pixels, many.pixels) << "lavapipe with 1 thread and with the default differ";
    EXPECT_GT(compare::count(compare::foregroundMask(one)), 5000); // not two empty images: measured 5544
}

TEST(RenderCli, RendersAGltfFileAndExplainsWhatItCannotDo) {
    auto dir = outputDir("RenderCliGltf");
    const std::string model = sharedAsset("NormalTangentTest/NormalTangentTest.glb").string();
    std::string out;
    ASSERT_EQ(run("render --scene " + model + " --mode normalmap-tangent --size 128x128 -o " +
                      (dir / "ntt.png").string(),
                  &out),
              0)
        << out;
    // Measured 3823 pixels of 16384 (the model is wide and flat, framed by its bounds).
    EXPECT_GT(compare::count(compare::foregroundMask(io::readImage8(dir / "ntt.png"))), 3600);
    EXPECT_EQ(run("render --scene " + model + " --camera 2 -o " + (dir / "x.png").string(), &out), 2);
    EXPECT_NE(out.find("has 0 cameras"), std::string::npos) << out;
    EXPECT_EQ(run("render --scene " + (dir / "missing.glb").string() + " -o " + (dir / "x.png").string(), &out), 1);
    EXPECT_NE(out.find("missing.glb"), std::string::npos) << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << "one line: " << out;
    EXPECT_EQ(run("render --scene teapot -o " + (dir / "x.png").string(), &out), 2);
    EXPECT_NE(out.find(".gltf"), std::string::npos) << out;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

TEST(CompareCli, PassFailAndErrorExitCodes) {
    auto dir = outputDir("CompareCli");
    auto a = (dir / "a.png").string(), b = (dir / "b.png").string(), c = (dir / "c.png").string();
    ASSERT_EQ(run("render --size 64x64 --mode fragment -o " + a), 0);
    ASSERT_EQ(run("render --size 64x64 --mode fragment -o " + b), 0);
    ASSERT_EQ(run("render --size 64x64 --mode fragment --variant no-fragment-normalize -o " + c), 0);
    std::string out;
    EXPECT_EQ(run("compare " + a + " " + b + " --max-abs 0", &out), 0) << out;
    EXPECT_EQ(run("compare " + a + " " + c + " --max-mean 1 --diff " + (dir / "diff.png").string() + " --strip " +
                      (dir / "strip.png").string(),
                  &out),
              1)
        << out;
    EXPECT_TRUE(std::filesystem::exists(dir / "diff.png"));
    EXPECT_EQ(io::readImage8(dir / "strip.png").width, 3 * 64 + 8);
    EXPECT_EQ(run("compare " + a + " " + c + " --json", &out), 1);
    EXPECT_NE(out.find("\"pass\": false"), std::string::npos) << out;
    ASSERT_EQ(run("render --size 32x64 -o " + (dir / "small.png").string()), 0);
    EXPECT_EQ(run("compare " + a + " " + (dir / "small.png").string(), &out), 2);
    EXPECT_NE(out.find("small.png"), std::string::npos) << out;
    EXPECT_EQ(run("compare " + a + " /nonexistent.png", &out), 2);
}

TEST(Install, TheInstalledBinaryWorksFromAnyFolder) {
    auto dir = outputDir("InstallTree");
    auto build = wrinkleBinary().parent_path();
    std::string out;
    ASSERT_EQ(runCommand("cmake --install " + build.string() + " --prefix " + (dir / "prefix").string(), &out), 0)
        << out;
    ASSERT_TRUE(std::filesystem::exists(dir / "prefix" / "share" / "wrinkle" / "shaders" / "lib" / "uniforms.h"));
    // From an unrelated folder, with no hint where the shaders are.
    std::string cmd = "cd / && env -u WRINKLE_SHADER_DIR " + (dir / "prefix" / "bin" / "wrinkle").string() +
                      " render --mode bump --size 32x32 -o " + (dir / "installed.png").string();
    EXPECT_EQ(runCommand(cmd, &out), 0) << out;
    EXPECT_TRUE(std::filesystem::exists(dir / "installed.png"));
    // The contact sheet's labels need the OpenImageIO module, installed beside the binary's prefix.
    bool moduleInstalled = false;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir / "prefix"))
        moduleInstalled = moduleInstalled || entry.path().filename() == "libwrinkle_oiio.so";
    EXPECT_TRUE(moduleInstalled);
    std::string sheet = "cd / && env -u WRINKLE_SHADER_DIR " + (dir / "prefix" / "bin" / "wrinkle").string() +
                        " render --all-modes --size 24x24 -o " + (dir / "sheet.png").string();
    EXPECT_EQ(runCommand(sheet, &out), 0) << out;
    EXPECT_TRUE(std::filesystem::exists(dir / "sheet.png"));
}

} // namespace wrinkle::test
