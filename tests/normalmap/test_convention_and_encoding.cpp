// inspect's maths: the green convention from the curl (normalmap/convention.h), the encoding checks and the
// tiling test, on ambientCG Chip005's own GL/DX maps, on maps height2normal writes, and on their twins
// (green flipped, sRGB-encoded, flat, separable, a colour photo).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include "core/height_to_normal.h"
#include "core/srgb.h"
#include "io/image_io.h"
#include "normalmap/convention.h"
#include "normalmap/encoding_checks.h"
#include "normalmap/tiling.h"
#include "support/normal_map_math.h"
#include "support/test_env.h"

namespace wrinkle::normalmap {
namespace {

Image8 chip(const char* name) {
    return io::readImage8(test::sharedAsset(std::string("ambientCG_Chip005_1K/Chip005_1K_") + name + ".jpg"));
}

Image8 flippedGreen(Image8 map) {
    for (std::size_t i = 1; i < map.pixels.size(); i += std::size_t(map.channels)) map.pixels[i] = std::uint8_t(255 - map.pixels[i]);
    return map;
}

Image8 throughSrgb(Image8 map, bool encode) {
    for (auto& v : map.pixels) v = toUnorm8(encode ? srgbEncode(float(v) / 255.0f) : srgbDecode(float(v) / 255.0f));
    return map;
}

template <typename F>
ImageF surface(int n, F height) {
    return test::fieldOf(n, n, height);
}

Image8 bake(const ImageF& heights, GreenAxis green, BorderWrap wrap = BorderWrap::Repeat) {
    HeightToNormalOptions o;
    o.strength = 1.0f;
    o.green = green;
    o.wrap = wrap;
    return heightToNormal<std::uint8_t>(heights, o);
}

Image8 chipBake(GreenAxis green) {
    HeightToNormalOptions o;
    o.strength = 3.0f;
    o.green = green;
    return heightToNormal<std::uint8_t>(chip("Displacement"), o);
}

std::optional<GreenAxis> verdictOf(const Image8& map) { return curlEvidence(decodeNormals(map)).verdict; }

TEST(Convention, Chip005NormalGLIsOpenGLItsNormalDXIsDirectXAndFlippingGreenFlipsTheVerdict) {
    const CurlEvidence gl = curlEvidence(decodeNormals(chip("NormalGL")));
    const CurlEvidence dx = curlEvidence(decodeNormals(chip("NormalDX")));
    const CurlEvidence flipped = curlEvidence(decodeNormals(flippedGreen(chip("NormalGL"))));
    std::printf("Chip005 curl: NormalGL %.4f/%.4f ratio %.3f, %d/%d blocks y-up (%.1f sigma); NormalDX ratio %.3f, "
                "%d/%d blocks y-up\n", gl.rmsYUp, gl.rmsYDown, gl.ratio, gl.blocksYUp, gl.blocks, gl.voteSigmas,
                dx.ratio, dx.blocksYUp, dx.blocks);
    EXPECT_EQ(gl.verdict, GreenAxis::YUp);
    EXPECT_GT(gl.ratio, 1.4); // measured 1.473
    EXPECT_GT(gl.voteSigmas, 12.0); // measured 14.9 (224 of 225 blocks)
    EXPECT_EQ(dx.verdict, GreenAxis::YDown);
    EXPECT_GT(dx.ratio, 1.3); // measured 1.377
    EXPECT_EQ(flipped.verdict, GreenAxis::YDown);
    EXPECT_NEAR(flipped.ratio, gl.ratio, 0.01); // the same evidence, mirrored (8-bit 255 − g is exact)
}

TEST(Convention, MapsHeight2NormalWritesAreTold) {
    const CurlEvidence up = curlEvidence(decodeNormals(chipBake(GreenAxis::YUp)));
    const CurlEvidence down = curlEvidence(decodeNormals(chipBake(GreenAxis::YDown)));
    EXPECT_EQ(up.verdict, GreenAxis::YUp);
    EXPECT_GT(up.ratio, 18.0); // measured 22.4: the right curl is rounding alone
    EXPECT_EQ(down.verdict, GreenAxis::YDown);
    EXPECT_EQ(verdictOf(flippedGreen(chipBake(GreenAxis::YUp))), GreenAxis::YDown);
    HeightToNormalOptions sobel;
    sobel.strength = 3.0f;
    sobel.filter = HeightFilter::Sobel;
    const CurlEvidence s = curlEvidence(decodeNormals(heightToNormal<std::uint8_t>(chip("Displacement"), sobel)));
    EXPECT_EQ(s.verdict, GreenAxis::YUp);
    EXPECT_GT(s.ratio, 5.0); // measured 5.92: Sobel smooths x and y differently, so its own curl is not zero
}

TEST(Convention, FlatSeparableAndTinyMapsAreUndecided) {
    constexpr double kPi = std::numbers::pi;
    Image8 flat(128, 128, 3);
    for (std::size_t i = 0; i < flat.pixels.size(); i += 3) flat.pixels[i] = 128, flat.pixels[i + 1] = 128, flat.pixels[i + 2] = 255;
    const CurlEvidence f = curlEvidence(decodeNormals(flat));
    EXPECT_FALSE(f.verdict);
    EXPECT_EQ(f.ratio, 1.0);
    EXPECT_EQ(f.samples, 126u * 126u);
    // Flat with one code of noise in x and y: rounding noise alone, no surface.
    Image8 noisy = flat;
    std::mt19937 rng(5);
    for (std::size_t i = 0; i < noisy.pixels.size(); i += 3)
        noisy.pixels[i] = std::uint8_t(127 + rng() % 3), noisy.pixels[i + 1] = std::uint8_t(127 + rng() % 3);
    const CurlEvidence n = curlEvidence(decodeNormals(noisy));
    EXPECT_FALSE(n.verdict) << "ratio " << n.ratio << ", " << n.voteSigmas << " sigma";
    EXPECT_LT(n.ratio, 1.05); // measured 1.00
    const ImageF separable = surface(256, [](double x, double y) { return 6 * std::sin(x * 0.2) + 8 * std::sin(y * 0.13); });
    const CurlEvidence s = curlEvidence(decodeNormals(bake(separable, GreenAxis::YUp)));
    EXPECT_FALSE(s.verdict);
    EXPECT_LT(s.ratio, 1.05); // measured 1.001
    // Twin: the same sines multiplied (a mixed derivative) are decided, both ways.
    const ImageF egg = surface(256, [&](double x, double y) { return 20 * std::sin(2 * kPi * x / 64) * std::sin(2 * kPi * y / 64); });
    EXPECT_EQ(verdictOf(bake(egg, GreenAxis::YUp)), GreenAxis::YUp);
    EXPECT_EQ(verdictOf(bake(egg, GreenAxis::YDown)), GreenAxis::YDown);
    // Too few blocks to vote beyond chance: an 12x12 egg crate is undecided whatever its ratio.
    const ImageF tiny = surface(12, [&](double x, double y) { return 3 * std::sin(2 * kPi * x / 6) * std::sin(2 * kPi * y / 6); });
    const CurlEvidence t = curlEvidence(decodeNormals(bake(tiny, GreenAxis::YUp)));
    EXPECT_GT(t.ratio, kDecisiveCurlRatio);
    EXPECT_FALSE(t.verdict);
}

TEST(Convention, TheReintegrationSecondOpinionAgrees) {
    const ReintegrationEvidence gl = reintegrationEvidence(decodeNormals(chip("NormalGL")), BorderWrap::Repeat);
    const ReintegrationEvidence flipped = reintegrationEvidence(decodeNormals(flippedGreen(chip("NormalGL"))), BorderWrap::Repeat);
    std::printf("Chip005 NormalGL reintegrated: %.3f deg (y-up), %.3f deg (y-down)\n", gl.meanDegreesYUp, gl.meanDegreesYDown);
    EXPECT_EQ(gl.better, GreenAxis::YUp);
    EXPECT_GT(gl.meanDegreesYDown, 1.2 * gl.meanDegreesYUp); // measured 2.94 vs 2.23
    EXPECT_EQ(flipped.better, GreenAxis::YDown);
}

TEST(Encoding, ASrgbTransferIsFoundAndUndoneAndDataIsLeftAlone) {
    const Image8 gl = chip("NormalGL");
    const EncodingReport plain = checkEncoding(gl);
    const EncodingReport encoded = checkEncoding(throughSrgb(gl, true));
    const EncodingReport decoded = checkEncoding(throughSrgb(gl, false));
    std::printf("median |len-1| (data / undo encode / undo decode): plain %.4f %.4f %.4f; encoded %.4f %.4f %.4f\n",
                plain.medianLengthError[0], plain.medianLengthError[1], plain.medianLengthError[2],
                encoded.medianLengthError[0], encoded.medianLengthError[1], encoded.medianLengthError[2]);
    EXPECT_EQ(plain.transfer, Transfer::Linear);
    EXPECT_EQ(encoded.transfer, Transfer::UndoSrgbEncode);
    EXPECT_EQ(decoded.transfer, Transfer::UndoSrgbDecode);
    EXPECT_GT(encoded.medianLengthError[0], 4 * encoded.medianLengthError[1]); // measured 0.191 vs 0.036
    // The convention survives the transfer once it is undone.
    EXPECT_EQ(curlEvidence(decodeAsFound(throughSrgb(gl, true), encoded)).verdict, GreenAxis::YUp);
    const EncodingReport baked = checkEncoding(chipBake(GreenAxis::YUp));
    EXPECT_EQ(baked.transfer, Transfer::Linear);
    EXPECT_EQ(baked.shareNonUnit, 0.0); // height2normal's texels are unit within rounding
    EXPECT_GT(plain.shareNonUnit, 0.5); // twin: the JPEG's are not (measured 90 %)
}

TEST(Encoding, PhotosAreNotNormalMapsAndFaultsAreCounted) {
    const EncodingReport photo = checkEncoding(chip("Color"));
    EXPECT_FALSE(photo.looksLikeNormalMap);
    EXPECT_LT(photo.shareNearUnit, 0.25); // measured 14 %
    EXPECT_TRUE(checkEncoding(chip("NormalGL")).looksLikeNormalMap); // measured 79 %
    EXPECT_EQ(checkEncoding(chip("NormalGL")).space, MapSpace::Tangent);

    Image8 map = chipBake(GreenAxis::YUp);
    EXPECT_EQ(checkEncoding(map).clamped, 0u);
    EXPECT_EQ(checkEncoding(map).negativeZ, 0u);
    EXPECT_EQ(checkEncoding(map).codeStep, 1);
    Image8 broken = map;
    for (auto& v : broken.pixels) v = std::uint8_t(v & ~3); // posterised to 6 bits
    for (int x = 0; x < 64; ++x) broken.at(x, 10, 0) = 0, broken.at(x, 20, 2) = 60; // clipped x; z < 0
    const EncodingReport b = checkEncoding(broken);
    EXPECT_EQ(b.clamped, 64u);
    EXPECT_EQ(b.negativeZ, 64u);
    EXPECT_EQ(b.codeStep, 4);
    // A 16-bit file holding 8-bit codes, and an object-space map (normals all round a sphere).
    Image16 wide(map.width, map.height, 3);
    for (std::size_t i = 0; i < map.pixels.size(); ++i) wide.pixels[i] = std::uint16_t(map.pixels[i] * 257);
    EXPECT_TRUE(checkEncoding(wide).byteCodesInWideFile);
    Image8 sphere(64, 64, 3);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const double theta = std::numbers::pi * (y + 0.5) / 64, phi = 2 * std::numbers::pi * (x + 0.5) / 64;
            const glm::vec3 n(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)), float(std::sin(theta) * std::sin(phi)));
            for (int c = 0; c < 3; ++c) sphere.at(x, y, c) = encodeNormal8(n[c]);
        }
    EXPECT_EQ(checkEncoding(sphere).space, MapSpace::Object);
}

TEST(Tiling, RepeatBakesTileAndAClampedBakeOfANonPeriodicSurfaceDoesNot) {
    const ImageF periodic = surface(128, [](double x, double y) {
        return 10 * std::sin(2 * std::numbers::pi * x / 64) * std::cos(2 * std::numbers::pi * y / 32);
    });
    const ImageF open = surface(128, [](double x, double y) { return 10 * std::sin(x / 23.0) * std::cos(y / 17.0); });
    const TilingEvidence a = tilingEvidence(decodeNormals(bake(periodic, GreenAxis::YUp)));
    const TilingEvidence b = tilingEvidence(decodeNormals(bake(open, GreenAxis::YUp, BorderWrap::Clamp)));
    std::printf("tiling: periodic seam %.2f/%.2f of unrelated %.1f/%.1f; open seam %.1f/%.1f\n", a.x.seam, a.y.seam,
                a.x.unrelated, a.y.unrelated, b.x.seam, b.y.seam);
    EXPECT_EQ(a.tiles, true);
    EXPECT_EQ(b.tiles, false);
}

} // namespace
} // namespace wrinkle::normalmap
