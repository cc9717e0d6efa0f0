// Image files through OpenImageIO (see image_io.h). Every failure is one wrinkle::Error line that starts
// with the file's path; sizes are checked from the header before a pixel buffer is allocated; writes go
// to a temporary file in the same folder and are renamed into place only once complete.
#include "io/image_io.h"

#include <atomic>
#include <cctype>
#include <memory>
#include <system_error>

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include "core/error.h"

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

void checkLimits(const fs::path& path, const OIIO::ImageSpec& spec, const ImageLimits& limits) {
    const long long w = spec.width, h = spec.height;
    if (w <= 0 || h <= 0) fail(path, "image has no pixels (" + sizeText(w, h) + ")");
    if (spec.depth > 1) fail(path, "is a volume (depth " + std::to_string(spec.depth) + "); only 2D images are read");
    if (w > limits.maxSide || h > limits.maxSide)
        fail(path, "image is " + sizeText(w, h) + "; each side may be at most " + std::to_string(limits.maxSide));
    if (w * h > limits.maxPixels)
        fail(path, "image is " + sizeText(w, h) + " = " + std::to_string(w * h) + " pixels; at most " +
                       std::to_string(limits.maxPixels) + " are read");
    if (spec.nchannels < 1 || spec.nchannels > limits.maxChannels)
        fail(path, "image has " + std::to_string(spec.nchannels) + " channels; 1 to " +
                       std::to_string(limits.maxChannels) + " are read");
}

// Opens the file and reads its header: the limits are checked here, before anything is allocated.
std::unique_ptr<OIIO::ImageInput> openChecked(const fs::path& path, const ImageLimits& limits) {
    std::error_code ec;
    if (!fs::exists(path, ec)) fail(path, "no such file");
    if (fs::is_directory(path, ec)) fail(path, "is a directory, not an image");
    // Pixels are data: never (un)premultiply by alpha on the way in.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path.string(), &config);
    if (!in) fail(path, "cannot read as an image: " + oneLine(OIIO::geterror()));
    checkLimits(path, in->spec(), limits);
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

// A name beside `path`, hidden, unique to this process and call, ending in the same extension (some
// writers look at it).
fs::path temporaryBeside(const fs::path& path) {
    static std::atomic<unsigned> counter{0};
    std::string name = ".";
    name.append(path.stem().string()).append(".tmp-").append(std::to_string(::getpid()));
    name.append("-").append(std::to_string(counter++)).append(path.extension().string());
    return path.parent_path() / name;
}

// Removes the temporary file unless the write got as far as renaming it.
class TemporaryFile {
  public:
    explicit TemporaryFile(fs::path path) : path_(std::move(path)) {}
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    ~TemporaryFile() {
        if (!committed_) {
            std::error_code ignored;
            fs::remove(path_, ignored);
        }
    }
    const fs::path& path() const { return path_; }
    void commitTo(const fs::path& target) {
        std::error_code ec;
        fs::rename(path_, target, ec);
        if (ec) fail(target, "cannot move the finished file into place: " + ec.message());
        committed_ = true;
    }

  private:
    fs::path path_;
    bool committed_ = false;
};

std::string lowerExtension(const fs::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

template <typename T>
void writeAs(const fs::path& path, const Image<T>& image, const WriteOptions& options, OIIO::TypeDesc type) {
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

    auto out = OIIO::ImageOutput::create(path.string());
    if (!out) fail(path, "no image format writes '" + path.extension().string() + "' files: " + oneLine(OIIO::geterror()));
    OIIO::ImageSpec spec(image.width, image.height, image.channels, type);
    const std::string ext = lowerExtension(path);
    if (ext == ".png") spec.attribute("png:compressionLevel", options.pngCompression);
    if (ext == ".tif" || ext == ".tiff") spec.attribute("compression", options.tiffCompression);
    if (ext == ".exr") spec.attribute("compression", options.exrCompression);
    spec.attribute("oiio:UnassociatedAlpha", 1); // the bytes given are the bytes stored, alpha or not
    for (const auto& [key, value] : options.metadata) spec.attribute(key, value);

    TemporaryFile temporary(temporaryBeside(path));
    if (!out->open(temporary.path().string(), spec))
        fail(path, "cannot create the file: " + oneLine(out->geterror()));
    bool written = out->write_image(type, image.pixels.data());
    std::string writeError = written ? "" : oneLine(out->geterror());
    bool closed = out->close();
    if (!written) fail(path, "cannot write its pixels: " + writeError);
    if (!closed) fail(path, "cannot finish the file: " + oneLine(out->geterror()));
    out.reset();
    temporary.commitTo(path);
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

ImageF readImageFloat(const fs::path& path, const ImageLimits& limits) {
    return readAs<float>(path, limits, OIIO::TypeDesc::FLOAT);
}
Image8 readImage8(const fs::path& path, const ImageLimits& limits) {
    return readAs<std::uint8_t>(path, limits, OIIO::TypeDesc::UINT8);
}
Image16 readImage16(const fs::path& path, const ImageLimits& limits) {
    return readAs<std::uint16_t>(path, limits, OIIO::TypeDesc::UINT16);
}

void writeImage(const fs::path& path, const Image8& image, const WriteOptions& options) {
    writeAs(path, image, options, OIIO::TypeDesc::UINT8);
}
void writeImage(const fs::path& path, const Image16& image, const WriteOptions& options) {
    writeAs(path, image, options, OIIO::TypeDesc::UINT16);
}
void writeImage(const fs::path& path, const ImageF& image, const WriteOptions& options) {
    writeAs(path, image, options, OIIO::TypeDesc::FLOAT);
}

} // namespace wrinkle::io
