// Image files: PNG through libpng/libdeflate, JPEG through TurboJPEG (read only), every other format
// OpenImageIO knows through its module (loaded only when needed); read any of them, write by extension,
// atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/image.h"

namespace wrinkle::io {

// Refuse hostile sizes before allocating anything.
struct ImageLimits {
    int maxSide = 16384;
    long long maxPixels = 256LL * 1024 * 1024;
    int maxChannels = 16;
    std::uintmax_t maxFileBytes = 1ull << 30; // PNG and JPEG files are read whole into memory
};

// How a file stores its pixels: 8-bit and 16-bit unsigned integers keep their type; everything else
// (half, float, 32-bit integers, ...) counts as Float.
enum class PixelType { UInt8, UInt16, Float };

// What a file says about itself, read from its header only (no pixels decoded), limits checked.
struct ImageInfo {
    int width = 0;
    int height = 0;
    int channels = 0;
    PixelType pixelType = PixelType::UInt8;
    int bitsPerSample = 8;
    std::string formatName;                                    // OIIO's name: "png", "tiff", "openexr", ...
    std::vector<std::pair<std::string, std::string>> metadata; // every string attribute in the header

    // The value of a string attribute, or "" when the file has none by that name (case-insensitive).
    std::string find(const std::string& key) const;
};

struct WriteOptions {
    // Key/value pairs stored in the file's metadata (e.g. "wrinkle:convention" = "y-up").
    std::vector<std::pair<std::string, std::string>> metadata;
    // libdeflate level for PNG, 0 (stored) to 12. Level 1 is the fastest that compresses; measured CPU time and
    // size (Sub-filtered rows, 60 KiB calls as the encoder makes them): a smooth 4096² normal map 210 ms / 29.1 %
    // at 1, 367 ms / 27.7 % at 2, 917 ms / 25.3 % at 6 (zlib's run-length level 1: 460 ms / 29.1 %); the
    // benchmark's noisy one 430 ms / 59.6 % at 1, 631 ms / 59.5 % at 2; a 2048² render 46 ms / 3.5 % at 1,
    // 51 ms / 3.1 % at 6. Above 1 every level costs 1.5-4x the time for 1-5 % less size. Level 1 also codes a
    // piece as literals only (no LZ77 search, io/deflate_huffman.h) where that is at most 2 % larger, as on
    // noisy maps: the benchmark's noisy 4096² normal map then costs 0.37-0.43 s of CPU for the whole
    // height2normal process instead of 0.52-0.67 s, at 28.8 MB (42.8 %, pngcheck).
    int pngCompression = 1;
    // OIIO "compression" for TIFF and EXR files: "none" is fastest; "zip" is smaller (TIFF, EXR).
    std::string tiffCompression = "zip";
    std::string exrCompression = "none";
};

ImageInfo readImageInfo(const std::filesystem::path& path, const ImageLimits& limits = {});

// Reads every channel, converted to float in [0,1] for integer formats (floats are kept as they are).
// Throws wrinkle::Error with a one-line message naming the file on any failure.
ImageF readImageFloat(const std::filesystem::path& path, const ImageLimits& limits = {});
Image8 readImage8(const std::filesystem::path& path, const ImageLimits& limits = {});
Image16 readImage16(const std::filesystem::path& path, const ImageLimits& limits = {});

// Writes to a temporary file beside `path`, then renames it over `path`: a failure leaves nothing behind
// (and an older file at `path` untouched). The format follows the extension (.png, .tif/.tiff, .exr, .jpg,
// ...); OIIO converts the pixels to a type the format can hold. Throws wrinkle::Error.
void writeImage(const std::filesystem::path& path, const Image8& image, const WriteOptions& options = {});
void writeImage(const std::filesystem::path& path, const Image16& image, const WriteOptions& options = {});
void writeImage(const std::filesystem::path& path, const ImageF& image, const WriteOptions& options = {});

} // namespace wrinkle::io
