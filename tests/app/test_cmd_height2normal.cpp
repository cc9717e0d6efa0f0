// `wrinkle height2normal` run as a user runs it: the real binary, real files, exit codes and messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/height_to_normal.h"
#include "io/image_io.h"
#include "support/test_env.h"

namespace wrinkle {
namespace {

namespace fs = std::filesystem;

using test::CliRun;

CliRun h2n(const std::string& arguments) { return test::runWrinkle("height2normal " + arguments); }

std::string q(const fs::path& p) { return test::quoted(p); }


using test::filesIn;
using test::readBytes;

// Heights that grow one 8-bit step per row toward the image bottom: at strength 255 the surface falls
// toward +Y at 45°, so y-up green is 218 and y-down green is 37.
Image8 rowRamp() {
    Image8 h(8, 200, 1);
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 8; ++x) h.at(x, y) = std::uint8_t(y);
    return h;
}

Image8 randomHeights(int w, int h, int channels, unsigned seed) {
    std::mt19937 rng(seed);
    Image8 image(w, h, channels);
    for (auto& v : image.pixels) v = std::uint8_t(rng() & 0xff);
    return image;
}

HeightToNormalOptions strength(float s) {
    HeightToNormalOptions o;
    o.strength = s;
    return o;
}

TEST(Height2NormalCli, HelpExplainsTheStrengthUnitAndConventions) {
    CliRun r = h2n("--help");
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.output.find("in texel widths"), std::string::npos);
    EXPECT_NE(r.output.find("at S = 255 a ramp"), std::string::npos);
    EXPECT_NE(r.output.find("DirectX"), std::string::npos);
    EXPECT_NE(r.output.find("c = round((n + 1) * 127.5)"), std::string::npos);
    EXPECT_EQ(h2n("-h").code, 0);
}

TEST(Height2NormalCli, WritesTheLibrarysExactNormalsAndSaysAndStoresTheConvention) {
    auto dir = test::outputDir("Height2NormalCli_basic");
    io::writeImage(dir / "ramp.png", rowRamp());
    CliRun up = h2n(q(dir / "ramp.png") + " " + q(dir / "up.png") + " --strength 255 --wrap clamp");
    ASSERT_EQ(up.code, 0) << up.output;
    EXPECT_NE(up.output.find("y-up (OpenGL/glTF: green = +Y toward the image top)"), std::string::npos) << up.output;
    CliRun down = h2n(q(dir / "ramp.png") + " " + q(dir / "down.png") + " --strength=255 --wrap clamp --y-down");
    ASSERT_EQ(down.code, 0) << down.output;
    EXPECT_NE(down.output.find("y-down (DirectX"), std::string::npos);
    Image8 upMap = io::readImage8(dir / "up.png"), downMap = io::readImage8(dir / "down.png");
    ASSERT_EQ(upMap.channels, 3) << "RGB, not RGBA";
    EXPECT_EQ(upMap.at(3, 100, 0), 128);
    EXPECT_EQ(upMap.at(3, 100, 1), 218);
    EXPECT_EQ(upMap.at(3, 100, 2), 218);
    EXPECT_EQ(downMap.at(3, 100, 1), 37) << "must-fail twin of the green above";
    EXPECT_EQ(io::readImageInfo(dir / "up.png").find("wrinkle:convention"), "y-up");
    EXPECT_EQ(io::readImageInfo(dir / "down.png").find("wrinkle:convention"), "y-down");
    EXPECT_NE(io::readImageInfo(dir / "down.png").find("ImageDescription").find("y-down (DirectX"), std::string::npos);

    Image8 random = randomHeights(77, 51, 1, 3);
    io::writeImage(dir / "random.png", random);
    ASSERT_EQ(h2n(q(dir / "random.png") + " " + q(dir / "r8.png") + " --strength 3 --filter sobel").code, 0);
    ASSERT_EQ(h2n(q(dir / "random.png") + " " + q(dir / "r16.png") + " --strength 3 --filter sobel --bits 16").code, 0);
    ASSERT_EQ(h2n(q(dir / "random.png") + " " + q(dir / "r16.tif") + " --strength 3 --filter sobel --bits 16").code, 0);
    ASSERT_EQ(h2n(q(dir / "random.png") + " " + q(dir / "rf.exr") + " --strength 3 --filter sobel").code, 0);
    HeightToNormalOptions o = strength(3.0f);
    o.filter = HeightFilter::Sobel;
    EXPECT_EQ(io::readImage8(dir / "r8.png").pixels, heightToNormal<std::uint8_t>(random, o).pixels);
    EXPECT_EQ(io::readImage16(dir / "r16.png").pixels, heightToNormal<std::uint16_t>(random, o).pixels);
    EXPECT_EQ(io::readImage16(dir / "r16.tif").pixels, heightToNormal<std::uint16_t>(random, o).pixels);
    EXPECT_EQ(io::readImageFloat(dir / "rf.exr").pixels, heightToNormal<float>(random, o).pixels);
    EXPECT_EQ(io::readImageInfo(dir / "r16.png").bitsPerSample, 16);
    EXPECT_EQ(io::readImageInfo(dir / "rf.exr").find("wrinkle:encoding"), "float32 n (no range compression)");
    EXPECT_NE(io::readImage8(dir / "r8.png").pixels, heightToNormal<std::uint8_t>(random, strength(3.0f)).pixels)
        << "must-fail twin: the filter flag matters";
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"down.png", "r16.png", "r16.tif", "r8.png", "ramp.png",
                                                      "random.png", "rf.exr", "up.png"}));
}

