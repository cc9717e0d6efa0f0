// Issue 16: textures upload every mip level the CPU builder made (core/mip_chain) in one copy; each level the
// device holds, read back, is the CPU chain's level byte for byte, odd sizes and every texel format included.
#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "core/half_float.h"
#include "core/mip_chain.h"
#include "gpu/gpu_fixture.h"
#include "gpu/texture.h"

namespace wrinkle::test {
namespace {

Image8 noise(int w, int h, unsigned seed) {
    Image8 image(w, h, 4);
    std::mt19937 random(seed);
    for (auto& v : image.pixels) v = std::uint8_t(random() & 0xff);
    return image;
}

template <typename T>
std::vector<std::byte> bytesOf(const std::vector<T>& values) {
    std::vector<std::byte> out(values.size() * sizeof(T));
    std::memcpy(out.data(), values.data(), out.size());
    return out;
}

// How many of the texture's levels differ from `expected`'s.
int levelsDiffering(const gpu::Context& context, const gpu::Texture& texture, const std::vector<Image8>& expected) {
    int differ = 0;
    for (uint32_t level = 0; level < texture.mipLevels(); ++level)
        differ += texture.readLevel(context, level) != bytesOf(expected[level].pixels);
    return differ;
}

} // namespace

TEST_F(GpuTest, EveryUploadedMipLevelIsTheCpuChainsLevel) {
    // 37x23 walks odd sizes (18x11, 9x5, 4x2, 2x1, 1x1): offsets that are not multiples of a level's row.
    Image8 base = noise(37, 23, 16);
    struct Case {
        VkFormat format;
        MipRule rule, other;
    };
    for (Case c : {Case{VK_FORMAT_R8G8B8A8_SRGB, MipRule::Colour, MipRule::Linear},
                   Case{VK_FORMAT_R8G8B8A8_UNORM, MipRule::NormalKeepLength, MipRule::NormalRenormalised},
                   Case{VK_FORMAT_R8G8B8A8_UNORM, MipRule::NormalRenormalised, MipRule::NormalKeepLength}}) {
        gpu::TextureDesc desc;
        desc.width = 37, desc.height = 23, desc.format = c.format, desc.mipRule = c.rule;
        gpu::Texture texture(context(), desc, base.pixels.data());
        ASSERT_EQ(texture.mipLevels(), 6u);
        EXPECT_EQ(levelsDiffering(context(), texture, mipChain(base, c.rule)), 0) << int(c.rule);
        // Must-fail twin: the chain under the other rule differs on every level but the base (measured 5 of 6).
        EXPECT_EQ(levelsDiffering(context(), texture, mipChain(base, c.other)), 5) << int(c.rule);
    }
}

TEST_F(GpuTest, HeightMipsUploadInBothFloatFormats) {
    ImageF heights(21, 10, 1);
    std::mt19937 random(19);
    for (auto& h : heights.pixels) h = float(random() % 1000) / 999.0f;
    std::vector<ImageF> chain = mipChain(heights, MipRule::Linear);
    gpu::TextureDesc desc;
    desc.width = 21, desc.height = 10, desc.format = VK_FORMAT_R32_SFLOAT, desc.bytesPerTexel = 4;
    gpu::Texture full(context(), desc, heights.pixels.data());
    ASSERT_EQ(full.mipLevels(), 5u);
    for (uint32_t level = 0; level < 5; ++level)
        EXPECT_EQ(full.readLevel(context(), level), bytesOf(chain[level].pixels)) << level;

    std::vector<std::uint16_t> halves(heights.pixels.size());
    for (std::size_t i = 0; i < halves.size(); ++i) halves[i] = floatToHalf(heights.pixels[i]);
    desc.format = VK_FORMAT_R16_SFLOAT, desc.bytesPerTexel = 2;
    gpu::Texture half(context(), desc, halves.data());
    for (uint32_t level = 1; level < 5; ++level) {
        std::vector<std::byte> bytes = half.readLevel(context(), level);
        std::vector<std::uint16_t> read(bytes.size() / 2);
        std::memcpy(read.data(), bytes.data(), bytes.size());
        ASSERT_EQ(read.size(), chain[level].pixels.size());
        // The half chain filters halves, the float chain floats: within a half's step (2^-11 relative) per level.
        for (std::size_t i = 0; i < read.size(); ++i)
            EXPECT_NEAR(halfToFloat(read[i]), chain[level].pixels[i], 0.002f) << level << " " << i;
    }
    // Must-fail twin: the same comparison sees one base texel moved by 0.5 (its weight in level 1 is 10/21 x
    // 1/2, so that texel of level 1 moves by 0.119).
    ImageF moved = heights;
    moved.pixels[0] += moved.pixels[0] < 0.5f ? 0.5f : -0.5f;
    std::vector<std::byte> level1 = half.readLevel(context(), 1);
    std::uint16_t first;
    std::memcpy(&first, level1.data(), 2);
    EXPECT_GT(std::abs(halfToFloat(first) - mipChain(moved, MipRule::Linear)[1].pixels[0]), 0.1f);
}

TEST_F(GpuTest, AStagingBudgetSubmitsWhatIsPendingBeforeItIsExceeded) {
    // Three 32x32 textures, 5,472 staging bytes each (4,096 + their mips, 16-byte aligned levels).
    std::vector<Image8> images = {noise(32, 32, 1), noise(32, 32, 2), noise(32, 32, 3)};
    auto upload = [&](std::size_t budget) {
        gpu::UploadBatch batch(context(), budget);
        std::vector<gpu::Texture> textures;
        int before = context().submissionCount();
        for (const Image8& image : images) {
            gpu::TextureDesc desc;
            desc.width = desc.height = 32;
            textures.emplace_back(context(), desc, image.pixels.data(), batch);
        }
        batch.submitAndWait();
        int submits = context().submissionCount() - before;
        for (std::size_t i = 0; i < images.size(); ++i) // read back after the count: readLevel submits too
            EXPECT_EQ(levelsDiffering(context(), textures[i], mipChain(images[i], MipRule::Linear)), 0) << i;
        return submits;
    };
    EXPECT_EQ(upload(8192), 3); // the second and third texture each find the batch full: 2 early submits + 1
    EXPECT_EQ(upload(std::size_t(32) << 20), 1); // twin: the default budget holds them all, one submit
}

} // namespace wrinkle::test
