// Image files (see image_io.h): PNG through png_codec.h, JPEG through jpeg_codec.h, every other format
// through the OpenImageIO module (image_backend.h); the reader is chosen by the file's content. Every failure is one wrinkle::Error line that starts with the
// file's path; sizes are checked from the header before a pixel buffer is allocated; writes go to a
// temporary file in the same folder and are renamed into place only once complete.
#include "io/image_io.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <system_error>
#include <type_traits>
#include "core/error.h"
#include "core/timings.h"
#include "io/atomic_file.h"
#include "io/file_bytes.h"
#include "io/image_backend.h"
#include "io/jpeg_codec.h"
#include "io/png_codec.h"

namespace wrinkle::io {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& path, const std::string& what) { throw Error(path.string() + ": " + what); }

std::string sizeText(long long w, long long h) { return std::to_string(w) + "x" + std::to_string(h); }

enum class Format { Png, Jpeg, Other };

// The checks every reader makes before it opens anything, and the format by the file's first bytes.
Format checkReadable(const fs::path& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) fail(path, "no such file");
    if (fs::is_directory(path, ec)) fail(path, "is a directory, not an image");
    unsigned char signature[8] = {0};
    std::size_t got = 0;
    if (std::FILE* file = std::fopen(path.c_str(), "rb")) {
        got = std::fread(signature, 1, sizeof signature, file);
        std::fclose(file);
    }
    if (png::hasPngSignature(signature, got)) return Format::Png;
    return jpeg::hasSignature(signature, got) ? Format::Jpeg : Format::Other;
}

png::Decoded decodePng(const fs::path& path, const ImageLimits& limits) {
    png::Decoded decoded;
    std::string error;
    if (!png::decode(path, limits, decoded, error)) fail(path, error);
    if (decoded.channels > limits.maxChannels)
        fail(path, "image has " + std::to_string(decoded.channels) + " channels; 1 to " +
                       std::to_string(limits.maxChannels) + " are read");
    return decoded;
}

std::vector<unsigned char> fileBytes(const fs::path& path, const ImageLimits& limits) {
    std::vector<unsigned char> bytes;
    std::string error;
    if (!readBoundedFile(path, limits.maxFileBytes, bytes, error)) fail(path, error);
    return bytes;
}

Image8 decodeJpeg(const fs::path& path, const ImageLimits& limits) {
    const std::vector<unsigned char> bytes = fileBytes(path, limits);
    Image8 image;
    std::string error;
    if (!jpeg::decode(bytes.data(), bytes.size(), limits, image, error)) fail(path, error);
    return image;
}

// 8-bit samples as T, as png::toImage converts them (and OpenImageIO did): v / 255 as float, v * 257 as 16 bits.
template <typename T>
Image<T> widen(Image8&& image) {
    if constexpr (std::is_same_v<T, std::uint8_t>) {
        return std::move(image);
    } else {
        Image<T> out(image.width, image.height, image.channels);
        for (std::size_t i = 0; i < image.pixels.size(); ++i)
            out.pixels[i] = std::is_same_v<T, float> ? T(float(image.pixels[i]) / 255.0f) : T(image.pixels[i] * 257);
        return out;
    }
}

template <typename T, typename ReadOther>
Image<T> readAs(const fs::path& path, const ImageLimits& limits, ReadOther readOther) {
    switch (checkReadable(path)) {
    case Format::Png: return png::toImage<T>(decodePng(path, limits));
    case Format::Jpeg: return widen<T>(decodeJpeg(path, limits));
    default: return readOther();
    }
}

bool isPngName(const fs::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".png";
}

