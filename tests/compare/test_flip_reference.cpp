// LDR-FLIP (compare/flip.h) against NVIDIA's own implementation: the values in
// tests/compare/flip_reference/expected.txt were computed by the flip-evaluator package (README there).
#include "compare/flip.h"
#include "io/image_io.h"
#include "support/test_env.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace wrinkle {
namespace {

namespace fs = std::filesystem;

struct Spot {
    int x, y;
    double error;
};

struct ReferencePair {
    std::string name;
    double mean = 0, weightedMedian = 0, weightedQuartile1 = 0, weightedQuartile3 = 0, min = 0, max = 0;
    std::vector<Spot> spots;
};

fs::path referenceDir() {
    return test::sourceDir() / "tests/compare/flip_reference";
}

std::vector<ReferencePair> readExpected() {
    std::ifstream in(referenceDir() / "expected.txt");
    EXPECT_TRUE(in) << "cannot read " << (referenceDir() / "expected.txt");
    std::vector<ReferencePair> pairs;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string kind, name;
        words >> kind >> name;
        if (kind == "pair") {
            ReferencePair p{name};
            words >> p.mean >> p.weightedMedian >> p.weightedQuartile1 >> p.weightedQuartile3 >> p.min >>
                p.max;
            EXPECT_TRUE(words) << line;
            pairs.push_back(p);
        } else if (kind == "spot") {
            Spot s{};
            words >> s.x >> s.y >> s.error;
            EXPECT_TRUE(words && !pairs.empty() && pairs.back().name == name) << line;
            if (!pairs.empty()) pairs.back().spots.push_back(s);
        }
    }
    return pairs;
}

struct Loaded {
    Image8 reference, test;
};

Loaded load(const std::string& name) {
    return {io::readImage8(referenceDir() / (name + ".ref.png")),
            io::readImage8(referenceDir() / (name + ".test.png"))};
}

compare::FlipOptions withPpd(float ppd) {
    compare::FlipOptions o;
    o.pixelsPerDegree = ppd;
    return o;
}

TEST(FlipReference, TheStoredSetIsComplete) {
    // 11 pairs: five wrinkle renders against a wrong variant, noise, an edge shift, a colour shift, the
    // gamut's corners, an image smaller than the filters, and an identical pair.
    auto pairs = readExpected();
    ASSERT_EQ(pairs.size(), 11u);
    for (const auto& p : pairs)
        EXPECT_EQ(p.spots.size(), 4u) << p.name;
}

TEST(FlipReference, DefaultObserverIsTheReferences) {
    // The reference prints 67 and returns 67.02064514160156 (its parameters dictionary).
    EXPECT_FLOAT_EQ(compare::kFlipDefaultPixelsPerDegree, 67.02064514160156f);
}

TEST(FlipReference, MeanAgreesWithNvidiasOnEveryPair) {
    double worst = 0;
    for (const auto& p : readExpected()) {
        Loaded images = load(p.name);
        compare::FlipStats s = compare::flipStats(compare::flipErrorMap(images.reference, images.test));
        EXPECT_NEAR(s.mean, p.mean, 1e-3) << p.name; // the contract
        // Measured: 3.0e-6 at most (fragment-unnormalised; the reference sums its mean in float), most
        // pairs under 1e-6 (expected.txt keeps 6 decimals).
        EXPECT_NEAR(s.mean, p.mean, 1e-5) << p.name;
        worst = std::max(worst, std::fabs(s.mean - p.mean));
        EXPECT_EQ(s.pixels, (long long)images.reference.width * images.reference.height);
    }
    std::printf("largest |mean - reference| over the pairs: %.2g\n", worst);
}

// Measured: weighted percentiles within 1.2e-6, min and max within 1.2e-6 (both on noise).
TEST(FlipReference, PooledValuesAgreeWithTheReferenceTool) {
    for (const auto& p : readExpected()) {
        Loaded images = load(p.name);
        compare::FlipStats s = compare::flipStats(compare::flipErrorMap(images.reference, images.test));
        EXPECT_NEAR(s.weightedMedian, p.weightedMedian, 1e-5) << p.name;
        EXPECT_NEAR(s.weightedQuartile1, p.weightedQuartile1, 1e-5) << p.name;
        EXPECT_NEAR(s.weightedQuartile3, p.weightedQuartile3, 1e-5) << p.name;
        EXPECT_NEAR(s.min, p.min, 1e-5) << p.name;
        EXPECT_NEAR(s.max, p.max, 1e-5) << p.name;
    }
}

