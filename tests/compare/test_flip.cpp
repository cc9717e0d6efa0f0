// compare/flip.h beyond the reference values: bands and threads, bad input, pooling and the magma picture.
#include "compare/flip.h"
#include "compare/magma.h"
#include "support/test_env.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <string>
#include <vector>

namespace wrinkle {
namespace {

Image8 randomImage(int w, int h, int channels, unsigned seed) {
    std::mt19937 rng(seed);
    Image8 image(w, h, channels);
    for (auto& v : image.pixels)
        v = std::uint8_t(rng() & 0xff);
    return image;
}

// A smooth picture with a few hard edges: what renders look like, unlike white noise.
Image8 shapes(int w, int h, int shift) {
    Image8 image(w, h, 4, 255);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool disc =
                (x - w / 3 - shift) * (x - w / 3 - shift) + (y - h / 2) * (y - h / 2) < h * h / 9;
            image.at(x, y, 0) = disc ? 220 : std::uint8_t(x * 255 / w);
            image.at(x, y, 1) = disc ? 60 : std::uint8_t(y * 255 / h);
            image.at(x, y, 2) = std::uint8_t(100 + (x + y) % 50);
        }
    return image;
}

compare::FlipOptions threads(int n) {
    compare::FlipOptions o;
    o.threads = n;
    return o;
}

TEST(Flip, EveryBandSplitGivesTheSameMapBitForBit) {
    Image8 a = shapes(203, 131, 0), b = shapes(203, 131, 2);
    ImageF one = compare::flipErrorMap(a, b, threads(1));
    for (int n : {2, 3, 7})
        EXPECT_EQ(compare::flipErrorMap(a, b, threads(n)).pixels, one.pixels) << n << " threads";
    // Twin: one changed pixel of the test does change the map (the comparison above can fail).
    b.at(150, 20, 1) ^= 0x40;
    EXPECT_NE(compare::flipErrorMap(a, b, threads(3)).pixels, one.pixels);
}

TEST(Flip, FourAndEightLanesGiveTheSameBits) {
    Image8 a = shapes(203, 131, 0), b = shapes(203, 131, 2);
    compare::FlipOptions four;
    four.widestSimd = false;
    ImageF wide = compare::flipErrorMap(a, b), narrow = compare::flipErrorMap(a, b, four);
    EXPECT_EQ(wide.pixels, narrow.pixels);
    if (!__builtin_cpu_supports("avx2"))
        std::printf(
            "this CPU has no AVX2: both maps took the 4-lane path, so this checked determinism only\n");
}

TEST(Flip, IsSymmetricAndZeroOnIdenticalImages) {
    Image8 a = randomImage(40, 30, 3, 1), b = randomImage(40, 30, 4, 2);
    EXPECT_EQ(compare::flipErrorMap(a, b).pixels, compare::flipErrorMap(b, a).pixels);
    compare::FlipStats same = compare::flipStats(compare::flipErrorMap(a, a));
    EXPECT_EQ(same.max, 0.0);
    EXPECT_EQ(same.pixels, 40 * 30);
    // Twin: the random pair is far from zero (measured mean 0.476).
    compare::FlipStats differ = compare::flipStats(compare::flipErrorMap(a, b));
    EXPECT_GT(differ.mean, 0.45);
    EXPECT_LT(differ.mean, 0.50);
}

TEST(Flip, MapStaysInTheUnitRangeOnAnyInput) {
    for (auto [w, h] : {std::pair{1, 1}, {1, 40}, {37, 1}, {3, 2}}) {
        ImageF map =
            compare::flipErrorMap(randomImage(w, h, 3, unsigned(w * 100 + h)), randomImage(w, h, 3, 7));
        ASSERT_EQ(map.pixels.size(), std::size_t(w) * h);
        for (float e : map.pixels) {
            EXPECT_TRUE(std::isfinite(e)) << w << "x" << h;
            EXPECT_GE(e, 0.0f);
            EXPECT_LE(e, 1.0f);
        }
    }
    EXPECT_TRUE(compare::flipErrorMap(Image8(0, 0, 3), Image8(0, 0, 3)).empty());
    EXPECT_EQ(compare::flipStats(ImageF(0, 0, 1)).pixels, 0);
}

TEST(Flip, RefusesWhatItCannotCompareWithOneLine) {
    Image8 a(8, 8, 3), b(8, 9, 3);
    EXPECT_EQ(test::errorOf([&] { compare::flipErrorMap(a, b); }),
              "FLIP: images differ in size: reference 8x8, test 8x9");
    EXPECT_EQ(test::errorOf([&] { compare::flipErrorMap(a, Image8(8, 8, 2)); }),
              "FLIP: images need at least 3 channels (RGB)");
    for (float ppd : {0.0f, -3.0f, NAN, INFINITY, 1001.0f}) {
        compare::FlipOptions o;
        o.pixelsPerDegree = ppd;
        EXPECT_NE(test::errorOf([&] {
                      compare::flipErrorMap(a, a, o);
                  }).find("pixels per degree must be in (0, 1000]"),
                  std::string::npos)
            << ppd;
    }
    compare::FlipOptions extreme;
    for (float ppd : {0.01f, 1000.0f}) { // the filters shrink to one tap, or grow to 136
        extreme.pixelsPerDegree = ppd;
        ImageF map = compare::flipErrorMap(shapes(30, 20, 0), shapes(30, 20, 3), extreme);
        for (float e : map.pixels)
            ASSERT_TRUE(std::isfinite(e)) << ppd;
    }
}

TEST(Flip, WeightedPercentileIsTheReferenceToolsByHand) {
    // Sorted 0.1 0.2 0.3 0.4, total 1: running sums 0.1 0.3 0.6 1.0 first pass 0.25, 0.5, 0.75 at 0.2, 0.3,
    // 0.4.
    EXPECT_FLOAT_EQ(float(compare::flipWeightedPercentile({0.4f, 0.1f, 0.3f, 0.2f}, 0.25)), 0.2f);
    EXPECT_FLOAT_EQ(float(compare::flipWeightedPercentile({0.4f, 0.1f, 0.3f, 0.2f}, 0.5)), 0.3f);
    EXPECT_FLOAT_EQ(float(compare::flipWeightedPercentile({0.4f, 0.1f, 0.3f, 0.2f}, 0.75)), 0.4f);
    // Nine tiny errors and one large: the plain median is 0.01, the weighted median the large error.
    std::vector<float> skewed(9, 0.01f);
    skewed.push_back(0.9f);
    EXPECT_FLOAT_EQ(float(compare::flipWeightedPercentile(skewed, 0.5)), 0.9f);
    EXPECT_EQ(compare::flipWeightedPercentile({0.0f, 0.0f}, 0.5), 0.0);
    EXPECT_EQ(compare::flipWeightedPercentile({}, 0.5), 0.0);
}

TEST(Flip, StatsPoolOnlyTheMaskedPixels) {
    ImageF map(4, 2, 1);
    map.pixels = {0.1f, 0.2f, 0.9f, 0.0f, 0.4f, 0.4f, 0.4f, 0.4f};
    compare::FlipStats all = compare::flipStats(map);
    EXPECT_EQ(all.pixels, 8);
    EXPECT_NEAR(all.mean, 2.8 / 8, 1e-7);
    EXPECT_FLOAT_EQ(float(all.max), 0.9f);
    EXPECT_EQ(all.maxX, 2);
    EXPECT_EQ(all.maxY, 0);
    compare::Mask bottom = {false, false, false, false, true, true, true, true};
    compare::FlipStats masked = compare::flipStats(map, bottom);
    EXPECT_EQ(masked.pixels, 4);
    EXPECT_NEAR(masked.mean, 0.4, 1e-7);
    EXPECT_FLOAT_EQ(float(masked.min), 0.4f);
    EXPECT_EQ(masked.maxY, 1);
    EXPECT_EQ(test::errorOf([&] { compare::flipStats(map, compare::Mask(3, true)); }),
              "FLIP: mask size does not match the error map");
}

TEST(Flip, MagmaRunsFromDarkPurpleToPaleYellow) {
    ImageF map(5, 1, 1);
    map.pixels = {0.0f, 0.5f, 1.0f, 7.0f, NAN};
    Image8 picture = compare::flipMagma(map);
    ASSERT_EQ(picture.channels, 3);
    auto rgb = [&](int x) {
        return std::vector<int>{picture.at(x, 0, 0), picture.at(x, 0, 1), picture.at(x, 0, 2)};
    };
    // matplotlib's magma at 0, 128/255 and 1 (its _magma_data rows 0, 128, 255, times 255, rounded).
    EXPECT_EQ(rgb(0), (std::vector<int>{0, 0, 4}));
    EXPECT_EQ(rgb(1), (std::vector<int>{183, 55, 121}));
    EXPECT_EQ(rgb(2), (std::vector<int>{252, 253, 191}));
    EXPECT_EQ(rgb(3), rgb(2)) << "above 1 stays at the top";
    EXPECT_EQ(rgb(4), rgb(0)) << "NaN paints the bottom";
}

} // namespace
} // namespace wrinkle
