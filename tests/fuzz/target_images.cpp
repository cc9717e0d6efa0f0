// Fuzz targets for image files (see fuzz_targets.h): PNG (wrinkle's libdeflate reader checked against libpng's
// and against the header reader), JPEG (TurboJPEG, both pixel layouts), the height map path of `wrinkle
// height2normal` (header, then the pixels in the header's type, then the conversion) and `wrinkle compare`'s two
// inputs through every metric and picture. Formats other than PNG and JPEG go to OpenImageIO (a Debian library,
// fuzzed upstream by OSS-Fuzz, not instrumented here): their bytes are refused before any reader runs.
#include "fuzz/fuzz_targets.h"

#include <cstring>

#include "compare/diff_images.h"
#include "compare/flip.h"
#include "compare/metrics.h"
#include "core/error.h"
#include "core/height_to_normal.h"
#include "io/image_io.h"
#include "io/jpeg_codec.h"
#include "io/png_codec.h"

namespace wrinkle::fuzz {

namespace {

constexpr const char* kOtherFormat = "not PNG or JPEG data (other formats go to OpenImageIO, not fuzzed here)";

template <typename T>
void checkShape(const Image<T>& image, const char* what) {
    if (image.width < 1 || image.height < 1 || image.channels < 1 ||
        image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.channels))
        broken(std::string(what) + ": an image whose pixels do not match its " + std::to_string(image.width) + "x" +
               std::to_string(image.height) + "x" + std::to_string(image.channels) + " shape");
}

void checkDecoded(const io::png::Decoded& d, const char* what) {
    const std::size_t samples = std::size_t(d.width) * std::size_t(d.height) * std::size_t(d.channels);
    const std::size_t held = d.bits == 16 ? d.samples16.size() : d.samples8.size();
    if (d.width < 1 || d.height < 1 || d.channels < 1 || d.channels > 4 || (d.bits != 8 && d.bits != 16) ||
        held != samples)
        broken(std::string(what) + ": decoded samples do not match the decoded shape");
}

std::string sameShape(const io::png::Decoded& a, const io::png::Decoded& b) {
    auto text = [](const io::png::Decoded& d) {
        return std::to_string(d.width) + "x" + std::to_string(d.height) + "x" + std::to_string(d.channels) + " " +
               std::to_string(d.bits) + "-bit";
    };
    return text(a) == text(b) ? "" : text(a) + " vs " + text(b);
}

bool isPngOrJpeg(const std::uint8_t* data, std::size_t size) {
    return io::png::hasPngSignature(data, size) || io::jpeg::hasSignature(data, size);
}

} // namespace

std::string pngTarget(const std::uint8_t* input, std::size_t inputSize) {
    const std::vector<std::uint8_t> repaired = withPngCrcsRepaired(input, inputSize);
    const std::uint8_t* data = repaired.data();
    const std::size_t size = repaired.size();
    const io::ImageLimits limits = fuzzImageLimits();
    io::png::Decoded ours;
    std::string error;
    if (!io::png::decode(data, size, limits, ours, error)) return error;
    checkDecoded(ours, "png::decode");
    // What readImageInfo says about the file (libpng's header reader) must be what the pixels are.
    const std::filesystem::path path = writeScratch("image.png", data, size);
    io::png::Decoded header;
    std::string headerError;
    if (!io::png::readHeader(path, limits, header, headerError))
        broken("png::decode reads the pixels but png::readHeader refuses the file: " + headerError);
    if (std::string differs = sameShape(ours, header); !differs.empty())
        broken("png::decode and png::readHeader disagree: " + differs);
    // libpng, where it reads the file too, must give the same samples.
    io::png::Decoded theirs;
    std::string theirError;
    if (io::png::decodeWithLibpng(data, size, limits, theirs, theirError)) {
        if (std::string differs = sameShape(ours, theirs); !differs.empty())
            broken("png::decode and libpng disagree: " + differs);
        if (ours.samples8 != theirs.samples8 || ours.samples16 != theirs.samples16)
            broken("png::decode and libpng decode different samples");
    }
    return "";
}

std::string jpegTarget(const std::uint8_t* data, std::size_t size) {
    const io::ImageLimits limits = fuzzImageLimits();
    io::jpeg::Header header;
    std::string error;
    if (!io::jpeg::readHeader(data, size, limits, header, error)) return error;
    Image8 plain, rgba;
    if (!io::jpeg::decode(data, size, limits, plain, error)) return error;
    checkShape(plain, "jpeg::decode");
    if (plain.width != header.width || plain.height != header.height || plain.channels != header.channels)
        broken("jpeg::decode gives another shape than jpeg::readHeader");
    std::string rgbaError;
    if (!io::jpeg::decode(data, size, limits, rgba, rgbaError, /*rgba=*/true))
        broken("jpeg::decode reads the file as " + std::to_string(plain.channels) +
               " channels but not as RGBA: " + rgbaError);
    checkShape(rgba, "jpeg::decode (rgba)");
    if (rgba.channels != 4 || rgba.width != plain.width || rgba.height != plain.height)
        broken("jpeg::decode (rgba) gives another shape");
    return "";
}

