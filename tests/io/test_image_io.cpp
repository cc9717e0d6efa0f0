// Image files through OpenImageIO: real files written and read back in every format the project uses,
// hostile and broken files, and writes that fail without leaving anything behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/image_backend.h"
#include "io/image_io.h"
#include "support/test_env.h"

namespace wrinkle::io {
namespace {

namespace fs = std::filesystem;

template <typename T>
Image<T> gradient(int w, int h, int c, int maxValue) {
    Image<T> image(w, h, c);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < c; ++k) image.at(x, y, k) = T((x * 37 + y * 101 + k * 59) % (maxValue + 1));
    return image;
}

using test::errorOf;



using test::filesIn;
using test::readBytes;
using test::writeBytes;

// A PNG with a correct IHDR claiming the given size, then a token IDAT and IEND: enough for a reader to
// parse the header. A reader that trusted it and allocated first would ask for width × height × 4 bytes.
std::string pngHeaderClaiming(std::uint32_t width, std::uint32_t height) {
    auto be32 = [](std::uint32_t v) {
        return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
    };
    auto crc32 = [](const std::string& data) {
        std::uint32_t crc = 0xffffffffu;
        for (unsigned char byte : data) {
            crc ^= byte;
            for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
        }
        return crc ^ 0xffffffffu;
    };
    auto chunk = [&](const std::string& type, const std::string& data) {
        return be32(std::uint32_t(data.size())) + type + data + be32(crc32(type + data));
    };
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", be32(width) + be32(height) + std::string{8, 6, 0, 0, 0}) +
           chunk("IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8)) + chunk("IEND", "");
}

TEST(ImageIo, EightBitPngTiffRoundTripExactlyAndReadAsFloatDividedBy255) {
    auto dir = test::outputDir("ImageIo_8bit");
    for (int channels : {1, 3, 4}) {
        Image8 image = gradient<std::uint8_t>(33, 17, channels, 255);
        for (const char* name : {"a.png", "a.tif"}) {
            writeImage(dir / name, image);
            Image8 back = readImage8(dir / name);
            EXPECT_EQ(back.width, 33);
            EXPECT_EQ(back.height, 17);
            EXPECT_EQ(back.channels, channels);
            EXPECT_EQ(back.pixels, image.pixels) << name << " " << channels;
            ImageF asFloat = readImageFloat(dir / name);
            for (std::size_t i = 0; i < image.pixels.size(); ++i)
                ASSERT_FLOAT_EQ(asFloat.pixels[i], image.pixels[i] / 255.0f);
            ImageInfo info = readImageInfo(dir / name);
            EXPECT_EQ(info.pixelType, PixelType::UInt8);
            EXPECT_EQ(info.bitsPerSample, 8);
        }
    }
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"a.png", "a.tif"})) << "no temporary file is left";
}

TEST(ImageIo, SixteenBitPngAndTiffKeepEveryBit) {
    auto dir = test::outputDir("ImageIo_16bit");
    Image16 image = gradient<std::uint16_t>(40, 9, 3, 65535);
    image.at(0, 0, 0) = 65535;
    image.at(1, 0, 0) = 1;
    for (const char* name : {"b.png", "b.tif"}) {
        writeImage(dir / name, image);
        EXPECT_EQ(readImage16(dir / name).pixels, image.pixels) << name;
        ImageInfo info = readImageInfo(dir / name);
        EXPECT_EQ(info.pixelType, PixelType::UInt16) << name;
        EXPECT_EQ(info.bitsPerSample, 16);
        ImageF asFloat = readImageFloat(dir / name);
        for (std::size_t i = 0; i < image.pixels.size(); ++i) ASSERT_FLOAT_EQ(asFloat.pixels[i], image.pixels[i] / 65535.0f);
        // must-fail twin: an 8-bit read of the same file loses the low byte
        Image8 eight = readImage8(dir / name);
        int lost = 0;
        for (std::size_t i = 0; i < image.pixels.size(); ++i) lost += eight.pixels[i] * 257 != image.pixels[i];
        EXPECT_GT(lost, 1000); // measured 1075 of the 1080 values
    }
}

