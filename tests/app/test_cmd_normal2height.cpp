// `wrinkle normal2height` run as a user runs it: the real binary, real files, exit codes and messages; the
// round trip height2normal → normal2height → height2normal through files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "core/height_to_normal.h"
#include "io/image_io.h"
#include "normalmap/integrate.h"
#include "normalmap/normal_field.h"
#include "support/test_env.h"

namespace wrinkle {
namespace {

namespace fs = std::filesystem;
using test::CliRun;

CliRun n2h(const std::string& arguments) { return test::runWrinkle("normal2height " + arguments); }
std::string q(const fs::path& p) { return test::quoted(p); }

// Heights in [0, 1] with mixed derivatives, periodic over 96 texels.
Image16 heights16() {
    Image16 h(96, 96, 1);
    for (int y = 0; y < 96; ++y)
        for (int x = 0; x < 96; ++x)
            h.at(x, y) = std::uint16_t(std::lround(65535.0 * (0.5 + 0.3 * std::sin(x * 0.1309) * std::cos(y * 0.1309) +
                                                              0.15 * std::sin((x + 2 * y) * 0.06545))));
    return h;
}

double printedStrength(const std::string& output) {
    std::smatch m;
    if (!std::regex_search(output, m, std::regex("height2normal --strength ([0-9.e+-]+)"))) return NAN;
    return std::stod(m[1]);
}

TEST(Normal2HeightCli, RoundTripsThroughFilesAndPrintsTheStrengthThatRebuildsTheMap) {
    auto dir = test::outputDir("Normal2HeightCli_roundTrip");
    io::writeImage(dir / "h.png", heights16());
    ASSERT_EQ(test::runWrinkle("height2normal " + q(dir / "h.png") + " " + q(dir / "n.png") + " --strength 12").code, 0);
    CliRun back = n2h(q(dir / "n.png") + " " + q(dir / "h2.png"));
    ASSERT_EQ(back.code, 0) << back.output;
    const double strength = printedStrength(back.output);
    EXPECT_NEAR(strength, 10.13, 0.05) << back.output; // measured 10.126; by hand: 12 x their span 0.8437 = 10.124
    EXPECT_EQ(io::readImageInfo(dir / "h2.png").bitsPerSample, 16);
    EXPECT_EQ(io::readImageInfo(dir / "h2.png").find("wrinkle:convention"), "y-up");
    ASSERT_EQ(test::runWrinkle("height2normal " + q(dir / "h2.png") + " " + q(dir / "n2.png") + " --strength " +
                               std::to_string(strength)).code, 0);
    const Image8 a = io::readImage8(dir / "n.png"), b = io::readImage8(dir / "n2.png");
    double sum = 0.0;
    int worst = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const int d = std::abs(int(a.pixels[i]) - int(b.pixels[i]));
        sum += d, worst = std::max(worst, d);
    }
    std::printf("normal2height file round trip: mean %.4f codes, worst %d; strength %.4f\n", sum / double(a.pixels.size()),
                worst, strength);
    EXPECT_LT(sum / double(a.pixels.size()), 0.05); // measured 0.018 codes: rounding, twice
    EXPECT_LE(worst, 1);
    // Twin: the same map read as DirectX integrates to other heights, and says so.
    CliRun wrong = n2h(q(dir / "n.png") + " " + q(dir / "hdx.png") + " --y-down");
    ASSERT_EQ(wrong.code, 0);
    EXPECT_NE(wrong.output.find("warning: " + (dir / "n.png").string() + " integrates as y-up"), std::string::npos)
        << wrong.output;
    EXPECT_NE(io::readImage16(dir / "hdx.png").pixels, io::readImage16(dir / "h2.png").pixels);
}

TEST(Normal2HeightCli, TexelUnitsFloatOutputAndStrengthLimits) {
    auto dir = test::outputDir("Normal2HeightCli_units");
    io::writeImage(dir / "h.png", heights16());
    ASSERT_EQ(test::runWrinkle("height2normal " + q(dir / "h.png") + " " + q(dir / "n.exr") + " --strength 12").code, 0);
    ASSERT_EQ(n2h(q(dir / "n.exr") + " " + q(dir / "t.exr") + " --units texels").code, 0);
    // The library's own integration of the same file, lowest point moved to 0: the CLI adds only that.
    normalmap::IntegrateOptions o;
    ImageF expected = normalmap::integrateSlopes(
        normalmap::slopesOf(normalmap::decodeNormals(io::readImageFloat(dir / "n.exr")), GreenAxis::YUp), o);
    const float low = *std::min_element(expected.pixels.begin(), expected.pixels.end());
    const ImageF texels = io::readImageFloat(dir / "t.exr");
    ASSERT_EQ(texels.pixels.size(), expected.pixels.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < texels.pixels.size(); ++i) worst = std::max(worst, double(std::abs(texels.pixels[i] - (expected.pixels[i] - low))));
    EXPECT_LT(worst, 1e-5);
    EXPECT_EQ(*std::min_element(texels.pixels.begin(), texels.pixels.end()), 0.0f);
    // The float round trip in texels: the input heights times 12, up to a constant, within 1e-3 texels.
    const Image16 h = heights16();
    double meanDiff = 0.0;
    for (std::size_t i = 0; i < h.pixels.size(); ++i) meanDiff += texels.pixels[i] - 12.0 * h.pixels[i] / 65535.0;
    meanDiff /= double(h.pixels.size());
    double rms = 0.0;
    for (std::size_t i = 0; i < h.pixels.size(); ++i) {
        const double d = texels.pixels[i] - 12.0 * h.pixels[i] / 65535.0 - meanDiff;
        rms += d * d;
    }
    std::printf("normal2height float round trip: RMS %.2e texels\n", std::sqrt(rms / double(h.pixels.size())));
    EXPECT_LT(std::sqrt(rms / double(h.pixels.size())), 3e-6); // measured 1.0e-6 (float EXR heights, float FFTs)
    CliRun tooSmall = n2h(q(dir / "n.exr") + " " + q(dir / "s.png") + " --strength 2");
    EXPECT_EQ(tooSmall.code, 1);
    EXPECT_NE(tooSmall.output.find("more than --strength 2"), std::string::npos) << tooSmall.output;
    ASSERT_EQ(n2h(q(dir / "n.exr") + " " + q(dir / "s.png") + " --strength 20 --bits 8").code, 0);
    EXPECT_EQ(io::readImageInfo(dir / "s.png").bitsPerSample, 8);
    EXPECT_EQ(io::readImageInfo(dir / "s.png").find("wrinkle:strength").substr(0, 2), "20");
}

TEST(Normal2HeightCli, BadInputsAndUsageMistakes) {
    auto dir = test::outputDir("Normal2HeightCli_bad");
    std::ofstream(dir / "garbage.png") << "not a png at all";
    ImageF nan(16, 16, 3, 0.0f);
    for (std::size_t i = 2; i < nan.pixels.size(); i += 3) nan.pixels[i] = 1.0f;
    nan.at(3, 9, 1) = INFINITY;
    io::writeImage(dir / "inf.exr", nan);
    Image8 one(1, 1, 3);
    one.pixels = {128, 128, 255};
    io::writeImage(dir / "one.png", one);
    const std::string out = q(dir / "h.png");
    const std::vector<std::tuple<std::string, int, std::string>> cases = {
        {q(dir / "missing.png") + " " + out, 1, "missing.png: no such file"},
        {q(dir / "garbage.png") + " " + out, 1, "garbage.png: cannot read"},
        {q(dir / "inf.exr") + " " + out, 1, "inf.exr: texel (3, 9) is not finite"},
        {q(test::sharedAsset("ambientCG_Chip005_1K/Chip005_1K_Color.jpg")) + " " + out, 1, "does not look like a normal map"},
        {q(dir / "one.png"), 2, "expects two paths"},
        {q(dir / "one.png") + " " + q(dir / "h.jpg"), 2, "HEIGHT must end in .png"},
        {q(dir / "one.png") + " " + out + " --units texels", 2, "--units texels needs .exr"},
        {q(dir / "one.png") + " " + out + " --filter laplace", 2, "valid: central, sobel, scharr, exact"},
        {q(dir / "one.png") + " " + out + " --y-up --y-down", 2, "contradict"},
        {q(dir / "one.png") + " " + q(dir / "one.png"), 2, "refusing to overwrite the normal map"},
    };
    for (const auto& [arguments, code, message] : cases) {
        CliRun r = n2h(arguments);
        EXPECT_EQ(r.code, code) << arguments << "\n" << r.output;
        EXPECT_NE(r.output.find(message), std::string::npos) << arguments << "\n" << r.output;
    }
    EXPECT_EQ(test::filesIn(dir), (std::vector<std::string>{"garbage.png", "inf.exr", "one.png"}));
    // A 1x1 map is flat: it integrates to one height, 0.
    ASSERT_EQ(n2h(q(dir / "one.png") + " " + out).code, 0);
    EXPECT_EQ(io::readImage16(dir / "h.png").pixels, std::vector<std::uint16_t>{0});
}

} // namespace
} // namespace wrinkle
