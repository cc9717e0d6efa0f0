// What `wrinkle inspect` finds in a normal map (see normal_map_inspection.h). The maths is src/normalmap;
// this file decides which findings are faults and says each in one line.
#include "request/normal_map_inspection.h"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace wrinkle::request {
namespace {

namespace fs = std::filesystem;
using namespace normalmap;

std::string number(double v, int digits = 3) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    return text;
}
std::string percent(double share) { return number(100.0 * share, 3) + " %"; }

void addEncodingFaults(NormalMapInspection& r, const EncodingReport& e, const std::string& bits) {
    const double texels = double(std::max<std::size_t>(e.texels, 1));
    if (e.transfer == Transfer::UndoSrgbEncode)
        r.faults.push_back("sRGB: the texels went through an sRGB encode (saved as colour): median |len - 1| is " +
                           number(e.medianLengthError[0]) + " read as data, " + number(e.medianLengthError[1]) +
                           " after undoing it; store normal maps as linear data");
    if (e.transfer == Transfer::UndoSrgbDecode)
        r.faults.push_back("sRGB: the texels went through an sRGB decode (read as colour, saved as data): median "
                           "|len - 1| is " + number(e.medianLengthError[0]) + " read as data, " +
                           number(e.medianLengthError[2]) + " after undoing it; sample normal maps as UNORM, not SRGB");
    if (e.shareNonUnit > 0.5)
        r.faults.push_back("non-unit: " + percent(e.shareNonUnit) + " of texels are further from unit length than " +
                           bits + " rounding explains (|len - 1| > " + number(e.roundingTolerance, 2) + "; median " +
                           number(e.medianLengthError[std::size_t(e.transfer)]) +
                           "): lossy compression, filtering or an unnormalised export");
    if (double(e.negativeZ) / texels > kMaxNegativeZShare && e.space == MapSpace::Tangent)
        r.faults.push_back("z < 0: " + std::to_string(e.negativeZ) + " texels (" + percent(double(e.negativeZ) / texels) +
                           ") point into the surface");
    if (double(e.clamped) / texels > kMaxClampedShare)
        r.faults.push_back("clamped: " + std::to_string(e.clamped) + " texels (" + percent(double(e.clamped) / texels) +
                           ") have x or y at the end of the code range with z > 0.1: slopes were clipped");
    if (e.codeStep > 1)
        r.faults.push_back("quantised: the x and y codes step by " + std::to_string(e.codeStep) + " (an effective " +
                           number(r.info.bitsPerSample - std::log2(double(e.codeStep)), 3) +
                           "-bit map): posterised slopes band in highlights");
    if (e.space == MapSpace::Object)
        r.faults.push_back("object space: the mean normal is (" + number(e.meanUnit.x, 2) + ", " +
                           number(e.meanUnit.y, 2) + ", " + number(e.meanUnit.z, 2) + ") and " +
                           percent(double(e.negativeZ) / texels) +
                           " of texels have z < 0: this looks like an object-space map; the convention test "
                           "and wrinkle's tangent-space modes expect tangent space");
}

void addConventionFaults(NormalMapInspection& r, std::optional<GreenAxis> expected) {
    if (!r.verdict) return;
    for (const DeclaredConvention& d : r.declared)
        if (d.green != *r.verdict)
            r.faults.push_back("convention: the " + d.source + " says " + conventionName(d.green) +
                               ", the slopes say " + conventionName(*r.verdict) + " (curl ratio " +
                               number(r.curl.ratio) + ")");
    if (expected && *expected != *r.verdict)
        r.faults.push_back("convention: expected " + conventionName(*expected) + ", the slopes say " +
                           conventionName(*r.verdict) + " (curl ratio " + number(r.curl.ratio) + ")");
}

void declaredConventions(NormalMapInspection& r) {
    const std::string meta = r.info.find("wrinkle:convention");
    if (meta == "y-up" || meta == "y-down")
        r.declared.push_back({meta == "y-up" ? GreenAxis::YUp : GreenAxis::YDown, "metadata wrinkle:convention"});
    if (auto named = conventionInName(r.path)) r.declared.push_back({*named, "file name"});
}