TEST(ImageIo, ExrKeepsSignedFloatsExactly) {
    auto dir = test::outputDir("ImageIo_exr");
    ImageF image(7, 5, 3);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = std::sin(float(i) * 0.7f) * 1.37f;
    writeImage(dir / "n.exr", image);
    ImageF back = readImageFloat(dir / "n.exr");
    EXPECT_EQ(back.pixels, image.pixels);
    EXPECT_EQ(readImageInfo(dir / "n.exr").pixelType, PixelType::Float);
    EXPECT_EQ(readImageInfo(dir / "n.exr").find("compression"), "none");
    WriteOptions zip;
    zip.exrCompression = "zip";
    writeImage(dir / "z.exr", image, zip);
    EXPECT_EQ(readImageInfo(dir / "z.exr").find("compression"), "zip"); // twin: the option is what decides
    EXPECT_EQ(readImageFloat(dir / "z.exr").pixels, image.pixels);
}

TEST(ImageIo, JpegIsReadWithinItsLossAndSharedJpegAssetsDecode) {
    auto dir = test::outputDir("ImageIo_jpeg");
    Image8 smooth(64, 64, 3);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c) smooth.at(x, y, c) = std::uint8_t(2 * x + y + c);
    writeImage(dir / "s.jpg", smooth);
    Image8 back = readImage8(dir / "s.jpg");
    int worst = 0;
    for (std::size_t i = 0; i < back.pixels.size(); ++i)
        worst = std::max(worst, std::abs(int(back.pixels[i]) - int(smooth.pixels[i])));
    EXPECT_LE(worst, 3); // measured 1 (libjpeg's default quality on a smooth ramp)
    EXPECT_EQ(readImageInfo(dir / "s.jpg").formatName, "jpeg");
    ImageInfo chip = readImageInfo(test::sharedAsset("ambientCG_Chip005_1K/Chip005_1K_Displacement.jpg"));
    EXPECT_EQ(chip.width, 1024);
    EXPECT_EQ(chip.height, 1024);
    EXPECT_EQ(chip.channels, 3);
}

TEST(ImageIo, MetadataIsStoredAndReadBack) {
    auto dir = test::outputDir("ImageIo_metadata");
    WriteOptions options;
    options.metadata = {{"wrinkle:convention", "y-up"}, {"ImageDescription", "normal map, y-up"}};
    Image8 image(4, 4, 3, 128);
    for (const char* name : {"m.png", "m.exr", "m.tif"}) {
        writeImage(dir / name, image, options);
        ImageInfo info = readImageInfo(dir / name);
        EXPECT_EQ(info.find("ImageDescription"), "normal map, y-up") << name;
        EXPECT_EQ(info.find("imagedescription"), "normal map, y-up") << "keys match case-insensitively";
        EXPECT_EQ(info.find("wrinkle:nothing"), "");
    }
    // TIFF keeps only the tags it knows (ImageDescription); PNG and EXR keep ours too.
    EXPECT_EQ(readImageInfo(dir / "m.png").find("wrinkle:convention"), "y-up");
    EXPECT_EQ(readImageInfo(dir / "m.exr").find("wrinkle:convention"), "y-up");
}

