// `wrinkle compare` as a user runs it, without a GPU: its JSON (PSNR of identical images, FLIP), the
// --max-flip threshold, --flip-map in both forms, and bad FLIP arguments.
#include "compare/flip.h"
#include "io/image_io.h"
#include "support/test_env.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

namespace wrinkle {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

test::CliRun compareCli(const std::string& arguments) {
    return test::runWrinkle("compare " + arguments);
}
std::string q(const fs::path& p) {
    return test::quoted(p);
}

Image8 randomImage(int w, int h, unsigned seed) {
    std::mt19937 rng(seed);
    Image8 image(w, h, 3);
    for (auto& v : image.pixels)
        v = std::uint8_t(rng() & 0xff);
    return image;
}

fs::path referencePair(const std::string& name, const char* which) {
    return test::sourceDir() / "tests/compare/flip_reference" / (name + "." + which + ".png");
}

// Issue 13, defect 4: the JSON of identical images held PSNR as printf("%.4f", 1e300), 301 digits.
TEST(CompareCli, IdenticalImagesGiveANullPsnrInJsonAndInfInTheLine) {
    auto dir = test::outputDir("CompareCliPsnr");
    io::writeImage(dir / "a.png", randomImage(24, 16, 1));
    test::CliRun json = compareCli(q(dir / "a.png") + " " + q(dir / "a.png") + " --json");
    ASSERT_EQ(json.code, 0) << json.output;
    Json j = Json::parse(json.output);
    EXPECT_TRUE(j["psnr"].is_null()) << json.output;
    EXPECT_EQ(j["rmse"].get<double>(), 0.0);
    EXPECT_LT(json.output.size(), 500u) << "no 300-digit numbers: " << json.output;
    test::CliRun line = compareCli(q(dir / "a.png") + " " + q(dir / "a.png"));
    EXPECT_NE(line.output.find("psnr inf dB"), std::string::npos) << line.output;
    EXPECT_NE(compareCli("--help").output.find("is null there, JSON having no infinity"), std::string::npos);
    // Twin: one differing channel of one pixel gives a finite PSNR, a number in the JSON:
    // rmse = sqrt(40^2 / (24*16*3)) = 1.1785, psnr = 20 log10(255 / 1.1785) = 46.70 dB.
    Image8 b = randomImage(24, 16, 1);
    b.at(3, 4, 1) = std::uint8_t(b.at(3, 4, 1) > 127 ? b.at(3, 4, 1) - 40 : b.at(3, 4, 1) + 40);
    io::writeImage(dir / "b.png", b);
    Json differ =
        Json::parse(compareCli(q(dir / "a.png") + " " + q(dir / "b.png") + " --json --max-abs 255").output);
    ASSERT_TRUE(differ["psnr"].is_number());
    EXPECT_NEAR(differ["psnr"].get<double>(), 46.70, 0.01);
}

TEST(CompareCli, FlipInTheLineAndTheJsonIsTheLibrarysAndTheReferences) {
    const fs::path ref = referencePair("edge-shift", "ref"), test = referencePair("edge-shift", "test");
    compare::FlipStats library =
        compare::flipStats(compare::flipErrorMap(io::readImage8(ref), io::readImage8(test)));
    test::CliRun json = compareCli(q(ref) + " " + q(test) + " --json");
    ASSERT_EQ(json.code, 1) << json.output; // over the default --max-mean 1 (1.07)
    Json flip = Json::parse(json.output)["flip"];
    EXPECT_NEAR(flip["mean"].get<double>(), library.mean, 1e-6);
    EXPECT_NEAR(flip["mean"].get<double>(), 0.029402, 1e-5) << "flip-evaluator 1.7 (expected.txt)";
    EXPECT_NEAR(flip["weighted_median"].get<double>(), 0.323568, 1e-5);
    EXPECT_EQ(flip["max_at"], Json::array({176, 20}));
    EXPECT_NEAR(flip["pixels_per_degree"].get<double>(), 67.0206, 1e-4);
    test::CliRun line = compareCli(q(ref) + " " + q(test));
    EXPECT_NE(line.output.find("flip 0.0294 (weighted median 0.3236"), std::string::npos) << line.output;
}

// The edge-shift pair's mean FLIP is 0.029402: a bound above passes, one below fails and says why.
TEST(CompareCli, MaxFlipPassesAboveAndFailsBelowTheMeasuredMean) {
    const std::string pair =
        q(referencePair("edge-shift", "ref")) + " " + q(referencePair("edge-shift", "test"));
    test::CliRun pass = compareCli(pair + " --max-flip 0.0295");
    EXPECT_EQ(pass.code, 0) << pass.output;
    test::CliRun fail = compareCli(pair + " --max-flip 0.0293");
    EXPECT_EQ(fail.code, 1) << fail.output;
    EXPECT_NE(fail.output.find("over threshold: max-flip 0.029402 vs 0.0293"), std::string::npos)
        << fail.output;
    // --max-flip alone replaces the default --max-mean 1, which this pair's 1.07 would fail.
    EXPECT_EQ(fail.output.find("max-mean"), std::string::npos) << fail.output;
}

TEST(CompareCli, FlipMapIsTheMagmaPictureOrTheFloatErrors) {
    auto dir = test::outputDir("CompareCliFlipMap");
    const fs::path ref = referencePair("torus-flip-green", "ref"),
                   test = referencePair("torus-flip-green", "test");
    const ImageF map = compare::flipErrorMap(io::readImage8(ref), io::readImage8(test));
    test::CliRun run =
        compareCli(q(ref) + " " + q(test) + " --flip-map " + q(dir / "flip.png") + " --max-flip 1");
    ASSERT_EQ(run.code, 0) << run.output;
    EXPECT_EQ(io::readImage8(dir / "flip.png").pixels, compare::flipMagma(map).pixels);
    ASSERT_EQ(
        compareCli(q(ref) + " " + q(test) + " --flip-map " + q(dir / "flip.exr") + " --max-flip 1").code, 0);
    ImageF values = io::readImageFloat(dir / "flip.exr");
    ASSERT_EQ(values.channels, 1);
    EXPECT_EQ(values.pixels, map.pixels);
    // Twin: another observer's map differs (the flag reaches the computation).
    ASSERT_EQ(compareCli(q(ref) + " " + q(test) + " --flip-ppd 33.5 --flip-map " + q(dir / "far.exr") +
                         " --max-flip 1")
                  .code,
              0);
    EXPECT_NE(io::readImageFloat(dir / "far.exr").pixels, map.pixels);
}

TEST(CompareCli, BadFlipArgumentsAndAnUnwritableMapExitTwoWithOneLine) {
    auto dir = test::outputDir("CompareCliFlipBad");
    io::writeImage(dir / "a.png", randomImage(20, 20, 3));
    const std::string pair = q(dir / "a.png") + " " + q(dir / "a.png");
    for (const char* ppd : {"0", "-1", "1001", "nan", "many"}) {
        test::CliRun r = compareCli(pair + " --flip-ppd " + ppd);
        EXPECT_EQ(r.code, 2) << ppd << ": " << r.output;
        EXPECT_NE(r.output.find("--flip-ppd"), std::string::npos) << r.output;
    }
    fs::create_directories(dir / "taken.png"); // a folder where the map should go: the rename must fail
    test::CliRun r = compareCli(pair + " --flip-map " + q(dir / "taken.png"));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("taken.png"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
    EXPECT_EQ(test::filesIn(dir), (std::vector<std::string>{"a.png", "taken.png"}))
        << "no temporary file left";
}

} // namespace
} // namespace wrinkle
