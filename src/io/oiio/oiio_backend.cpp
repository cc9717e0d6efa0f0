// The OpenImageIO half of src/io (see io/image_backend.h), built as the module libwrinkle_oiio.so: every
// format OIIO reads and writes, decoding from memory, and text for contact-sheet labels.
#include <algorithm>
#include <cctype>
#include <memory>
#include <system_error>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "core/error.h"
#include "io/image_backend.h"

namespace wrinkle::io {
namespace {

namespace fs = std::filesystem;

// OIIO messages can span lines; ours are one line.
std::string oneLine(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    return text.empty() ? "unknown OpenImageIO error" : text;
}

[[noreturn]] void fail(const fs::path& path, const std::string& what) { throw Error(path.string() + ": " + what); }

std::string sizeText(long long w, long long h) { return std::to_string(w) + "x" + std::to_string(h); }

// "" when the header is within the limits, else why not.
std::string limitProblem(const OIIO::ImageSpec& spec, const ImageLimits& limits) {
    const long long w = spec.width, h = spec.height;
    if (w <= 0 || h <= 0) return "image has no pixels (" + sizeText(w, h) + ")";
    if (spec.depth > 1) return "is a volume (depth " + std::to_string(spec.depth) + "); only 2D images are read";
    if (w > limits.maxSide || h > limits.maxSide)
        return "image is " + sizeText(w, h) + "; each side may be at most " + std::to_string(limits.maxSide);
    if (w * h > limits.maxPixels)
        return "image is " + sizeText(w, h) + " = " + std::to_string(w * h) + " pixels; at most " +
               std::to_string(limits.maxPixels) + " are read";
    if (spec.nchannels < 1 || spec.nchannels > limits.maxChannels)
        return "image has " + std::to_string(spec.nchannels) + " channels; 1 to " + std::to_string(limits.maxChannels) +
               " are read";
    return "";
}

// Opens the file and reads its header: the limits are checked here, before anything is allocated.
std::unique_ptr<OIIO::ImageInput> openChecked(const fs::path& path, const ImageLimits& limits) {
    // Pixels are data: never (un)premultiply by alpha on the way in.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path.string(), &config);
    if (!in) fail(path, "cannot read as an image: " + oneLine(OIIO::geterror()));
    std::string problem = limitProblem(in->spec(), limits);
    if (!problem.empty()) fail(path, problem);
    return in;
}

template <typename T>
Image<T> readAs(const fs::path& path, const ImageLimits& limits, OIIO::TypeDesc type) {
    auto in = openChecked(path, limits);
    const OIIO::ImageSpec& spec = in->spec();
    Image<T> image(spec.width, spec.height, spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, type, image.pixels.data()))
        fail(path, "cannot decode its pixels (corrupt or truncated?): " + oneLine(in->geterror()));
    in->close();
    return image;
}

std::string lowerExtension(const fs::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

template <typename T>
void writeAs(const fs::path& file, const fs::path& named, const Image<T>& image, const WriteOptions& options,
             OIIO::TypeDesc type) {
    auto out = OIIO::ImageOutput::create(named.string());
    if (!out) fail(named, "no image format writes '" + named.extension().string() + "' files: " + oneLine(OIIO::geterror()));
    OIIO::ImageSpec spec(image.width, image.height, image.channels, type);
    const std::string ext = lowerExtension(named);
    if (ext == ".png") spec.attribute("png:compressionLevel", std::min(options.pngCompression, 9)); // zlib's 0-9
    if (ext == ".tif" || ext == ".tiff") spec.attribute("compression", options.tiffCompression);
    if (ext == ".exr") spec.attribute("compression", options.exrCompression);
    spec.attribute("oiio:UnassociatedAlpha", 1); // the bytes given are the bytes stored, alpha or not
    for (const auto& [key, value] : options.metadata) spec.attribute(key, value);
    if (!out->open(file.string(), spec)) fail(named, "cannot create the file: " + oneLine(out->geterror()));
    bool written = out->write_image(type, image.pixels.data());
    std::string writeError = written ? "" : oneLine(out->geterror());
    bool closed = out->close();
    if (!written) fail(named, "cannot write its pixels: " + writeError);
    if (!closed) fail(named, "cannot finish the file: " + oneLine(out->geterror()));
}

class OiioBackend final : public ImageBackend {
  public:
    ImageInfo readInfo(const fs::path& path, const ImageLimits& limits) override {
        auto in = openChecked(path, limits);
        const OIIO::ImageSpec& spec = in->spec();
        ImageInfo info;
        info.width = spec.width;
        info.height = spec.height;
        info.channels = spec.nchannels;
        info.formatName = in->format_name();
        OIIO::TypeDesc format = spec.format;
        info.pixelType = format == OIIO::TypeDesc::UINT8    ? PixelType::UInt8
                         : format == OIIO::TypeDesc::UINT16 ? PixelType::UInt16
                                                            : PixelType::Float;
        info.bitsPerSample = spec.get_int_attribute("oiio:BitsPerSample", int(format.size() * 8));
        for (const auto& attribute : spec.extra_attribs)
            if (attribute.type() == OIIO::TypeString)
                info.metadata.emplace_back(attribute.name().string(), attribute.get_string());
        in->close();
        return info;
    }
    ImageF readFloat(const fs::path& path, const ImageLimits& limits) override {
        return readAs<float>(path, limits, OIIO::TypeDesc::FLOAT);
    }
    Image8 read8(const fs::path& path, const ImageLimits& limits) override {
        return readAs<std::uint8_t>(path, limits, OIIO::TypeDesc::UINT8);
    }
    Image16 read16(const fs::path& path, const ImageLimits& limits) override {
        return readAs<std::uint16_t>(path, limits, OIIO::TypeDesc::UINT16);
    }
    void write8(const fs::path& file, const fs::path& named, const Image8& image, const WriteOptions& options) override {
        writeAs(file, named, image, options, OIIO::TypeDesc::UINT8);
    }
    void write16(const fs::path& file, const fs::path& named, const Image16& image, const WriteOptions& options) override {
        writeAs(file, named, image, options, OIIO::TypeDesc::UINT16);
    }
    void writeFloat(const fs::path& file, const fs::path& named, const ImageF& image, const WriteOptions& options) override {
        writeAs(file, named, image, options, OIIO::TypeDesc::FLOAT);
    }

    Image8 decode8(const unsigned char* bytes, std::size_t size, const std::string& format,
                   const ImageLimits& limits) override {
        OIIO::Filesystem::IOMemReader memory(const_cast<unsigned char*>(bytes), size);
        auto in = OIIO::ImageInput::open("memory." + format, nullptr, &memory);
        if (!in) throw Error("cannot decode: " + oneLine(OIIO::geterror()));
        const OIIO::ImageSpec& spec = in->spec();
        std::string problem = limitProblem(spec, limits);
        if (!problem.empty()) throw Error(problem);
        Image8 decoded(spec.width, spec.height, spec.nchannels);
        if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, decoded.pixels.data()))
            throw Error("cannot decode its pixels: " + oneLine(in->geterror()));
        return decoded;
    }

    void drawText(Image8& rgba, int x, int y, const std::string& text, int size, const std::string& font,
                  const float colour[4]) override {
        OIIO::ImageSpec spec(rgba.width, rgba.height, 4, OIIO::TypeDesc::UINT8);
        OIIO::ImageBuf wrapped(spec, rgba.pixels.data()); // draws straight into our pixels
        if (!OIIO::ImageBufAlgo::render_text(wrapped, x, y, text, size, font, OIIO::cspan<float>(colour, 4)))
            throw Error("cannot draw text (" + oneLine(wrapped.geterror()) + "); install fonts-dejavu-core");
    }
    int textWidth(const std::string& text, int size, const std::string& font) override {
        return OIIO::ImageBufAlgo::text_size(text, size, font).width();
    }
};

} // namespace
} // namespace wrinkle::io

extern "C" __attribute__((visibility("default"))) wrinkle::io::ImageBackend* wrinkle_image_backend() {
    static wrinkle::io::OiioBackend backend;
    return &backend;
}