TEST(Height2NormalCli, ChannelLuminanceAndInvert) {
    auto dir = test::outputDir("Height2NormalCli_channels");
    Image8 grey = randomHeights(40, 30, 1, 9), rgb(40, 30, 3), greyRgb(40, 30, 3), inverted = grey;
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x) {
            rgb.at(x, y, 0) = 17;
            rgb.at(x, y, 1) = std::uint8_t(x);
            rgb.at(x, y, 2) = grey.at(x, y);
            for (int c = 0; c < 3; ++c) greyRgb.at(x, y, c) = grey.at(x, y);
            inverted.at(x, y) = std::uint8_t(255 - grey.at(x, y));
        }
    io::writeImage(dir / "rgb.png", rgb);
    io::writeImage(dir / "greyrgb.png", greyRgb);
    io::writeImage(dir / "inverted.png", inverted);
    const auto expected = heightToNormal<std::uint8_t>(grey, strength(4.0f)).pixels;
    ASSERT_EQ(h2n(q(dir / "rgb.png") + " " + q(dir / "blue.png") + " --channel 2").code, 0);
    EXPECT_EQ(io::readImage8(dir / "blue.png").pixels, expected);
    CliRun autoGrey = h2n(q(dir / "greyrgb.png") + " " + q(dir / "auto.png"));
    ASSERT_EQ(autoGrey.code, 0);
    EXPECT_NE(autoGrey.output.find("grey stored as RGB"), std::string::npos) << autoGrey.output;
    EXPECT_EQ(io::readImage8(dir / "auto.png").pixels, expected);
    CliRun autoColour = h2n(q(dir / "rgb.png") + " " + q(dir / "luma.png"));
    ASSERT_EQ(autoColour.code, 0);
    EXPECT_NE(autoColour.output.find("luminance of RGB"), std::string::npos) << autoColour.output;
    EXPECT_NE(io::readImage8(dir / "luma.png").pixels, expected); // twin: luminance is not the blue channel
    ASSERT_EQ(h2n(q(dir / "inverted.png") + " " + q(dir / "inv.png") + " --invert").code, 0);
    EXPECT_EQ(io::readImage8(dir / "inv.png").pixels, expected);
}

TEST(Height2NormalCli, UsageMistakesExitTwoAndWriteNothing) {
    auto dir = test::outputDir("Height2NormalCli_usage");
    io::writeImage(dir / "h.png", rowRamp());
    const std::string before = readBytes(dir / "h.png");
    const std::string in = q(dir / "h.png"), out = q(dir / "n.png");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"", "expects two paths"},
        {in, "expects two paths"},
        {in + " " + out + " --sharpen", "unknown option --sharpen"},
        {in + " " + out + " --filter laplace", "valid: central, sobel, scharr"},
        {in + " " + out + " --wrap mirror", "valid: repeat, clamp"},
        {in + " " + out + " --strength 0", "--strength must be in (0, 1e6]"},
        {in + " " + out + " --strength abc", "expects a finite number"},
        {in + " " + out + " --bits 12", "--bits must be 8 or 16"},
        {in + " " + out + " --y-up --y-down", "contradict"},
        {in + " " + q(dir / "n.jpg"), "must end in .png, .tif, .tiff or .exr"},
        {in + " " + q(dir / "n.exr") + " --bits 16", ".exr output is always 32-bit float"},
        {in + " " + out + " --channel 1", "has 1 channel(s), 0 to 0"},
        {in + " " + in, "refusing to overwrite the height map"},
        {in + " " + q(dir / "." / "h.png"), "refusing to overwrite the height map"},
    };
    for (const auto& [arguments, message] : cases) {
        CliRun r = h2n(arguments);
        EXPECT_EQ(r.code, 2) << arguments << "\n" << r.output;
        EXPECT_NE(r.output.find(message), std::string::npos) << arguments << "\n" << r.output;
    }
    EXPECT_EQ(readBytes(dir / "h.png"), before);
    EXPECT_EQ(filesIn(dir), std::vector<std::string>{"h.png"});
    EXPECT_EQ(h2n(in + " " + out).code, 0); // twin: the same command, well formed, works
}

