// The OpenImageIO half of src/io, behind an interface and loaded on first use (dlopen) from the module
// libwrinkle_oiio.so. Debian's OpenImageIO links 261 shared libraries whose relocations cost every process
// ~0.3 s before main(); loading them only when a non-PNG file or a text label is needed keeps `wrinkle
// render`, `compare` and `height2normal` on PNGs fast. Internal to src/io.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "core/image.h"
#include "io/image_io.h"

namespace wrinkle::io {

class ImageBackend {
  public:
    virtual ~ImageBackend() = default;
    // Every function throws wrinkle::Error("<path>: <reason>").
    virtual ImageInfo readInfo(const std::filesystem::path& path, const ImageLimits& limits) = 0;
    virtual ImageF readFloat(const std::filesystem::path& path, const ImageLimits& limits) = 0;
    virtual Image8 read8(const std::filesystem::path& path, const ImageLimits& limits) = 0;
    virtual Image16 read16(const std::filesystem::path& path, const ImageLimits& limits) = 0;
    // Writes `file` (a temporary name) in the format `named` asks for by its extension; errors name `named`.
    virtual void write8(const std::filesystem::path& file, const std::filesystem::path& named, const Image8& image,
                        const WriteOptions& options) = 0;
    virtual void write16(const std::filesystem::path& file, const std::filesystem::path& named, const Image16& image,
                         const WriteOptions& options) = 0;
    virtual void writeFloat(const std::filesystem::path& file, const std::filesystem::path& named, const ImageF& image,
                            const WriteOptions& options) = 0;
    // An encoded image in memory (e.g. a glTF buffer's JPEG); `format` is an extension such as "jpg".
    // Errors are one line without a file name (the caller knows what the bytes are).
    virtual Image8 decode8(const unsigned char* bytes, std::size_t size, const std::string& format,
                           const ImageLimits& limits) = 0;
    // Text drawn into an RGBA8 image at baseline (x, y) in `font` (a .ttf path or a font name).
    virtual void drawText(Image8& rgba, int x, int y, const std::string& text, int size, const std::string& font,
                          const float colour[4]) = 0;
    virtual int textWidth(const std::string& text, int size, const std::string& font) = 0;
};

// The module's entry point, the one symbol it exports.
using ImageBackendFactory = ImageBackend* (*)();
inline constexpr const char* kImageBackendSymbol = "wrinkle_image_backend";

// Loads the module once (thread-safe); throws wrinkle::Error naming where it looked when it cannot.
ImageBackend& imageBackend();

} // namespace wrinkle::io