// Four pixels per pair: the worst, the centre, the top-right corner, the 90th-percentile pixel.
// Measured: 2.3e-6 at most.
TEST(FlipReference, ErrorMapAgreesAtTheStoredPixels) {
    double worst = 0;
    int checked = 0;
    for (const auto& p : readExpected()) {
        Loaded images = load(p.name);
        ImageF map = compare::flipErrorMap(images.reference, images.test);
        for (const Spot& spot : p.spots) {
            EXPECT_NEAR(map.at(spot.x, spot.y), spot.error, 1e-5)
                << p.name << " at " << spot.x << "," << spot.y;
            worst = std::max(worst, std::fabs(map.at(spot.x, spot.y) - spot.error));
            ++checked;
        }
    }
    EXPECT_EQ(checked, 44);
    std::printf("largest |error - reference| at the %d stored pixels: %.2g\n", checked, worst);
}

// Must-fail twin of the mean test: the same code for another observer (half the pixels per degree: the
// display seen from half as far) misses the reference by more than 1e-3 on every pair that differs.
// Measured misses: 1.1e-3 (msaa-edges, whose few thin edge errors barely depend on the filter width) to
// 0.18 (tiny).
TEST(FlipReference, AnotherObserverMissesTheReference) {
    int missed = 0, differing = 0;
    for (const auto& p : readExpected()) {
        if (p.mean == 0.0) continue;
        ++differing;
        Loaded images = load(p.name);
        compare::FlipStats s =
            compare::flipStats(compare::flipErrorMap(images.reference, images.test, withPpd(67.02f / 2)));
        std::printf("%-22s reference %.6f, at 33.5 ppd %.6f\n", p.name.c_str(), p.mean, s.mean);
        EXPECT_GT(std::fabs(s.mean - p.mean), 1e-3) << p.name;
        missed += std::fabs(s.mean - p.mean) > 1e-3;
    }
    EXPECT_EQ(differing, 10);
    EXPECT_EQ(missed, differing);
}

TEST(FlipReference, MagmaPictureIsTheOneTheReferenceToolWrites) {
    Loaded images = load("edge-shift");
    Image8 ours = compare::flipMagma(compare::flipErrorMap(images.reference, images.test));
    Image8 theirs = io::readImage8(referenceDir() / "edge-shift.flip-magma.png");
    ASSERT_EQ(theirs.channels, 3);
    ASSERT_EQ(ours.width, theirs.width);
    ASSERT_EQ(ours.height, theirs.height);
    long long same = 0, coloured = 0;
    for (int y = 0; y < ours.height; ++y)
        for (int x = 0; x < ours.width; ++x) {
            int worst = 0;
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(ours.at(x, y, c) - theirs.at(x, y, c)));
            same += worst == 0;
            coloured += theirs.at(x, y, 0) > 10;
        }
    // Measured: all 30000 identical; 3248 pixels with red above 10, where the edges moved.
    EXPECT_EQ(same, ours.width * ours.height);
    EXPECT_GT(coloured, 3200);
    EXPECT_LT(coloured, 3300);
}

// An independent oracle: on uniform images every filter keeps the colour and no feature differs, so FLIP
// is the remapped, Hunt-adjusted HyAB distance alone. Worked out in double precision from the paper's
// equations (sRGB decode, the sRGB/D65 XYZ matrix to 7 digits, CIELab, Hunt, HyAB, ^0.7; cmax = 41.2763
// from green (0,1,0) to blue (0,0,1), HyAB 203.303), not from either implementation.
TEST(FlipReference, UniformPairsGiveTheHandWorkedColourTerm) {
    struct Case {
        std::uint8_t a[3], b[3];
        double flip;
    } cases[] = {{{0, 0, 0}, {255, 255, 255}, 0.967383},        // HyAB 100.011, above the knee
                 {{128, 128, 128}, {160, 160, 160}, 0.333050},  // HyAB 12.2843
                 {{255, 0, 0}, {0, 255, 0}, 0.986661},          // HyAB 158.462
                 {{100, 150, 200}, {100, 150, 210}, 0.153588}}; // HyAB 4.0657
    for (const Case& c : cases) {
        Image8 a(16, 12, 3), b(16, 12, 3);
        for (int i = 0; i < 16 * 12; ++i)
            for (int ch = 0; ch < 3; ++ch)
                a.pixels[3 * i + ch] = c.a[ch], b.pixels[3 * i + ch] = c.b[ch];
        ImageF map = compare::flipErrorMap(a, b);
        float lo = *std::min_element(map.pixels.begin(), map.pixels.end());
        float hi = *std::max_element(map.pixels.begin(), map.pixels.end());
        // Measured: within 5e-6, and 3.5e-5 for the smallest difference, where the float residue of the
        // derivative filters on a flat image (~1e-8, square-rooted twice) lifts the exponent's base.
        EXPECT_NEAR(lo, c.flip, 1e-4) << int(c.a[0]) << " vs " << int(c.b[0]);
        EXPECT_NEAR(hi, c.flip, 1e-4) << int(c.a[0]) << " vs " << int(c.b[0]);
        std::printf("uniform: hand %.6f, ours %.6f..%.6f\n", c.flip, lo, hi);
    }
}

} // namespace
} // namespace wrinkle