std::string heightMapTarget(const std::uint8_t* data, std::size_t size) {
    if (!isPngOrJpeg(data, size)) return kOtherFormat;
    const std::vector<std::uint8_t> repaired = withPngCrcsRepaired(data, size);
    const std::filesystem::path path = writeScratch("height", repaired.data(), repaired.size());
    const io::ImageLimits limits = fuzzImageLimits();
    try {
        // The order runHeight2Normal reads in: the header, then the pixels in the type the header gave.
        const io::ImageInfo info = io::readImageInfo(path, limits);
        auto convert = [&](const auto& height) {
            checkShape(height, "height map");
            if (height.width != info.width || height.height != info.height || height.channels != info.channels)
                broken("readImageInfo says " + std::to_string(info.width) + "x" + std::to_string(info.height) + "x" +
                       std::to_string(info.channels) + " but the pixels read are " + std::to_string(height.width) +
                       "x" + std::to_string(height.height) + "x" + std::to_string(height.channels));
            HeightToNormalOptions options;
            Image8 normal8;
            heightToNormal(height, normal8, options);
            checkShape(normal8, "heightToNormal (8-bit, central, repeat)");
            options.filter = HeightFilter::Sobel;
            options.wrap = BorderWrap::Clamp;
            options.channel = height.channels - 1;
            Image16 normal16;
            heightToNormal(height, normal16, options);
            checkShape(normal16, "heightToNormal (16-bit, sobel, clamp)");
        };
        if (info.pixelType == io::PixelType::UInt8) convert(io::readImage8(path, limits));
        else if (info.pixelType == io::PixelType::UInt16) convert(io::readImage16(path, limits));
        else convert(io::readImageFloat(path, limits));
    } catch (const Error& e) {
        return withoutScratch(e.what());
    }
    return "";
}

std::string compareTarget(const std::uint8_t* data, std::size_t size) {
    if (size < 4) return "too short for two images";
    std::uint32_t first = 0;
    std::memcpy(&first, data, 4);
    if (first > size - 4) return "the first image's length runs past the input";
    const std::uint8_t* expectedBytes = data + 4;
    const std::uint8_t* actualBytes = expectedBytes + first;
    const std::size_t second = size - 4 - first;
    if (!isPngOrJpeg(expectedBytes, first) || !isPngOrJpeg(actualBytes, second)) return kOtherFormat;
    const io::ImageLimits limits = fuzzImageLimits();
    try {
        // As runCompare reads them (cmd_compare.cpp readPair): both images, one size, RGB in both.
        const std::vector<std::uint8_t> a = withPngCrcsRepaired(expectedBytes, first);
        const std::vector<std::uint8_t> b = withPngCrcsRepaired(actualBytes, second);
        const Image8 expected = io::readImage8(writeScratch("expected", a.data(), a.size()), limits);
        const Image8 actual = io::readImage8(writeScratch("actual", b.data(), b.size()), limits);
        checkShape(expected, "expected");
        checkShape(actual, "actual");
        if (expected.width != actual.width || expected.height != actual.height) return "the sizes differ";
        if (expected.channels < 3 || actual.channels < 3) return "both images need RGB channels";
        compare::Mask foreground = compare::foregroundMask(expected);
        const compare::Mask other = compare::foregroundMask(actual);
        for (std::size_t i = 0; i < foreground.size(); ++i) foreground[i] = foreground[i] || other[i];
        const compare::Mask interior = compare::interiorMask(expected, actual, 1);
        const ImageF flipMap = compare::flipErrorMap(expected, actual);
        checkShape(flipMap, "flipErrorMap");
        for (const compare::Mask* mask : {static_cast<const compare::Mask*>(&foreground), &interior}) {
            const compare::Metrics metrics = compare::compareImages(expected, actual, *mask, 1.0);
            if (metrics.pixels != compare::count(*mask)) broken("compareImages counts other pixels than its mask");
            (void)compare::flipStats(flipMap, *mask);
        }
        const Image8 heat = compare::heatMap(expected, actual, 32.0);
        checkShape(heat, "heatMap");
        checkShape(compare::sideBySide(expected, actual, heat), "sideBySide");
        checkShape(compare::flipMagma(flipMap), "flipMagma");
    } catch (const Error& e) {
        return withoutScratch(e.what());
    }
    return "";
}

} // namespace wrinkle::fuzz
