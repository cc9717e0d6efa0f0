// The CPU mip-chain builder (core/mip_chain.h) against values worked out by hand; each rule's test has a twin
// that runs the same real code under the other rule and must miss the hand-worked value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <stdexcept>

#include "core/half_float.h"
#include "core/height_to_normal.h"
#include "core/mip_chain.h"
#include "core/srgb.h"

namespace wrinkle {
namespace {

Image8 pixels(int w, int h, int channels, std::initializer_list<int> values) {
    Image8 image(w, h, channels);
    std::size_t i = 0;
    for (int v : values) image.pixels.at(i++) = std::uint8_t(v);
    EXPECT_EQ(i, image.pixels.size());
    return image;
}

std::vector<int> texel(const Image8& image, int x, int y) {
    std::vector<int> out;
    for (int c = 0; c < image.channels; ++c) out.push_back(image.at(x, y, c));
    return out;
}

TEST(MipChain, LevelCountAndLayout) {
    EXPECT_EQ(mipLevelCount(2048, 2048), 12u);
    EXPECT_EQ(mipLevelCount(5, 1), 3u); // 5, 2, 1
    EXPECT_EQ(mipLevelCount(1, 1), 1u);
    MipChainLayout layout = mipChainLayout({5, 3, 2, MipTexel::Unorm8}, 16);
    ASSERT_EQ(layout.levels.size(), 3u);
    EXPECT_EQ(layout.levels[1].width, 2u);
    EXPECT_EQ(layout.levels[1].height, 1u);
    EXPECT_EQ(layout.levels[1].offset, 32u); // 30 bytes of level 0, rounded up to 16
    EXPECT_EQ(layout.levels[2].offset, 48u);
    EXPECT_EQ(layout.bytes, 50u);
}

TEST(MipChain, TwoByTwoLinearRoundsHalfUp) {
    // RGBA: (0+1+2+3)/4 = 1.5 -> 2; (10+20+30+41)/4 = 25.25 -> 25; all 200 -> 200; (0+0+0+255)/4 = 63.75 -> 64.
    Image8 base = pixels(2, 2, 4, {0, 10, 200, 0, 1, 20, 200, 0, 2, 30, 200, 0, 3, 41, 200, 255});
    auto chain = mipChain(base, MipRule::Linear);
    ASSERT_EQ(chain.size(), 2u);
    EXPECT_EQ(texel(chain[1], 0, 0), (std::vector<int>{2, 25, 200, 64}));
}

TEST(MipChain, ColourAveragesLinearLight) {
    // R: 0 and 255 mean 0.5 linear, encoded 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354 -> 187.5 -> 188 (not 128).
    // G: 128 everywhere stays 128. B: one 255 in four: 0.25 linear -> 0.5371 -> 136.96 -> 137.
    // A: 0 and 255 is data, 127.5 -> 128: alpha is averaged linearly and not premultiplied.
    Image8 base = pixels(2, 2, 4, {0, 128, 0, 0, 255, 128, 0, 255, 0, 128, 0, 0, 255, 128, 255, 255});
    EXPECT_EQ(texel(mipChain(base, MipRule::Colour)[1], 0, 0), (std::vector<int>{188, 128, 137, 128}));
    // Must-fail twin: the same texels under the data rule average the codes: 128 and 64 (the old mistake of
    // filtering sRGB bytes as numbers).
    EXPECT_EQ(texel(mipChain(base, MipRule::Linear)[1], 0, 0), (std::vector<int>{128, 128, 64, 128}));
}

TEST(MipChain, ColourMeanOfBlackAndWhiteIs188) {
    Image8 base = pixels(2, 1, 1, {0, 255});
    EXPECT_EQ(mipChain(base, MipRule::Colour)[1].at(0, 0), 188);
    EXPECT_EQ(mipChain(base, MipRule::Linear)[1].at(0, 0), 128); // twin
}

TEST(MipChain, ColourEncodeIsTheNearestCodeForEveryGrey) {
    // A pair (k, k) must come back as k for every code (decode then encode is exact), and the pair (k, k+1)
    // must land on k or k+1: the table's one-step correction never skips a code.
    for (int k = 0; k < 255; ++k) {
        Image8 same = pixels(2, 1, 1, {k, k});
        ASSERT_EQ(mipChain(same, MipRule::Colour)[1].at(0, 0), k);
        int mid = mipChain(pixels(2, 1, 1, {k, k + 1}), MipRule::Colour)[1].at(0, 0);
        ASSERT_TRUE(mid == k || mid == k + 1) << k;
    }
}

TEST(MipChain, ColourAgreesWithTheSrgbCurveOnEveryPair) {
    // Second implementation: core/srgb.h's float curve (std::pow), mean in linear light, toUnorm8. One row holds
    // every pair (a, b) side by side, so level 1 holds their 65536 means.
    Image8 pairs(2 * 65536, 1, 1);
    for (int a = 0; a < 256; ++a)
        for (int b = 0; b < 256; ++b) {
            pairs.pixels[std::size_t(2 * (a * 256 + b))] = std::uint8_t(a);
            pairs.pixels[std::size_t(2 * (a * 256 + b) + 1)] = std::uint8_t(b);
        }
    auto count = [&](MipRule rule) {
        Image8 level = mipChain(pairs, rule, 1)[1];
        int differ = 0, ties = 0;
        for (int a = 0; a < 256; ++a)
            for (int b = 0; b < 256; ++b) {
                float linear = (srgbDecode(float(a) / 255.0f) + srgbDecode(float(b) / 255.0f)) / 2.0f;
                if (level.pixels[std::size_t(a * 256 + b)] == toUnorm8(srgbEncode(linear))) continue;
                ++differ;
                // On the curve's linear toe (codes <= 10) an odd a + b is a mean exactly half-way between two
                // codes: either is nearest, and float rounding picks one or the other.
                ties += std::max(a, b) <= 10 && (a + b) % 2 == 1;
            }
        return std::pair(differ, ties);
    };
    auto [differ, ties] = count(MipRule::Colour);
    EXPECT_EQ(differ, ties); // measured: 10 pairs differ, all of them exact ties
    EXPECT_LE(differ, 12);
    // Must-fail twin: the data rule's byte means miss the curve on most pairs (measured 54,142 of 65,536).
    EXPECT_GT(count(MipRule::Linear).first, 50000);
}

TEST(MipChain, OddThreeByThreeTakesEveryTexel) {
    // 3x3 -> 1x1: weights 1/3 along each axis, 1/9 per texel: a 90 in a corner is 10 (a 2:1 linear blit samples
    // the centre texel only and gives 0).
    Image8 base = pixels(3, 3, 1, {90, 0, 0, 0, 0, 0, 0, 0, 0});
    auto chain = mipChain(base, MipRule::Linear);
    ASSERT_EQ(chain.size(), 2u);
    EXPECT_EQ(chain[1].at(0, 0), 10);
    // Must-fail twin: the same texels as colour average in linear light: 90 decodes to 0.1022, a ninth of it
    // is 0.01136, encoded 0.1083 * 255 = 27.6 -> 28, not 10.
    EXPECT_EQ(mipChain(base, MipRule::Colour)[1].at(0, 0), 28);
}

TEST(MipChain, OddFiveByOneUsesThreeTapWeights) {
    // 5 -> 2: texel 0 takes (2, 2, 1)/5 of texels 0..2, texel 1 (1, 2, 2)/5 of texels 2..4:
    // (20 + 40 + 30)/5 = 18, (30 + 80 + 100)/5 = 42; then 2 -> 1: 30.
    Image8 base = pixels(5, 1, 1, {10, 20, 30, 40, 50});
    auto chain = mipChain(base, MipRule::Linear);
    ASSERT_EQ(chain.size(), 3u);
    EXPECT_EQ(texel(chain[1], 0, 0), std::vector<int>{18});
    EXPECT_EQ(texel(chain[1], 1, 0), std::vector<int>{42});
    EXPECT_EQ(chain[2].at(0, 0), 30);
    // Must-fail twin: the same bytes as colour give other values (measured 19 and 43: the mean in linear light).
    auto colour = mipChain(base, MipRule::Colour);
    EXPECT_NE(texel(colour[1], 0, 0), std::vector<int>{18});
    EXPECT_NE(texel(colour[1], 1, 0), std::vector<int>{42});
}

TEST(MipChain, FloatHeightsUseTheSameFootprint) {
    ImageF base(3, 1, 1);
    base.pixels = {0.0f, 0.3f, 0.9f};
    auto chain = mipChain(base, MipRule::Linear);
    ASSERT_EQ(chain.size(), 2u);
    EXPECT_FLOAT_EQ(chain[1].at(0, 0), 0.4f); // (0 + 0.3 + 0.9) / 3
    EXPECT_THROW(mipChain(base, MipRule::NormalKeepLength), std::invalid_argument);
}

TEST(MipChain, HalfFloatHeightsRoundToTheNearestHalf) {
    // 3x1 halves 0, 0.25, 1 -> (0 + 0.25 + 1) / 3 = 0.41667, whose nearest half is 1707/4096 = 0.416748
    // (halves in [0.25, 0.5) are 1/4096 apart; 0.41667 * 4096 = 1706.67).
    MipChainShape shape{3, 1, 1, MipTexel::Float16};
    MipChainLayout layout = mipChainLayout(shape);
    std::vector<std::byte> chain(layout.bytes);
    std::uint16_t base[3] = {floatToHalf(0.0f), floatToHalf(0.25f), floatToHalf(1.0f)};
    std::memcpy(chain.data(), base, sizeof base);
    buildMipChain(chain, shape, layout, MipRule::Linear);
    std::uint16_t level1;
    std::memcpy(&level1, chain.data() + layout.levels[1].offset, 2);
    EXPECT_EQ(halfToFloat(level1), 1707.0f / 4096.0f);
    // Must-fail twin: the same bytes read as 8-bit data are filtered per byte and miss it.
    std::vector<std::byte> bytes(mipChainLayout({6, 1, 1, MipTexel::Unorm8}).bytes);
    std::memcpy(bytes.data(), base, sizeof base);
    MipChainShape asBytes{6, 1, 1, MipTexel::Unorm8};
    buildMipChain(bytes, asBytes, mipChainLayout(asBytes), MipRule::Linear);
    std::uint16_t misread;
    std::memcpy(&misread, bytes.data() + mipChainLayout(asBytes).levels[1].offset, 2);
    EXPECT_NE(halfToFloat(misread), 1707.0f / 4096.0f);
}

// A checker of two normals tilted 36.87 degrees apart from +z either way along x: n = (+-0.6, 0, 0.8), encoded
// (204, 128, 230) and (51, 128, 230). Their mean is (0, 0, 0.8): length cos(36.87 deg) = 0.8.
Image8 opposingChecker(int size) {
    Image8 image(size, size, 4, 255);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            bool odd = (x + y) % 2 == 1;
            image.at(x, y, 0) = odd ? 51 : 204;
            image.at(x, y, 1) = 128;
            image.at(x, y, 2) = 230;
        }
    return image;
}

double decodedLength(const Image8& image, int x, int y) {
    double sum = 0.0;
    for (int c = 0; c < 3; ++c) sum += std::pow(decodeNormal8(image.at(x, y, c)), 2.0);
    return std::sqrt(sum);
}

TEST(MipChain, NormalKeepLengthKeepsTheSpread) {
    auto chain = mipChain(opposingChecker(8), MipRule::NormalKeepLength);
    ASSERT_EQ(chain.size(), 4u);
    EXPECT_NEAR(decodedLength(chain[0], 0, 0), 1.0, 0.005); // the base is unit length (8-bit: 1.0039)
    // Every mip: (128, 128, 230) -> length 0.80394 (the 8-bit codes' 0.0039 offsets from 0): cos within 0.005.
    for (std::size_t level = 1; level < chain.size(); ++level) {
        EXPECT_EQ(texel(chain[level], 0, 0), (std::vector<int>{128, 128, 230, 255})) << level;
        EXPECT_NEAR(decodedLength(chain[level], 0, 0), 0.8, 0.005) << level;
    }
    // Must-fail twin: the renormalising rule loses the spread: every mip is unit length (measured 1.00001).
    auto renormalised = mipChain(opposingChecker(8), MipRule::NormalRenormalised);
    for (std::size_t level = 1; level < renormalised.size(); ++level) {
        EXPECT_EQ(texel(renormalised[level], 0, 0), (std::vector<int>{128, 128, 255, 255})) << level;
        EXPECT_NEAR(decodedLength(renormalised[level], 0, 0), 1.0, 0.001) << level;
    }
}

TEST(MipChain, ThreadsDoNotChangeTheResult) {
    // 300x200 walks odd sizes on the way down (150x100, 75x50, 37x25, 18x12, 9x6, 4x3, 2x1, 1x1).
    Image8 base(300, 200, 4);
    std::mt19937 random(16);
    for (auto& v : base.pixels) v = std::uint8_t(random() & 0xff);
    for (MipRule rule : {MipRule::Colour, MipRule::Linear, MipRule::NormalKeepLength, MipRule::NormalRenormalised}) {
        auto one = mipChain(base, rule, 1), four = mipChain(base, rule, 4);
        ASSERT_EQ(one.size(), 9u);
        for (std::size_t level = 0; level < one.size(); ++level)
            EXPECT_EQ(one[level].pixels, four[level].pixels) << "rule " << int(rule) << " level " << level;
    }
}

TEST(MipChain, RefusesWhatItCannotFilter) {
    MipChainShape shape{4, 4, 4, MipTexel::Unorm8};
    MipChainLayout layout = mipChainLayout(shape);
    std::vector<std::byte> small(layout.bytes - 1);
    EXPECT_THROW(buildMipChain(small, shape, layout, MipRule::Linear), std::invalid_argument);
    std::vector<std::byte> enough(layout.bytes);
    EXPECT_NO_THROW(buildMipChain(enough, shape, layout, MipRule::Linear));
    MipChainShape grey{4, 4, 1, MipTexel::Unorm8};
    std::vector<std::byte> greyBytes(mipChainLayout(grey).bytes);
    EXPECT_THROW(buildMipChain(greyBytes, grey, mipChainLayout(grey), MipRule::NormalRenormalised),
                 std::invalid_argument);
    EXPECT_THROW(mipChainLayout(shape, 3), std::invalid_argument);
}

} // namespace
} // namespace wrinkle
