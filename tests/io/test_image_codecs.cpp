// The decoders wrinkle links directly (TurboJPEG, the libdeflate PNG reader) on real files made by other
// tools (tests/io/data, see its README): each compared with an independent decoder and with values worked
// out by hand from the generator's formulas, and broken files refused with one line naming the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <turbojpeg.h>

#include "io/image_backend.h"
#include "io/image_io.h"
#include "io/jpeg_codec.h"
#include "io/png_codec.h"
#include "support/test_env.h"

namespace wrinkle::io {
namespace {

namespace fs = std::filesystem;
using test::errorOf;
using test::readBytes;
using test::writeBytes;

fs::path data(const std::string& name) { return test::sourceDir() / "tests" / "io" / "data" / name; }

// make_test_images.py's pattern: ramps plus a brighter square.
int pattern(int x, int y, int c) {
    const bool square = x >= 12 && x < 28 && y >= 8 && y < 22;
    return (x * 5 + y * 3 + c * 70 + (square ? 90 : 0)) % 256;
}

// The mean and the worst |decoded - pattern| over all samples.
struct Difference {
    double mean = 0.0;
    int worst = 0;
};
Difference againstPattern(const Image8& image) {
    Difference d;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < image.channels; ++c) {
                // greyscale JPEG: libjpeg's Y = 0.299 R + 0.587 G + 0.114 B of the pattern
                const int expected = image.channels == 1 ? int(0.299 * pattern(x, y, 0) + 0.587 * pattern(x, y, 1) +
                                                               0.114 * pattern(x, y, 2) + 0.5)
                                                         : pattern(x, y, c);
                const int e = std::abs(int(image.at(x, y, c)) - expected);
                d.worst = std::max(d.worst, e);
                d.mean += e;
            }
    d.mean /= double(image.pixels.size());
    return d;
}

void expectOneLineError(const fs::path& path, const std::string& message, const std::string& what) {
    EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(JpegCodec, RestartProgressiveAndGreyFilesDecodeAsOpenImageIoDecodesThem) {
    for (const char* name : {"restart.jpg", "progressive.jpg", "grey.jpg"}) {
        Image8 ours = readImage8(data(name));
        // OpenImageIO's JPEG reader (libjpeg's scanline API, through the module): the same pixels exactly.
        Image8 theirs = imageBackend().read8(data(name), {});
        EXPECT_EQ(ours.width, 48) << name;
        EXPECT_EQ(ours.height, 32) << name;
        EXPECT_EQ(ours.channels, std::string(name) == "grey.jpg" ? 1 : 3) << name;
        EXPECT_EQ(ours.pixels, theirs.pixels) << name;
        // Quality 90 on ramps that wrap from 255 to 0 (sharp edges JPEG smears): measured mean 10.36 (worst
        // 146, at the wraps) for both colour files, 1.91 for grey (libjpeg's Y of the pattern); bounds 25 % above.
        EXPECT_LE(againstPattern(ours).mean, std::string(name) == "grey.jpg" ? 2.4 : 13.0) << name;
        EXPECT_EQ(readImageInfo(data(name)).formatName, "jpeg");
    }
    // A progressive file holds the same coefficients in another order: the same pixels as the baseline one.
    EXPECT_EQ(readImage8(data("restart.jpg")).pixels, readImage8(data("progressive.jpg")).pixels);
    // twin: libjpeg-turbo run the inexact way (fast integer IDCT, plain upsampling) gives other pixels, so the
    // exact comparison above can fail.
    const std::string bytes = readBytes(data("restart.jpg"));
    Image8 fast(48, 32, 3);
    tjhandle handle = tjInitDecompress();
    ASSERT_EQ(tjDecompress2(handle, reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(),
                            fast.pixels.data(), 48, 0, 32, TJPF_RGB, TJFLAG_FASTDCT | TJFLAG_FASTUPSAMPLE),
              0);
    tjDestroy(handle);
    EXPECT_NE(fast.pixels, readImage8(data("restart.jpg")).pixels);
}

TEST(JpegCodec, TexturesComeBackAsRgbaWithOpaqueAlpha) {
    for (const char* name : {"restart.jpg", "grey.jpg"}) {
        const std::string bytes = readBytes(data(name));
        const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
        Image8 rgba, plain;
        std::string error;
        ASSERT_TRUE(jpeg::decode(p, bytes.size(), {}, rgba, error, true)) << error;
        ASSERT_TRUE(jpeg::decode(p, bytes.size(), {}, plain, error)) << error;
        ASSERT_EQ(rgba.channels, 4);
        std::size_t mismatches = 0, pixels = 0;
        for (int y = 0; y < plain.height; ++y)
            for (int x = 0; x < plain.width; ++x, ++pixels) {
                for (int c = 0; c < 3; ++c) mismatches += rgba.at(x, y, c) != plain.at(x, y, plain.channels == 1 ? 0 : c);
                mismatches += rgba.at(x, y, 3) != 255;
            }
        EXPECT_EQ(pixels, 48u * 32u);
        EXPECT_EQ(mismatches, 0u) << name;
    }
}

TEST(JpegCodec, CmykIsRefusedSayingSo) {
    std::string message = errorOf([] { readImage8(data("cmyk.jpg")); });
    expectOneLineError(data("cmyk.jpg"), message, "is a CMYK JPEG");
    EXPECT_NE(message.find("save it as RGB"), std::string::npos) << message;
    EXPECT_EQ(errorOf([] { readImage8(data("restart.jpg")); }), "no error"); // twin: the RGB encode reads
}

TEST(JpegCodec, CorruptAndTruncatedFilesGiveOneLineErrors) {
    auto dir = test::outputDir("JpegCodec_broken");
    expectOneLineError(data("corrupt.jpg"), errorOf([] { readImage8(data("corrupt.jpg")); }),
                       "cannot decode its pixels (corrupt or truncated?)");
    const std::string whole = readBytes(data("restart.jpg"));
    writeBytes(dir / "truncated.jpg", whole.substr(0, whole.size() / 2));
    expectOneLineError(dir / "truncated.jpg", errorOf([&] { readImage8(dir / "truncated.jpg"); }),
                       "cannot decode its pixels");
    writeBytes(dir / "header_only.jpg", whole.substr(0, 40)); // cut inside the quantisation tables
    expectOneLineError(dir / "header_only.jpg", errorOf([&] { readImageInfo(dir / "header_only.jpg"); }),
                       "cannot read its JPEG header");
    writeBytes(dir / "whole.jpg", whole); // twin: the same bytes uncut read
    EXPECT_EQ(errorOf([&] { readImage8(dir / "whole.jpg"); }), "no error");
}

png::Decoded decodeFile(const fs::path& path, bool withLibpng) {
    const std::string bytes = readBytes(path);
    png::Decoded out;
    std::string error;
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
    const bool ok = withLibpng ? png::decodeWithLibpng(p, bytes.size(), {}, out, error)
                               : png::decode(p, bytes.size(), {}, out, error);
    EXPECT_TRUE(ok) << path << ": " << error;
    return out;
}

void expectSame(const png::Decoded& a, const png::Decoded& b, const std::string& name) {
    EXPECT_EQ(a.width, b.width) << name;
    EXPECT_EQ(a.height, b.height) << name;
    EXPECT_EQ(a.channels, b.channels) << name;
    EXPECT_EQ(a.bits, b.bits) << name;
    EXPECT_EQ(a.samples8, b.samples8) << name;
    EXPECT_EQ(a.samples16, b.samples16) << name;
}

TEST(PngReader, EveryTestFileDecodesAsLibpngDecodesIt) {
    for (const char* name : {"rgb16.png", "grey_alpha.png", "palette_trns.png", "rgb8.png", "interlaced.png"})
        expectSame(decodeFile(data(name), false), decodeFile(data(name), true), name);
}

TEST(PngReader, SamplesMatchTheGeneratorsFormulas) {
    png::Decoded deep = decodeFile(data("rgb16.png"), false);
    ASSERT_EQ(deep.bits, 16);
    ASSERT_EQ(deep.channels, 3);
    std::size_t wrong = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 48; ++x)
            for (int c = 0; c < 3; ++c)
                wrong += deep.samples16[std::size_t((y * 48 + x) * 3 + c)] != (x * 1361 + y * 977 + c * 20011) % 65536;
    EXPECT_EQ(wrong, 0u);
    png::Decoded ga = decodeFile(data("grey_alpha.png"), false);
    ASSERT_EQ(ga.channels, 2);
    wrong = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 48; ++x)
            wrong += ga.samples8[std::size_t((y * 48 + x) * 2)] != pattern(x, y, 0) ||
                     ga.samples8[std::size_t((y * 48 + x) * 2 + 1)] != (x * 11) % 256;
    EXPECT_EQ(wrong, 0u);
    // Palette index (x / 8 + y / 8) % 6 of red, green, blue, yellow, black, white; tRNS 0, 128, 200.
    png::Decoded pal = decodeFile(data("palette_trns.png"), false);
    ASSERT_EQ(pal.channels, 4);
    const std::uint8_t colours[6][4] = {{255, 0, 0, 0},     {0, 255, 0, 128}, {0, 0, 255, 200},
                                        {255, 255, 0, 255}, {0, 0, 0, 255},   {255, 255, 255, 255}};
    wrong = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 48; ++x)
            for (int c = 0; c < 4; ++c)
                wrong += pal.samples8[std::size_t((y * 48 + x) * 4 + c)] != colours[(x / 8 + y / 8) % 6][c];
    EXPECT_EQ(wrong, 0u);
    // Adam7 (through libpng) and the plain file (through libdeflate): both the pattern, exactly.
    Image8 interlaced = readImage8(data("interlaced.png")), plain = readImage8(data("rgb8.png"));
    EXPECT_EQ(againstPattern(interlaced).worst, 0);
    EXPECT_EQ(interlaced.pixels, plain.pixels);
    EXPECT_NE(againstPattern(readImage8(data("restart.jpg"))).worst, 0); // twin: a lossy copy does not pass
}

