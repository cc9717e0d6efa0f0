// Slide "Normal Mapping": `wrinkle height2normal` — a height map file in, a tangent-space normal map file out.
// The math is core/height_to_normal; this file is flags, files, conventions said out loud.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "request/args.h"
#include "app/commands.h"
#include "app/file_args.h"
#include "core/error.h"
#include "core/height_to_normal.h"
#include "io/image_io.h"

namespace wrinkle::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kHelp = R"(usage: wrinkle height2normal HEIGHT NORMAL [options]

Converts a height map (white = high) into a tangent-space normal map, as on the lecture's slide
"Normal Mapping": per texel the gradient by central differences, n = normalize(-dh/dx, -dh/dy, 1),
range-compressed as c = round((n + 1) * 127.5). Any image OpenImageIO reads is accepted (PNG, TIFF,
EXR, JPEG, ...: 8-bit, 16-bit or float). The output format follows NORMAL's extension.

options:
  --strength S    how tall white stands above black, in texel widths (default 4). Slopes are height
                  differences times S per texel: at S = 255 a ramp rising one 8-bit step per texel
                  tilts 45 degrees; at S = 4 a black-to-white rise over 4 texels does. Float height
                  maps: a height difference of 1.0 counts as S texels. Range (0, 1e6]. Also spelled
                  --height-strength, render's name for it: both default to 4, so a map baked here and
                  bump mapping from its height map (render --mode bump --height H) agree.
  --filter F      central (the lecture's, default) | sobel | scharr. All three are scaled to give the
                  same slope on a linear ramp; sobel and scharr also smooth across the gradient.
  --wrap W        repeat (tiling textures, default) | clamp (edge texels repeat outward)
  --y-up          green = +Y toward the image top: OpenGL, glTF, Blender (default)
  --y-down        green = +Y toward the image bottom: DirectX, Unreal
  --channel C     which channel holds the height: 0, 1, ... or luminance (Rec. 709). Default: the only
                  channel; red for grey stored as RGB; luminance for a coloured image.
  --invert        a depth map: white = low
  --bits B        8 (default) or 16 bits per channel for .png and .tif output; .exr output is always
                  32-bit float holding n itself in [-1, 1], not range-compressed.
  -h, --help      this text

The chosen convention is printed and stored in the output's metadata (wrinkle:convention and the
image description). Non-finite float heights (NaN, Inf) are refused, naming the first such texel.
NORMAL must differ from HEIGHT; it is written to a temporary file and renamed into place.
Exit status: 0 done, 1 a file could not be read or written, 2 a usage mistake.
)";

struct Request {
    fs::path input, output;
    HeightToNormalOptions options;
    std::string channel; // "" (automatic), "luminance" or a number
    int bits = 8;
    std::string format; // "png", "tiff", "exr"
};

Request parse(const std::vector<std::string>& argv) {
    Args args(argv, {"y-up", "y-down", "invert", "help"}, {"strength", "height-strength", "filter", "wrap", "channel", "bits"});
    if (args.positionals().size() != 2)
        throw UsageError("expects two paths, HEIGHT and NORMAL; got " + std::to_string(args.positionals().size()) +
                         " (see --help)");
    Request r;
    r.input = args.positionals()[0];
    r.output = args.positionals()[1];
    r.format = dataImageFormat(r.output, "NORMAL");
    if (samePath(r.input, r.output))
        throw UsageError("refusing to overwrite the height map " + r.input.string() + " with its normal map");
    // --height-strength is render's name for the same quantity; --strength the short one.
    if (args.has("strength") && args.has("height-strength"))
        throw UsageError("--strength and --height-strength are the same option: give one");
    const char* strengthFlag = args.has("height-strength") ? "height-strength" : "strength";
    r.options.strength = args.getFloat(strengthFlag, kDefaultHeightStrength);
    if (!(r.options.strength > 0.0f) || r.options.strength > kMaxStrength)
        throw UsageError(std::string("--") + strengthFlag + " must be in (0, 1e6], got " + args.get(strengthFlag, ""));
    std::string filter = args.getChoice("filter", "central", {"central", "sobel", "scharr"});
    r.options.filter = filter == "sobel" ? HeightFilter::Sobel : filter == "scharr" ? HeightFilter::Scharr : HeightFilter::Central;
    r.options.wrap = args.getChoice("wrap", "repeat", {"repeat", "clamp"}) == "clamp" ? BorderWrap::Clamp : BorderWrap::Repeat;
    if (args.flag("y-up") && args.flag("y-down")) throw UsageError("--y-up and --y-down contradict each other");
    r.options.green = args.flag("y-down") ? GreenAxis::YDown : GreenAxis::YUp;
    r.options.invert = args.flag("invert");
    r.channel = args.get("channel", "");
    if (!r.channel.empty() && r.channel != "luminance") r.options.channel = args.getInt("channel", 0, 0, 63);
    r.bits = args.getInt("bits", 8, 8, 16);
    if (r.bits != 8 && r.bits != 16) throw UsageError("--bits must be 8 or 16, got " + std::to_string(r.bits));
    if (r.format == "exr" && args.has("bits"))
        throw UsageError("--bits applies to .png and .tif; .exr output is always 32-bit float");
    return r;
}