TEST(ImageIo, PngCompressionLevelIsApplied) {
    auto dir = test::outputDir("ImageIo_pngLevel");
    Image8 image(256, 256, 3);
    std::mt19937 rng(5);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x)
            for (int c = 0; c < 3; ++c) image.at(x, y, c) = std::uint8_t((x / 4 + y / 8 + c * 40) + (rng() % 3));
    WriteOptions stored, fast, small;
    stored.pngCompression = 0;
    fast.pngCompression = 1; // libdeflate level 1, the default
    small.pngCompression = 9;
    writeImage(dir / "stored.png", image, stored);
    writeImage(dir / "fast.png", image, fast);
    writeImage(dir / "small.png", image, small);
    writeImage(dir / "fast2.png", image, fast);
    EXPECT_GT(fs::file_size(dir / "stored.png"), 256u * 256u * 3u); // level 0 stores every byte
    // Measured: stored 196983 bytes; level 1 59776 (0.303 of stored: this noisy gradient codes smaller as
    // literals only than through libdeflate's level 1, 70618, so the encoder picks literals); level 9 65492.
    EXPECT_LT(fs::file_size(dir / "fast.png"), fs::file_size(dir / "stored.png") * 35 / 100);
    EXPECT_NE(fs::file_size(dir / "small.png"), fs::file_size(dir / "fast.png"));
    EXPECT_EQ(readImage8(dir / "stored.png").pixels, image.pixels);
    EXPECT_EQ(fs::file_size(dir / "fast.png"), fs::file_size(dir / "fast2.png")); // twin: same level, same file
    EXPECT_EQ(readImage8(dir / "small.png").pixels, image.pixels);
}

TEST(ImageIo, ParallelPngEncoderWritesStreamsAnIndependentDecoderReads) {
    // Tall enough for one deflate band per core; OpenImageIO (its own libpng path, through the module)
    // must read back exactly what went in, for every channel count and both depths.
    auto dir = test::outputDir("ImageIo_encoder");
    for (int channels = 1; channels <= 4; ++channels) {
        Image16 deep = gradient<std::uint16_t>(300, 517, channels, 65535);
        Image8 shallow = gradient<std::uint8_t>(300, 517, channels, 255);
        writeImage(dir / "deep.png", deep);
        writeImage(dir / "shallow.png", shallow);
        EXPECT_EQ(imageBackend().read16(dir / "deep.png", {}).pixels, deep.pixels) << channels;
        EXPECT_EQ(imageBackend().read8(dir / "shallow.png", {}).pixels, shallow.pixels) << channels;
        EXPECT_EQ(readImage16(dir / "deep.png").pixels, deep.pixels) << channels;
    }
    std::string bytes = readBytes(dir / "shallow.png");
    bytes[bytes.size() / 2] = char(bytes[bytes.size() / 2] ^ 0x5a); // twin: one flipped byte is caught
    writeBytes(dir / "flipped.png", bytes);
    EXPECT_NE(errorOf([&] { readImage8(dir / "flipped.png"); }), "no error");
}