template <typename T>
void judge(NormalMapInspection& r, const Image<T>& image, std::optional<GreenAxis> expected, bool reintegrate) {
    if (image.width < 3 || image.height < 3)
        throw Error(r.path.string() + ": " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                    " is too small to inspect: slopes need at least 3x3 texels");
    declaredConventions(r);
    if (image.channels < 2) {
        r.faults.push_back("not a normal map: one channel (a height map? `wrinkle height2normal` makes a normal map)");
        return;
    }
    const EncodingReport e = checkEncoding(image);
    r.encoding = e;
    r.field = decodeAsFound(image, e);
    if (r.field.nonFinite > 0)
        r.faults.push_back("non-finite: " + std::to_string(r.field.nonFinite) + " texels hold NaN or Inf (first at (" +
                           std::to_string(r.field.firstNonFiniteX) + ", " + std::to_string(r.field.firstNonFiniteY) +
                           ")); judged as flat below");
    if (!e.looksLikeNormalMap) {
        r.faults.push_back("not a normal map: only " + percent(e.shareNearUnit) +
                           " of texels decode to vectors within 0.1 of unit length (a normal map has most of them "
                           "there; a photo or a colour texture few)");
        return;
    }
    r.normalMap = true;
    const std::string bits = r.info.pixelType == io::PixelType::Float ? "float" : std::to_string(r.info.bitsPerSample) + "-bit";
    addEncodingFaults(r, e, bits);
    r.curl = curlEvidence(r.field);
    r.tiling = tilingEvidence(r.field);
    r.verdict = r.curl.verdict;
    if (reintegrate && e.space == MapSpace::Tangent) {
        const BorderWrap wrap = r.tiling.tiles.value_or(true) ? BorderWrap::Repeat : BorderWrap::Clamp;
        r.reintegration = reintegrationEvidence(r.field, wrap);
        if (r.verdict && r.reintegration->better && *r.reintegration->better != *r.verdict) r.verdict.reset();
    }
    if (e.space == MapSpace::Object) r.verdict.reset();
    addConventionFaults(r, expected);
}

std::vector<std::string> nameTokens(const std::string& stem) {
    std::vector<std::string> tokens;
    std::string current;
    auto flush = [&] {
        if (!current.empty()) tokens.push_back(current);
        current.clear();
    };
    for (std::size_t i = 0; i < stem.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(stem[i]);
        if (!std::isalnum(c)) {
            flush();
            continue;
        }
        // camel case: "NormalGL" → Normal, GL; "normalDx" → normal, Dx
        if (std::isupper(c) && i > 0 && std::islower(static_cast<unsigned char>(stem[i - 1]))) flush();
        current.push_back(char(std::tolower(c)));
    }
    flush();
    return tokens;
}

} // namespace

std::string conventionName(GreenAxis green) {
    return green == GreenAxis::YUp ? "OpenGL (y-up)" : "DirectX (y-down)";
}

std::optional<GreenAxis> conventionInName(const fs::path& path) {
    std::optional<GreenAxis> found;
    for (const std::string& token : nameTokens(path.stem().string())) {
        std::optional<GreenAxis> green;
        if (token == "gl" || token == "opengl" || token == "ogl") green = GreenAxis::YUp;
        if (token == "dx" || token == "directx") green = GreenAxis::YDown;
        if (!green) continue;
        if (found && *found != *green) return std::nullopt; // both named: it says nothing
        found = green;
    }
    return found;
}

NormalMapInspection inspectNormalMap(const fs::path& path, std::optional<GreenAxis> expected, bool reintegrate) {
    NormalMapInspection r;
    r.path = path;
    r.info = io::readImageInfo(path);
    if (r.info.pixelType == io::PixelType::UInt8) judge(r, io::readImage8(path), expected, reintegrate);
    else if (r.info.pixelType == io::PixelType::UInt16) judge(r, io::readImage16(path), expected, reintegrate);
    else judge(r, io::readImageFloat(path), expected, reintegrate);
    return r;
}

NormalMapInspection inspectNormalMap(const Image8& image, const fs::path& path, std::optional<GreenAxis> expected,
                                     bool reintegrate) {
    NormalMapInspection r;
    r.path = path;
    r.info.width = image.width;
    r.info.height = image.height;
    r.info.channels = image.channels;
    judge(r, image, expected, reintegrate);
    return r;
}

std::optional<std::string> conventionWarning(const Image8& image, const fs::path& path, GreenAxis declared) {
    if (image.width < 3 || image.height < 3) return std::nullopt;
    NormalMapInspection quick = inspectNormalMap(image, path, std::nullopt, false);
    if (!quick.verdict || *quick.verdict == declared) return std::nullopt;
    NormalMapInspection full = inspectNormalMap(image, path, std::nullopt, true);
    if (!full.verdict || *full.verdict == declared) return std::nullopt;
    return path.string() + " looks like " + conventionName(*full.verdict) + " (curl ratio " +
           number(full.curl.ratio) + "; `wrinkle inspect` tells more), but --normal-convention says " +
           conventionName(declared);
}

} // namespace wrinkle::request
