// Slide "Normal Mapping", inverted: `wrinkle normal2height` — a tangent-space normal map in, the height map
// whose slopes fit it best (least squares) out. The maths is normalmap/integrate; this file is flags and files.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "request/args.h"
#include "app/commands.h"
#include "app/file_args.h"
#include "core/error.h"
#include "io/image_io.h"
#include "normalmap/convention.h"
#include "normalmap/encoding_checks.h"
#include "normalmap/integrate.h"
#include "normalmap/tiling.h"

namespace wrinkle::app {
namespace {

namespace fs = std::filesystem;
using namespace normalmap;

constexpr const char* kHelp = R"(usage: wrinkle normal2height NORMAL HEIGHT [options]

The inverse of height2normal: integrates a tangent-space normal map's slopes (-nx/nz, -ny/nz) into the
height field that fits them best by least squares. Tiling maps (--wrap repeat): Frankot-Chellappa in the
Fourier domain. Non-tiling maps (--wrap clamp): the same least squares in the cosine basis, a Poisson solve
with Neumann boundaries (DCT). Either divides by exactly the operator height2normal differentiates with, so
height2normal's output comes back up to a constant and 8-bit rounding. NORMAL: any image OpenImageIO reads.

options:
  --wrap W        repeat (the map tiles; default, as height2normal's) | clamp (edges do not wrap)
  --filter F      the derivative the slopes were taken with: central (height2normal's default) | sobel |
                  scharr | exact (the true derivative i*omega: a bake from geometry)
  --y-up          green = +Y toward the image top: OpenGL, glTF, Blender (default, or the file's
                  wrinkle:convention metadata)
  --y-down        green = +Y toward the image bottom: DirectX, Unreal
  --units U       normalised (default): heights in [0, 1], white --strength texels above black; texels:
                  heights in texel widths above the lowest point (.exr only: they exceed [0, 1])
  --strength S    normalised units: how many texels white stands above black, as height2normal's --strength
                  (default: the heights' own span, so they fill [0, 1]; the value used is printed and stored
                  as wrinkle:strength, and height2normal --strength S rebuilds the slopes)
  --bits B        16 (default) or 8 for .png and .tif; .exr is 32-bit float
  -h, --help      this text

Slopes steeper than 50 (normals at or past 88.9 degrees, or with z <= 0) are capped there and counted.
The mean height is free (any constant fits the same slopes): the lowest point is 0.
Exit status: 0 done, 1 a file could not be read or written (or is not a normal map), 2 a usage mistake.
)";

enum class Units { Normalised, Texels };

struct Request {
    fs::path input, output;
    std::string format;
    IntegrateOptions integrate;
    std::optional<GreenAxis> green; // none: metadata, else y-up
    Units units = Units::Normalised;
    std::optional<float> strength;
    int bits = 16;
};

Request parse(const std::vector<std::string>& argv) {
    Args args(argv, {"y-up", "y-down", "help"}, {"wrap", "filter", "units", "strength", "bits"});
    if (args.positionals().size() != 2)
        throw UsageError("expects two paths, NORMAL and HEIGHT; got " + std::to_string(args.positionals().size()) +
                         " (see --help)");
    Request r;
    r.input = args.positionals()[0];
    r.output = args.positionals()[1];
    r.format = dataImageFormat(r.output, "HEIGHT");
    if (samePath(r.input, r.output))
        throw UsageError("refusing to overwrite the normal map " + r.input.string() + " with its height map");
    r.integrate.wrap = args.getChoice("wrap", "repeat", {"repeat", "clamp"}) == "clamp" ? BorderWrap::Clamp : BorderWrap::Repeat;
    const std::string filter = args.getChoice("filter", "central", {"central", "sobel", "scharr", "exact"});
    r.integrate.model = filter == "sobel"    ? SlopeModel::Sobel
                        : filter == "scharr" ? SlopeModel::Scharr
                        : filter == "exact"  ? SlopeModel::Exact
                                             : SlopeModel::Central;
    if (args.flag("y-up") && args.flag("y-down")) throw UsageError("--y-up and --y-down contradict each other");
    if (args.flag("y-up")) r.green = GreenAxis::YUp;
    if (args.flag("y-down")) r.green = GreenAxis::YDown;
    r.units = args.getChoice("units", "normalised", {"normalised", "texels"}) == "texels" ? Units::Texels : Units::Normalised;
    if (args.has("strength")) {
        r.strength = args.getFloat("strength", 1.0f);
        if (!(*r.strength > 0.0f) || *r.strength > kMaxStrength)
            throw UsageError("--strength must be in (0, 1e6], got " + args.get("strength", ""));
        if (r.units == Units::Texels) throw UsageError("--strength sets normalised units; --units texels has none");
    }
    if (r.units == Units::Texels && r.format != "exr")
        throw UsageError("--units texels needs .exr output: heights in texels do not fit [0, 1]");
    r.bits = args.getInt("bits", 16, 8, 16);
    if (r.bits != 8 && r.bits != 16) throw UsageError("--bits must be 8 or 16, got " + std::to_string(r.bits));
    if (r.format == "exr" && args.has("bits")) throw UsageError("--bits applies to .png and .tif; .exr is 32-bit float");
    return r;
}

// The map decoded as its encoding check finds right (an sRGB transfer undone), refused when it is not one.
template <typename T>
NormalField decodeChecked(const Image<T>& image, const fs::path& path) {
    try {
        const EncodingReport e = checkEncoding(image);
        if (!e.looksLikeNormalMap)
            throw Error("does not look like a normal map: only " + std::to_string(int(std::lround(100 * e.shareNearUnit))) +
                        " % of texels decode to unit vectors (see `wrinkle inspect`)");
        NormalField field = decodeAsFound(image, e, ZeroCode::AsZero);
        if (field.nonFinite > 0)
            throw Error("texel (" + std::to_string(field.firstNonFiniteX) + ", " + std::to_string(field.firstNonFiniteY) +
                        ") is not finite (" + std::to_string(field.nonFinite) + " such texels): normals must be numbers");
        if (e.transfer != Transfer::Linear)
            std::fprintf(stderr, "wrinkle normal2height: warning: %s went through an sRGB transfer; undone before "
                                 "integrating (see `wrinkle inspect`)\n", path.string().c_str());
        return field;
    } catch (const Error& e) {
        throw Error(path.string() + ": " + e.what());
    }
}

NormalField readField(const fs::path& path, const io::ImageInfo& info) {
    if (info.pixelType == io::PixelType::UInt8) return decodeChecked(io::readImage8(path), path);
    if (info.pixelType == io::PixelType::UInt16) return decodeChecked(io::readImage16(path), path);
    return decodeChecked(io::readImageFloat(path), path);
}

GreenAxis chooseConvention(const Request& r, const io::ImageInfo& info, const NormalField& field) {
    const std::string meta = info.find("wrinkle:convention");
    const GreenAxis green = r.green ? *r.green : meta == "y-down" ? GreenAxis::YDown : GreenAxis::YUp;
    const CurlEvidence curl = curlEvidence(field);
    if (curl.verdict && *curl.verdict != green)
        std::fprintf(stderr, "wrinkle normal2height: warning: %s integrates as %s (curl ratio %.3g), not as the %s "
                             "assumed here: pass %s if it is\n",
                     r.input.string().c_str(), toString(*curl.verdict).c_str(), curl.ratio, toString(green).c_str(),
                     *curl.verdict == GreenAxis::YUp ? "--y-up" : "--y-down");
    return green;
}

template <typename T>
Image<T> quantised(const ImageF& unit, float maxCode) {
    Image<T> out(unit.width, unit.height, 1);
    for (std::size_t i = 0; i < unit.pixels.size(); ++i)
        out.pixels[i] = T(std::lround(std::clamp(unit.pixels[i], 0.0f, 1.0f) * maxCode));
    return out;
}

} // namespace

int runNormal2Height(const std::vector<std::string>& argv) {
    if (wantsHelp(argv)) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    const auto start = std::chrono::steady_clock::now();
    const Request r = parse(argv);
    const io::ImageInfo info = io::readImageInfo(r.input);
    const NormalField field = readField(r.input, info);
    const GreenAxis green = chooseConvention(r, info, field);
    if (r.integrate.wrap == BorderWrap::Repeat && tilingEvidence(field).tiles == std::optional<bool>(false))
        std::fprintf(stderr, "wrinkle normal2height: note: %s's edges do not wrap continuously; --wrap clamp may "
                             "suit it better (see `wrinkle inspect`)\n", r.input.string().c_str());
    const SlopeField slopes = slopesOf(field, green);
    ImageF heights = integrateSlopes(slopes, r.integrate);
    const auto [low, high] = std::minmax_element(heights.pixels.begin(), heights.pixels.end());
    const float lowest = *low, span = *high - *low;
    const float strength = r.units == Units::Texels ? 1.0f : r.strength.value_or(span > 0.0f ? span : 1.0f);
    if (r.units == Units::Normalised && span > strength * (1.0f + 1e-5f))
        throw Error(r.output.string() + ": the heights span " + std::to_string(span) + " texels, more than --strength " +
                    std::to_string(strength) + " holds in [0, 1]: raise --strength, or leave it out to fit the span");
    for (float& h : heights.pixels) h = (h - lowest) / strength;

    io::WriteOptions write;
    write.metadata = {{"wrinkle:convention", toString(green)},
                      {"wrinkle:wrap", toString(r.integrate.wrap)},
                      {"wrinkle:filter", toString(r.integrate.model)},
                      {"wrinkle:strength", r.units == Units::Texels ? std::string("texels") : std::to_string(strength)},
                      {"ImageDescription", "height map (white = high) integrated by wrinkle normal2height from " +
                                               r.input.filename().string()},
                      {"Software", "wrinkle normal2height"}};
    if (r.format == "exr") io::writeImage(r.output, heights, write);
    else if (r.bits == 16) io::writeImage(r.output, quantised<std::uint16_t>(heights, 65535.0f), write);
    else io::writeImage(r.output, quantised<std::uint8_t>(heights, 255.0f), write);

    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s (%dx%d) -> %s: %s, wrap %s (%s), filter %s; heights span %.4g texels; ", r.input.string().c_str(),
                info.width, info.height, r.output.string().c_str(), toString(green).c_str(),
                toString(r.integrate.wrap).c_str(),
                r.integrate.wrap == BorderWrap::Repeat ? "Frankot-Chellappa, FFT" : "Neumann Poisson, DCT",
                toString(r.integrate.model).c_str(), double(span));
    if (r.units == Units::Texels) std::printf("stored in texels");
    else std::printf("white = %.6g texels above black (height2normal --strength %.6g rebuilds the slopes)", double(strength), double(strength));
    if (slopes.capped > 0) std::printf("; %zu texels steeper than slope 50 capped", slopes.capped);
    std::printf(" (%.0f ms)\n", ms);
    return 0;
}

} // namespace wrinkle::app