TEST(ImageIo, MissingDirectoryCorruptAndTruncatedFilesGiveOneLineErrorsNamingTheFile) {
    auto dir = test::outputDir("ImageIo_broken");
    auto expectError = [](const fs::path& path, const std::string& what) {
        std::string message = errorOf([&] { readImageFloat(path); });
        EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
        EXPECT_NE(message.find(what), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    };
    expectError(dir / "missing.png", "no such file");
    expectError(dir, "is a directory");
    writeBytes(dir / "garbage.png", std::string(300, 'x'));
    expectError(dir / "garbage.png", "cannot read as an image");
    writeBytes(dir / "empty.png", "");
    expectError(dir / "empty.png", "cannot read as an image");
    Image8 image = gradient<std::uint8_t>(200, 200, 3, 255);
    writeImage(dir / "whole.png", image);
    std::string bytes = readBytes(dir / "whole.png");
    writeBytes(dir / "truncated.png", bytes.substr(0, bytes.size() / 2));
    expectError(dir / "truncated.png", "cannot decode its pixels");
    writeImage(dir / "whole.exr", ImageF(64, 64, 3, 0.5f));
    bytes = readBytes(dir / "whole.exr");
    writeBytes(dir / "truncated.exr", bytes.substr(0, bytes.size() * 2 / 3));
    expectError(dir / "truncated.exr", "cannot decode its pixels");
    EXPECT_EQ(readImage8(dir / "whole.png").pixels, image.pixels); // twin: the intact file reads
}

TEST(ImageIo, SizesAreCheckedFromTheHeaderBeforeAnythingIsAllocated) {
    auto dir = test::outputDir("ImageIo_limits");
    // 10^10 pixels claimed: allocating first would need 40 GB (and trip ASan's allocation limit).
    writeBytes(dir / "huge.pgm", "P5\n100000 100000\n255\n");
    writeBytes(dir / "huge.png", pngHeaderClaiming(20000, 20000));
    writeBytes(dir / "wide.png", pngHeaderClaiming(16385, 1));
    writeBytes(dir / "zero.pgm", "P5\n0 0\n255\n");
    for (const char* name : {"huge.pgm", "huge.png", "wide.png"}) {
        std::string message = errorOf([&] { readImageFloat(dir / name); });
        EXPECT_NE(message.find("each side may be at most 16384"), std::string::npos) << "[" << message << "]";
        EXPECT_EQ(message.rfind((dir / name).string(), 0), 0u);
    }
    EXPECT_NE(errorOf([&] { readImage8(dir / "zero.pgm"); }).find("image has no pixels (0x0)"), std::string::npos);
    // The pixel-count and channel limits, exercised with small limits on a real file.
    writeImage(dir / "rgb.png", Image8(100, 60, 3, 1));
    ImageLimits few;
    few.maxPixels = 5000;
    EXPECT_NE(errorOf([&] { readImage8(dir / "rgb.png", few); }).find("100x60 = 6000 pixels; at most 5000"),
              std::string::npos);
    ImageLimits twoChannels;
    twoChannels.maxChannels = 2;
    EXPECT_NE(errorOf([&] { readImage8(dir / "rgb.png", twoChannels); }).find("3 channels; 1 to 2"), std::string::npos);
    EXPECT_EQ(errorOf([&] { readImage8(dir / "rgb.png"); }), "no error"); // twin: default limits accept it
    // One texel wide is an image like any other.
    writeImage(dir / "column.png", gradient<std::uint8_t>(1, 7, 1, 255));
    EXPECT_EQ(readImage8(dir / "column.png").pixels, gradient<std::uint8_t>(1, 7, 1, 255).pixels);
}

TEST(ImageIo, FailedWritesLeaveNothingBehindAndTheOldFileUntouched) {
    auto dir = test::outputDir("ImageIo_failedWrites");
    Image8 good = gradient<std::uint8_t>(8, 8, 3, 255);
    writeImage(dir / "keep.png", good);
    const std::string before = readBytes(dir / "keep.png");
    auto expectError = [&](const std::function<void()>& call, const fs::path& path, const std::string& what) {
        std::string message = errorOf(call);
        EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
        EXPECT_NE(message.find(what), std::string::npos) << message;
    };
    // The format refuses the image only once the file is being created: the old file must survive.
    expectError([&] { writeImage(dir / "keep.png", Image8(8, 8, 5, 1)); }, dir / "keep.png", "cannot create the file");
    expectError([&] { writeImage(dir / "keep.png", Image8()); }, dir / "keep.png", "empty image");
    expectError([&] { writeImage(dir / "keep.xyz", good); }, dir / "keep.xyz", "no image format writes '.xyz'");
    expectError([&] { writeImage(dir / "no" / "such" / "x.png", good); }, dir / "no" / "such" / "x.png",
                "folder " + (dir / "no" / "such").string() + " does not exist");
    fs::create_directory(dir / "adir.png");
    expectError([&] { writeImage(dir / "adir.png", good); }, dir / "adir.png", "is a directory");
    EXPECT_EQ(readBytes(dir / "keep.png"), before);
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"adir.png", "keep.png"}));
    EXPECT_TRUE(fs::is_empty(dir / "adir.png"));
    // twin: a good write does replace the file
    writeImage(dir / "keep.png", gradient<std::uint8_t>(9, 8, 3, 255));
    EXPECT_NE(readBytes(dir / "keep.png"), before);
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"adir.png", "keep.png"}));
}

} // namespace
} // namespace wrinkle::io