std::string conventionText(GreenAxis green) {
    return green == GreenAxis::YUp ? "y-up (OpenGL/glTF: green = +Y toward the image top)"
                                   : "y-down (DirectX: green = +Y toward the image bottom)";
}

// Rec. 709 luma of channels 0..2, with integer heights normalised to [0, 1] like the converter reads them.
template <typename T>
ImageF luminance(const Image<T>& image) {
    const float scale = std::is_floating_point_v<T> ? 1.0f : 1.0f / float(std::numeric_limits<T>::max());
    ImageF out(image.width, image.height, 1);
    for (std::size_t i = 0, p = 0; i < out.pixels.size(); ++i, p += std::size_t(image.channels))
        out.pixels[i] = scale * (0.2126f * float(image.pixels[p]) + 0.7152f * float(image.pixels[p + 1]) +
                                 0.0722f * float(image.pixels[p + 2]));
    return out;
}

template <typename T>
bool colourChannelsEqual(const Image<T>& image) {
    for (std::size_t p = 0; p < image.pixels.size(); p += std::size_t(image.channels))
        if (image.pixels[p] != image.pixels[p + 1] || image.pixels[p] != image.pixels[p + 2]) return false;
    return true;
}

template <typename Out, typename In>
void convertAndWrite(const Image<In>& height, const Request& r, const std::string& description,
                     const std::string& encoding) {
    Image<Out> normal;
    try {
        heightToNormal(height, normal, r.options);
    } catch (const Error& e) {
        throw Error(r.input.string() + ": " + e.what());
    }
    io::WriteOptions write;
    write.metadata = {{"wrinkle:convention", toString(r.options.green)},
                      {"wrinkle:encoding", encoding},
                      {"wrinkle:strength", std::to_string(r.options.strength)},
                      {"wrinkle:filter", toString(r.options.filter)},
                      {"wrinkle:wrap", toString(r.options.wrap)},
                      {"ImageDescription", description},
                      {"Software", "wrinkle height2normal"}};
    io::writeImage(r.output, normal, write);
}

// Picks the channel, then the output type; returns how the height was read (for the report line).
template <typename In>
std::string convert(const Image<In>& height, Request& r, const std::string& description, const std::string& encoding) {
    std::string source;
    const ImageF* chosen = nullptr;
    ImageF luma;
    if (r.channel == "luminance" || (r.channel.empty() && height.channels >= 3 && !colourChannelsEqual(height))) {
        if (height.channels < 3) {
            source = "channel 0 (a grey image is its own luminance)";
        } else {
            luma = luminance(height);
            chosen = &luma;
            r.options.channel = 0;
            source = "luminance of RGB";
        }
    } else if (r.channel.empty()) {
        source = height.channels >= 3 ? "channel 0 (grey stored as RGB)" : "channel 0";
    } else {
        if (r.options.channel >= height.channels)
            throw UsageError("--channel " + r.channel + ": " + r.input.string() + " has " +
                             std::to_string(height.channels) + " channel(s), 0 to " + std::to_string(height.channels - 1));
        source = "channel " + r.channel;
    }
    auto run = [&](const auto& image) {
        if (r.format == "exr") convertAndWrite<float>(image, r, description, encoding);
        else if (r.bits == 16) convertAndWrite<std::uint16_t>(image, r, description, encoding);
        else convertAndWrite<std::uint8_t>(image, r, description, encoding);
    };
    if (chosen != nullptr) run(*chosen);
    else run(height);
    return source;
}

} // namespace

int runHeight2Normal(const std::vector<std::string>& argv) {
    if (wantsHelp(argv)) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    const auto start = std::chrono::steady_clock::now();
    Request r = parse(argv);
    const io::ImageInfo info = io::readImageInfo(r.input);
    const std::string bits = info.pixelType == io::PixelType::Float ? "float"
                                                                     : std::to_string(info.bitsPerSample) + "-bit";
    const std::string encoding = r.format == "exr" ? "float32 n (no range compression)"
                                 : r.bits == 16    ? "unorm16 c = round((n + 1) * 32767.5)"
                                                   : "unorm8 c = round((n + 1) * 127.5)";
    const std::string description = "tangent-space normal map, " + conventionText(r.options.green) + ", " + encoding +
                                    ", strength " + std::to_string(r.options.strength) + " texels, filter " +
                                    toString(r.options.filter) + ", wrap " + toString(r.options.wrap) +
                                    (r.options.invert ? ", inverted" : "") + ", from " + r.input.filename().string();
    std::string source;
    if (info.pixelType == io::PixelType::UInt8) source = convert(io::readImage8(r.input), r, description, encoding);
    else if (info.pixelType == io::PixelType::UInt16) source = convert(io::readImage16(r.input), r, description, encoding);
    else source = convert(io::readImageFloat(r.input), r, description, encoding);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s (%dx%d, %s, %s) -> %s: %s; %s; strength %g texels, %s, %s%s (%.0f ms)\n", r.input.string().c_str(),
                info.width, info.height, bits.c_str(), source.c_str(), r.output.string().c_str(),
                conventionText(r.options.green).c_str(), encoding.c_str(), double(r.options.strength),
                toString(r.options.filter).c_str(), toString(r.options.wrap).c_str(),
                r.options.invert ? ", inverted" : "", ms);
    return 0;
}

} // namespace wrinkle::app
