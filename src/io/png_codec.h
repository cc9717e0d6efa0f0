// PNG through libpng directly (PNG 1.2 / ISO 15948): the format every render, test and normal map of
// wrinkle writes, so it must not pay for loading OpenImageIO's 261 shared libraries (0.3 s per process).
// Internal to src/io: image_io.cpp picks this for .png files and OpenImageIO for everything else.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/image.h"
#include "io/image_io.h"

namespace wrinkle::io::png {

bool hasPngSignature(const unsigned char* bytes, std::size_t size);

// The decoded file in its own depth: 8 or 16 bits, 1-4 channels (palettes and 1/2/4-bit grey expanded
// to 8 bits, tRNS to an alpha channel), no gamma or alpha arithmetic. Limits are checked from the header
// before the pixels are allocated. Errors are one line, without the file name (the caller adds it).
struct Decoded {
    int width = 0, height = 0, channels = 0, bits = 8;
    std::vector<std::uint8_t> samples8;   // bits == 8
    std::vector<std::uint16_t> samples16; // bits == 16, host byte order
    std::vector<std::pair<std::string, std::string>> text; // tEXt / zTXt / iTXt chunks
};
// Non-interlaced files through libdeflate (png_reader.cpp), interlaced ones through libpng.
bool decode(const std::filesystem::path& path, const ImageLimits& limits, Decoded& out, std::string& error);
bool decode(const unsigned char* bytes, std::size_t size, const ImageLimits& limits, Decoded& out,
            std::string& error);
// The same through libpng's own reader: interlaced files, and the independent decoder tests compare with.
bool decodeWithLibpng(const unsigned char* bytes, std::size_t size, const ImageLimits& limits, Decoded& out,
                      std::string& error);

// The samples as type T, converted as OpenImageIO converts them: integers scale to [0, 1] and back with
// rounding (16 -> 8 bits: round(v / 65535 * 255); 8 -> 16 bits: v * 257). Same depth: the samples move.
template <typename T>
Image<T> toImage(Decoded&& d) {
    Image<T> image;
    image.width = d.width, image.height = d.height, image.channels = d.channels;
    if constexpr (std::is_same_v<T, std::uint8_t>)
        if (d.bits == 8) return image.pixels = std::move(d.samples8), image;
    if constexpr (std::is_same_v<T, std::uint16_t>)
        if (d.bits == 16) return image.pixels = std::move(d.samples16), image;
    image.pixels.resize(std::size_t(d.width) * std::size_t(d.height) * std::size_t(d.channels));
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        const float unit = d.bits == 16 ? float(d.samples16[i]) / 65535.0f : float(d.samples8[i]) / 255.0f;
        if constexpr (std::is_same_v<T, float>) image.pixels[i] = unit;
        else if constexpr (std::is_same_v<T, std::uint16_t>) image.pixels[i] = std::uint16_t(d.samples8[i] * 257);
        else image.pixels[i] = std::uint8_t(std::lround(unit * 255.0f));
    }
    return image;
}
// The header and the text chunks before the pixels only (samples left empty), through libpng.
bool readHeader(const std::filesystem::path& path, const ImageLimits& limits, Decoded& out, std::string& error);

// Writes 8- or 16-bit samples (channels 1-4: grey, grey+alpha, RGB, RGBA) and tEXt chunks. The rows are
// SUB-filtered and deflated by libdeflate at `compressionLevel` (0-12) in one band per core, the pieces joined
// into one zlib stream (deflate_pieces.h): deflate dominates writing a big normal map.
bool write(const std::filesystem::path& path, int width, int height, int channels, int bits, const void* samples,
           int compressionLevel, const std::vector<std::pair<std::string, std::string>>& text, std::string& error);

} // namespace wrinkle::io::png
