// Image files through OpenImageIO: read any format OIIO knows, write by extension, atomically.
#pragma once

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
};

struct WriteOptions {
    // Key/value pairs stored in the file's metadata (e.g. "wrinkle:convention" = "y-up").
    std::vector<std::pair<std::string, std::string>> metadata;
    int pngCompression = 1; // zlib level; 1 is ~6x faster than OIIO's default on noisy images
};

// Reads every channel, converted to float in [0,1] for integer formats (floats are kept as they are).
// Throws wrinkle::Error with a one-line message naming the file on any failure.
ImageF readImageFloat(const std::filesystem::path& path, const ImageLimits& limits = {});
Image8 readImage8(const std::filesystem::path& path, const ImageLimits& limits = {});

// Writes to a temporary file beside `path`, then renames it over `path`: a failure leaves nothing behind.
// The format follows the extension (.png, .tif/.tiff, .exr, .jpg, ...). Throws wrinkle::Error.
void writeImage(const std::filesystem::path& path, const Image8& image, const WriteOptions& options = {});
void writeImage(const std::filesystem::path& path, const Image16& image, const WriteOptions& options = {});
void writeImage(const std::filesystem::path& path, const ImageF& image, const WriteOptions& options = {});

} // namespace wrinkle::io