// A file with one chunk's data changed and its CRC rewritten to match: only the zlib layer can notice.
std::string withChunkByteChanged(std::string png, const std::string& type, std::size_t offset) {
    const std::size_t at = png.find(type);
    png[at + 4 + offset] = char(png[at + 4 + offset] ^ 0x10);
    const std::uint32_t length = std::uint32_t((unsigned char)png[at - 4]) << 24 |
                                 std::uint32_t((unsigned char)png[at - 3]) << 16 |
                                 std::uint32_t((unsigned char)png[at - 2]) << 8 | (unsigned char)png[at - 1];
    std::uint32_t crc = 0xffffffffu;
    for (std::size_t i = at; i < at + 4 + length; ++i) {
        crc ^= (unsigned char)png[i];
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    crc ^= 0xffffffffu;
    for (int k = 0; k < 4; ++k) png[at + 4 + length + std::size_t(k)] = char(crc >> (24 - 8 * k));
    return png;
}

TEST(PngReader, CorruptFilesGiveOneLineErrorsNamingTheFile) {
    auto dir = test::outputDir("PngReader_corrupt");
    const std::string good = readBytes(data("rgb16.png"));
    std::string flipped = good;
    flipped[good.find("IDAT") + 40] ^= 0x01;
    writeBytes(dir / "crc.png", flipped);
    expectOneLineError(dir / "crc.png", errorOf([&] { readImage16(dir / "crc.png"); }), "chunk IDAT fails its CRC");
    writeBytes(dir / "zlib.png", withChunkByteChanged(good, "IDAT", 40));
    expectOneLineError(dir / "zlib.png", errorOf([&] { readImage16(dir / "zlib.png"); }), "cannot decode its pixels");
    writeBytes(dir / "filter.png", withChunkByteChanged(readBytes(data("rgb8.png")), "IHDR", 10)); // filter method 16
    expectOneLineError(dir / "filter.png", errorOf([&] { readImage8(dir / "filter.png"); }), "invalid colour type");
    writeBytes(dir / "short.png", good.substr(0, good.size() - 30));
    expectOneLineError(dir / "short.png", errorOf([&] { readImage16(dir / "short.png"); }), "truncated");
    writeBytes(dir / "good.png", good); // twin: the untouched bytes read
    EXPECT_EQ(errorOf([&] { readImage16(dir / "good.png"); }), "no error");
}

TEST(PngReader, WrittenFilesReadBackThroughLibpngAtEveryLevel) {
    auto dir = test::outputDir("PngReader_levels");
    Image16 deep(301, 257, 3);
    for (std::size_t i = 0; i < deep.pixels.size(); ++i) deep.pixels[i] = std::uint16_t((i * 2654435761u) >> 7);
    Image8 shallow(301, 257, 4);
    for (std::size_t i = 0; i < shallow.pixels.size(); ++i) shallow.pixels[i] = std::uint8_t(i / 1200 + (i % 4) * 50);
    for (int level : {0, 1, 6, 12}) {
        WriteOptions options;
        options.pngCompression = level;
        writeImage(dir / "deep.png", deep, options);
        writeImage(dir / "shallow.png", shallow, options);
        png::Decoded a = decodeFile(dir / "deep.png", true), b = decodeFile(dir / "shallow.png", true);
        EXPECT_EQ(a.samples16, deep.pixels) << level;
        EXPECT_EQ(b.samples8, shallow.pixels) << level;
    }
}

} // namespace
} // namespace wrinkle::io