TEST(Height2NormalCli, BadFilesExitOneNamingTheFileAndLeaveNoOutput) {
    auto dir = test::outputDir("Height2NormalCli_badFiles");
    std::ofstream(dir / "garbage.png") << "not a png at all";
    std::ofstream(dir / "huge.pgm") << "P5\n100000 3\n255\n";
    ImageF withNaN(9, 9, 1, 0.5f);
    withNaN.at(4, 6) = std::nanf("");
    io::writeImage(dir / "nan.exr", withNaN);
    io::writeImage(dir / "ok.png", rowRamp());
    const std::vector<std::pair<std::string, std::string>> cases = {
        {q(dir / "missing.png") + " " + q(dir / "n.png"), (dir / "missing.png").string() + ": no such file"},
        {q(dir / "garbage.png") + " " + q(dir / "n.png"), (dir / "garbage.png").string() + ": cannot read"},
        {q(dir / "huge.pgm") + " " + q(dir / "n.png"), "each side may be at most 16384"},
        {q(dir / "nan.exr") + " " + q(dir / "n.png"), (dir / "nan.exr").string() + ": height map has a non-finite value (NaN) at texel (4, 6)"},
        {q(dir / "ok.png") + " " + q(dir / "no" / "n.png"), "does not exist"},
    };
    for (const auto& [arguments, message] : cases) {
        CliRun r = h2n(arguments);
        EXPECT_EQ(r.code, 1) << arguments << "\n" << r.output;
        EXPECT_NE(r.output.find(message), std::string::npos) << arguments << "\n" << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
    }
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"garbage.png", "huge.pgm", "nan.exr", "ok.png"}));
    // An existing output is replaced whole, with no temporary file left behind.
    std::ofstream(dir / "n.png") << "old";
    ASSERT_EQ(h2n(q(dir / "ok.png") + " " + q(dir / "n.png")).code, 0);
    EXPECT_EQ(io::readImage8(dir / "n.png").width, 8);
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"garbage.png", "huge.pgm", "n.png", "nan.exr", "ok.png"}));
}

TEST(Height2NormalCli, ConvertsTheSharedAmbientCgDisplacementMap) {
    auto dir = test::outputDir("Height2NormalCli_chip005");
    auto displacement = test::sharedAsset("ambientCG_Chip005_1K/Chip005_1K_Displacement.jpg");
    CliRun r = h2n(q(displacement) + " " + q(dir / "chip.png") + " --strength 8");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("1024x1024, 8-bit"), std::string::npos) << r.output;
    Image8 normal = io::readImage8(dir / "chip.png");
    EXPECT_EQ(normal.width, 1024);
    EXPECT_EQ(normal.channels, 3);
    auto meanBlue = [](const Image8& map) {
        long sum = 0;
        for (std::size_t i = 2; i < map.pixels.size(); i += 3) sum += map.pixels[i];
        return double(sum) / double(map.pixels.size() / 3);
    };
    EXPECT_GT(meanBlue(normal), 250.0) << "mostly facing out of the surface"; // measured 252.5
    // Must-fail twin: the same map at --strength 64 tilts far more (measured mean blue 231.8).
    ASSERT_EQ(h2n(q(displacement) + " " + q(dir / "steep.png") + " --strength 64").code, 0);
    EXPECT_LT(meanBlue(io::readImage8(dir / "steep.png")), 245.0);
}

} // namespace
} // namespace wrinkle