template <typename T>
void checkWritable(const fs::path& path, const Image<T>& image) {
    if (image.width < 1 || image.height < 1 || image.channels < 1)
        fail(path, "refusing to write an empty image (" + sizeText(image.width, image.height) + "x" +
                       std::to_string(image.channels) + ")");
    if (image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.channels))
        fail(path, "pixel buffer does not match the image's " + sizeText(image.width, image.height) + "x" +
                       std::to_string(image.channels) + " shape");
    std::error_code ec;
    if (fs::is_directory(path, ec)) fail(path, "is a directory; give a file name");
    fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    if (!fs::is_directory(folder, ec)) fail(path, "folder " + folder.string() + " does not exist");
}

// `writeOther(file)` writes every format but 8/16-bit PNG with at most 4 channels.
template <typename T, typename WriteOther>
void writeAtomically(const fs::path& path, const Image<T>& image, const WriteOptions& options, WriteOther writeOther) {
    checkWritable(path, image);
    TemporaryFile temporary(path);
    if (!std::is_same_v<T, float> && isPngName(path) && image.channels <= 4) {
        std::string error;
        if (!png::write(temporary.path(), image.width, image.height, image.channels, int(sizeof(T) * 8),
                        image.pixels.data(), options.pngCompression, options.metadata, error))
            fail(path, error);
    } else {
        writeOther(temporary.path());
    }
    temporary.commit();
}

} // namespace

std::string ImageInfo::find(const std::string& key) const {
    auto same = [](const std::string& a, const std::string& b) {
        if (a.size() != b.size()) return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
                return false;
        return true;
    };
    for (const auto& [name, value] : metadata)
        if (same(name, key)) return value;
    return "";
}

ImageInfo readImageInfo(const fs::path& path, const ImageLimits& limits) {
    const Format format = checkReadable(path);
    if (format == Format::Other) return imageBackend().readInfo(path, limits);
    ImageInfo info;
    std::string error;
    if (format == Format::Jpeg) {
        const std::vector<unsigned char> bytes = fileBytes(path, limits);
        jpeg::Header header;
        if (!jpeg::readHeader(bytes.data(), bytes.size(), limits, header, error)) fail(path, error);
        info.width = header.width;
        info.height = header.height;
        info.channels = header.channels;
        info.formatName = "jpeg"; // metadata stays empty: EXIF and comments are not parsed
        return info;
    }
    png::Decoded header;
    if (!png::readHeader(path, limits, header, error)) fail(path, error);
    info.width = header.width;
    info.height = header.height;
    info.channels = header.channels;
    info.pixelType = header.bits == 16 ? PixelType::UInt16 : PixelType::UInt8;
    info.bitsPerSample = header.bits;
    info.formatName = "png";
    info.metadata = std::move(header.text);
    return info;
}

ImageF readImageFloat(const fs::path& path, const ImageLimits& limits) {
    timings::Scope timed("decode");
    return readAs<float>(path, limits, [&] { return imageBackend().readFloat(path, limits); });
}
Image8 readImage8(const fs::path& path, const ImageLimits& limits) {
    timings::Scope timed("decode");
    return readAs<std::uint8_t>(path, limits, [&] { return imageBackend().read8(path, limits); });
}
Image16 readImage16(const fs::path& path, const ImageLimits& limits) {
    timings::Scope timed("decode");
    return readAs<std::uint16_t>(path, limits, [&] { return imageBackend().read16(path, limits); });
}

void writeImage(const fs::path& path, const Image8& image, const WriteOptions& options) {
    timings::Scope timed("encode+write");
    writeAtomically(path, image, options, [&](const fs::path& file) { imageBackend().write8(file, path, image, options); });
}
void writeImage(const fs::path& path, const Image16& image, const WriteOptions& options) {
    timings::Scope timed("encode+write");
    writeAtomically(path, image, options, [&](const fs::path& file) { imageBackend().write16(file, path, image, options); });
}
void writeImage(const fs::path& path, const ImageF& image, const WriteOptions& options) {
    timings::Scope timed("encode+write");
    writeAtomically(path, image, options,
                    [&](const fs::path& file) { imageBackend().writeFloat(file, path, image, options); });
}

} // namespace wrinkle::io
