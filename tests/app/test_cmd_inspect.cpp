// `wrinkle inspect` and `render --normal`'s convention warning, run as a user runs them: the real binary,
// real files, exit codes, JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/height_to_normal.h"
#include "core/srgb.h"
#include "io/image_io.h"
#include "support/test_env.h"

namespace wrinkle {
namespace {

namespace fs = std::filesystem;
using test::CliRun;

CliRun inspect(const std::string& arguments) { return test::runWrinkle("inspect " + arguments); }
std::string q(const fs::path& p) { return test::quoted(p); }

nlohmann::json jsonOf(const CliRun& r) {
    const auto start = r.output.find('{');
    return nlohmann::json::parse(r.output.substr(start == std::string::npos ? 0 : start));
}

// An egg crate: mixed second derivatives everywhere, so the convention shows.
Image8 eggCrate(GreenAxis green, int n = 128) {
    ImageF h(n, n, 1);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) h.at(x, y) = float(0.5 + 0.5 * std::sin(x * 0.19635) * std::sin(y * 0.19635));
    HeightToNormalOptions o;
    o.strength = 24.0f;
    o.green = green;
    return heightToNormal<std::uint8_t>(h, o);
}

fs::path chip(const char* name) { return test::sharedAsset(std::string("ambientCG_Chip005_1K/Chip005_1K_") + name + ".jpg"); }

TEST(InspectCli, TellsTheConventionOfChip005AndOfHeight2NormalOutput) {
    auto dir = test::outputDir("InspectCli_convention");
    CliRun gl = inspect(q(chip("NormalGL")) + " --json");
    CliRun dx = inspect(q(chip("NormalDX")) + " --json");
    EXPECT_EQ(jsonOf(gl)["verdict"], "gl") << gl.output;
    EXPECT_EQ(jsonOf(dx)["verdict"], "dx") << dx.output;
    // Its one fault: the JPEG's vectors are not unit length (measured 90 % of texels).
    EXPECT_EQ(gl.code, 1);
    ASSERT_EQ(jsonOf(gl)["faults"].size(), 1u) << gl.output;
    EXPECT_NE(jsonOf(gl)["faults"][0].get<std::string>().find("non-unit"), std::string::npos);

    ASSERT_EQ(test::runWrinkle("height2normal " + q(test::sharedAsset("ambientCG_Chip005_1K/Chip005_1K_Displacement.jpg")) +
                               " " + q(dir / "up.png") + " --strength 3").code, 0);
    ASSERT_EQ(test::runWrinkle("height2normal " + q(test::sharedAsset("ambientCG_Chip005_1K/Chip005_1K_Displacement.jpg")) +
                               " " + q(dir / "down.png") + " --strength 3 --y-down").code, 0);
    CliRun up = inspect(q(dir / "up.png"));
    EXPECT_EQ(up.code, 0) << up.output;
    EXPECT_NE(up.output.find("convention: OpenGL (y-up)"), std::string::npos) << up.output;
    EXPECT_NE(up.output.find("no faults"), std::string::npos);
    CliRun down = inspect(q(dir / "down.png") + " --json");
    EXPECT_EQ(down.code, 0) << down.output;
    EXPECT_EQ(jsonOf(down)["verdict"], "dx");
    EXPECT_GT(jsonOf(down)["curl"]["ratio"].get<double>(), 18.0); // measured 22.4
    // Twin: --expect the other convention, or metadata that contradicts the slopes, is a fault.
    CliRun expected = inspect(q(dir / "up.png") + " --expect dx");
    EXPECT_EQ(expected.code, 1);
    EXPECT_NE(expected.output.find("fault: convention: expected DirectX (y-down), the slopes say OpenGL"), std::string::npos)
        << expected.output;
    io::WriteOptions lie;
    lie.metadata = {{"wrinkle:convention", "y-down"}};
    io::writeImage(dir / "lying.png", io::readImage8(dir / "up.png"), lie);
    CliRun lying = inspect(q(dir / "lying.png"));
    EXPECT_EQ(lying.code, 1);
    EXPECT_NE(lying.output.find("the metadata wrinkle:convention says DirectX (y-down), the slopes say OpenGL"),
              std::string::npos) << lying.output;
}

TEST(InspectCli, FlagsAnSrgbEncodedMapSaysUndecidedForAFlatOneAndFixesConventions) {
    auto dir = test::outputDir("InspectCli_faults");
    Image8 map = eggCrate(GreenAxis::YUp), encoded = map;
    for (auto& v : encoded.pixels) v = toUnorm8(srgbEncode(float(v) / 255.0f));
    io::writeImage(dir / "map.png", map);
    io::writeImage(dir / "srgb.png", encoded);
    Image8 flat(64, 64, 3);
    for (std::size_t i = 0; i < flat.pixels.size(); i += 3) flat.pixels[i] = 128, flat.pixels[i + 1] = 128, flat.pixels[i + 2] = 255;
    io::writeImage(dir / "flat.png", flat);

    CliRun clean = inspect(q(dir / "map.png"));
    EXPECT_EQ(clean.code, 0) << clean.output;
    CliRun srgb = inspect(q(dir / "srgb.png"));
    EXPECT_EQ(srgb.code, 1) << srgb.output;
    EXPECT_NE(srgb.output.find("fault: sRGB: the texels went through an sRGB encode"), std::string::npos) << srgb.output;
    CliRun f = inspect(q(dir / "flat.png") + " --json");
    EXPECT_EQ(f.code, 0) << f.output;
    EXPECT_TRUE(jsonOf(f)["verdict"].is_null()) << f.output;

    // --fix: GL -> DX flips green (each code within one of 255 - g: the vectors are renormalised first);
    // the sRGB map comes back to within a code or two of the original.
    CliRun fix = inspect(q(dir / "map.png") + " --fix " + q(dir / "dx.png") + " --to dx");
    ASSERT_EQ(fix.code, 0) << fix.output;
    const Image8 dx = io::readImage8(dir / "dx.png");
    int worstGreen = 0;
    for (std::size_t i = 1; i < dx.pixels.size(); i += 3) worstGreen = std::max(worstGreen, std::abs(dx.pixels[i] - (255 - map.pixels[i])));
    EXPECT_LE(worstGreen, 1);
    EXPECT_EQ(io::readImageInfo(dir / "dx.png").find("wrinkle:convention"), "y-down");
    EXPECT_EQ(jsonOf(inspect(q(dir / "dx.png") + " --json"))["verdict"], "dx");
    ASSERT_EQ(inspect(q(dir / "srgb.png") + " --fix " + q(dir / "unsrgb.png") + " --to gl").code, 1); // faults listed
    const Image8 restored = io::readImage8(dir / "unsrgb.png");
    int worst = 0;
    for (std::size_t i = 0; i < map.pixels.size(); ++i) worst = std::max(worst, std::abs(restored.pixels[i] - map.pixels[i]));
    EXPECT_LE(worst, 3); // measured 2: sRGB's 8-bit steps are coarse near black
    EXPECT_EQ(inspect(q(dir / "unsrgb.png")).code, 0);
    // An undecided map with nothing declared cannot be fixed without --from.
    CliRun undecided = inspect(q(dir / "flat.png") + " --fix " + q(dir / "flatdx.png") + " --to dx");
    EXPECT_EQ(undecided.code, 2);
    EXPECT_NE(undecided.output.find("give --from gl|dx"), std::string::npos) << undecided.output;
    EXPECT_EQ(inspect(q(dir / "flat.png") + " --fix " + q(dir / "flatdx.png") + " --to dx --from gl").code, 0);
}

TEST(InspectCli, BadInputsSayWhatIsWrongAndExitTwoOrOne) {
    auto dir = test::outputDir("InspectCli_bad");
    std::ofstream(dir / "garbage.png") << "not a png at all";
    io::writeImage(dir / "one.png", Image8(1, 1, 3, 128));
    ImageF nan(16, 16, 3, 0.0f);
    for (std::size_t i = 2; i < nan.pixels.size(); i += 3) nan.pixels[i] = 1.0f;
    nan.at(5, 7, 0) = std::nanf("");
    io::writeImage(dir / "nan.exr", nan);
    io::writeImage(dir / "grey.png", Image8(32, 32, 1, 90));
    const std::vector<std::tuple<std::string, int, std::string>> cases = {
        {q(dir / "missing.png"), 2, "missing.png: no such file"},
        {q(dir / "garbage.png"), 2, "garbage.png: cannot read"},
        {q(dir / "one.png"), 2, "1x1 is too small to inspect"},
        {q(dir / "nan.exr"), 1, "fault: non-finite: 1 texels hold NaN or Inf (first at (5, 7))"},
        {q(chip("Color")), 1, "fault: not a normal map: only 14.1 % of texels"},
        {q(dir / "grey.png"), 1, "fault: not a normal map: one channel"},
        {"", 2, "expects one path"},
        {q(dir / "grey.png") + " --fix " + q(dir / "x.png"), 2, "--fix needs --to"},
        {q(dir / "grey.png") + " --to gl", 2, "only go with --fix"},
        {q(dir / "grey.png") + " --fix " + q(dir / "x.jpg") + " --to gl", 2, "must end in .png"},
        {q(dir / "grey.png") + " --fix " + q(dir / "grey.png") + " --to gl", 2, "refusing to overwrite MAP"},
        {q(dir / "grey.png") + " --expect opengl", 2, "valid: gl, dx"},
    };
    for (const auto& [arguments, code, message] : cases) {
        CliRun r = inspect(arguments);
        EXPECT_EQ(r.code, code) << arguments << "\n" << r.output;
        EXPECT_NE(r.output.find(message), std::string::npos) << arguments << "\n" << r.output;
    }
    EXPECT_EQ(test::filesIn(dir), (std::vector<std::string>{"garbage.png", "grey.png", "nan.exr", "one.png"}));
}

TEST(RenderNormalWarning, WarnsWhenTheMapsConventionDisagreesWithTheFlag) {
    auto dir = test::outputDir("RenderNormalWarning");
    io::writeImage(dir / "dx.png", eggCrate(GreenAxis::YDown));
    const std::string base = "render --scene plane --mode normalmap-tangent --size 32x32 --normal " + q(dir / "dx.png");
    CliRun wrong = test::runWrinkle(base + " -o " + q(dir / "a.png"));
    ASSERT_EQ(wrong.code, 0) << wrong.output;
    EXPECT_NE(wrong.output.find("warning: " + (dir / "dx.png").string() + " looks like DirectX (y-down)"), std::string::npos)
        << wrong.output;
    CliRun right = test::runWrinkle(base + " --normal-convention dx -o " + q(dir / "b.png"));
    ASSERT_EQ(right.code, 0) << right.output;
    EXPECT_EQ(right.output.find("warning:"), std::string::npos) << right.output;
}

} // namespace
} // namespace wrinkle
