// `wrinkle inspect MAP`: a normal map's green convention (from the integrability of its slopes) and its
// encoding faults, each with the number behind it; `--fix` writes it converted and re-encoded.
// The findings are app/normal_map_inspection; this file is flags, printing and the fix.
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "request/args.h"
#include "app/commands.h"
#include "app/file_args.h"
#include "request/normal_map_inspection.h"
#include "core/error.h"
#include "core/height_to_normal.h"

namespace wrinkle::app {

using namespace request; // the flags, the scene they describe and the session they open
namespace {

namespace fs = std::filesystem;
using namespace normalmap;
using nlohmann::json;

constexpr const char* kHelp = R"(usage: wrinkle inspect MAP [--json] [--expect gl|dx] [--fix OUT --to gl|dx [--from gl|dx]]

Tells a tangent-space normal map's green convention and its encoding faults, each with the number behind it.
MAP may be any image OpenImageIO reads (8-bit, 16-bit, float).

Convention: OpenGL (y-up: glTF, Blender; green = +Y toward the image top) or DirectX (y-down: Unreal, many
game assets). Under the right convention the slopes (-nx/nz, -ny/nz) are the gradient of a height field and
their curl is (near) zero; under the wrong one it is twice the surface's mixed second derivative. The
confidence is the ratio of the two RMS curls; below 1.2, or when the map's blocks do not agree beyond chance
(3 sigma of a fair coin), the verdict is "undecided" (flat maps, separable patterns, tiny maps). A second
opinion integrates the slopes both ways and says which heights rebuild the map better.

Faults: not a normal map; sRGB (saved or read as colour); non-unit vectors; z < 0; clipped codes;
posterised codes; object space; a convention that contradicts the file's metadata (wrinkle:convention), its
name (NormalGL, _dx, ...) or --expect. Also reported: tiling (do the edges wrap continuously?).

options:
  --json          print every number as one JSON object
  --expect C      gl or dx: a verdict that differs is a fault (for CI checks of a project's maps)
  --fix OUT       write MAP converted to --to's convention: the sRGB transfer undone if one was found, every
                  vector renormalised (z < 0 lifted to the tangent plane), re-encoded as c = round((n + 1) * 127.5)
                  (8-bit MAP) or its 16-bit twin (16-bit or float MAP); .exr keeps floats. Atomic.
  --to C          gl or dx: the convention --fix writes
  --from C        gl or dx: the convention MAP is in, when inspect cannot tell (default: the verdict, else the
                  metadata or the file name)
  -h, --help      this text

Exit status: 0 no fault, 1 faults found (each listed), 2 MAP cannot be read or inspected, or a usage mistake.
)";

struct Request {
    fs::path map;
    bool json = false;
    std::optional<GreenAxis> expect, from, to;
    std::optional<fs::path> fix;
};

std::optional<GreenAxis> conventionFlag(const Args& args, const std::string& name) {
    if (!args.has(name)) return std::nullopt;
    return args.getChoice(name, "gl", {"gl", "dx"}) == "gl" ? GreenAxis::YUp : GreenAxis::YDown;
}

Request parse(const std::vector<std::string>& argv) {
    Args args(argv, {"json", "help"}, {"expect", "fix", "to", "from"});
    if (args.positionals().size() != 1)
        throw UsageError("expects one path, MAP; got " + std::to_string(args.positionals().size()) + " (see --help)");
    Request r;
    r.map = args.positionals()[0];
    r.json = args.flag("json");
    r.expect = conventionFlag(args, "expect");
    r.from = conventionFlag(args, "from");
    r.to = conventionFlag(args, "to");
    if (auto fix = args.get("fix")) r.fix = fs::path(*fix);
    if (r.fix && !r.to) throw UsageError("--fix needs --to gl|dx: the convention to write");
    if (!r.fix && (r.to || r.from)) throw UsageError("--to and --from only go with --fix OUT");
    if (r.fix) {
        dataImageFormat(*r.fix, "--fix OUT");
        if (samePath(r.map, *r.fix)) throw UsageError("refusing to overwrite MAP itself with --fix; give another path");
    }
    return r;
}

std::string fixed(double v, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    return text;
}

std::string verdictText(const NormalMapInspection& r) {
    return r.verdict ? conventionName(*r.verdict) : "undecided";
}

void printText(const NormalMapInspection& r) {
    const auto& i = r.info;
    std::printf("%s: %dx%d, %d channel(s), %s\n", r.path.string().c_str(), i.width, i.height, i.channels,
                i.pixelType == io::PixelType::Float ? "float" : (std::to_string(i.bitsPerSample) + "-bit").c_str());
    if (r.normalMap) {
        const CurlEvidence& c = r.curl;
        std::printf("convention: %s - RMS curl y-up %.4g, y-down %.4g, ratio %.3g (decisive from %.3g); %d of %d "
                    "blocks agree (%.1f sigma)\n",
                    verdictText(r).c_str(), c.rmsYUp, c.rmsYDown, c.ratio, kDecisiveCurlRatio,
                    c.rmsYUp < c.rmsYDown ? c.blocksYUp : c.blocks - c.blocksYUp, c.blocks, c.voteSigmas);
        if (r.reintegration)
            std::printf("second opinion: reintegrated heights rebuild the map to %.3g deg (y-up) and %.3g deg (y-down) "
                        "mean angle: %s\n",
                        r.reintegration->meanDegreesYUp, r.reintegration->meanDegreesYDown,
                        r.reintegration->better ? conventionName(*r.reintegration->better).c_str() : "no preference");
        const EncodingReport& e = *r.encoding;
        std::printf("encoding: median |len - 1| %.4f read as data, %.4f undoing an sRGB encode, %.4f undoing an sRGB "
                    "decode; %s non-unit beyond rounding (%.2g); %zu with z < 0; %zu clipped; code step %d%s\n",
                    e.medianLengthError[0], e.medianLengthError[1], e.medianLengthError[2],
                    (fixed(100.0 * e.shareNonUnit, 1) + " %").c_str(), e.roundingTolerance, e.negativeZ, e.clamped,
                    e.codeStep, e.byteCodesInWideFile ? " (8-bit codes in a wider file)" : "");
        std::printf("space: %s (mean normal %.3f, %.3f, %.3f)\n", e.space == MapSpace::Tangent ? "tangent" : "object",
                    e.meanUnit.x, e.meanUnit.y, e.meanUnit.z);
        const TilingEvidence& t = r.tiling;
        std::printf("tiling: %s - seam step %.3g x (columns) and %.3g x (rows) the neighbour step; unrelated texels "
                    "%.3g x and %.3g x\n",
                    t.tiles ? (*t.tiles ? "edges wrap continuously" : "edges do not wrap") : "cannot tell (noise-like)",
                    t.x.seam, t.y.seam, t.x.unrelated, t.y.unrelated);
    }
    for (const DeclaredConvention& d : r.declared)
        std::printf("declared: %s says %s\n", d.source.c_str(), conventionName(d.green).c_str());
    for (const std::string& f : r.faults) std::printf("fault: %s\n", f.c_str());
    std::printf("%s\n", r.faults.empty() ? "no faults" : (std::to_string(r.faults.size()) + " fault(s)").c_str());
}

json conventionJson(std::optional<GreenAxis> g) {
    return g ? json(*g == GreenAxis::YUp ? "gl" : "dx") : json(nullptr);
}

void printJson(const NormalMapInspection& r) {
    json j = {{"file", r.path.string()},
              {"width", r.info.width},
              {"height", r.info.height},
              {"channels", r.info.channels},
              {"normal_map", r.normalMap},
              {"verdict", conventionJson(r.verdict)},
              {"faults", r.faults}};
    for (const DeclaredConvention& d : r.declared) j["declared"].push_back({{"by", d.source}, {"convention", conventionJson(d.green)}});
    if (r.normalMap) {
        const CurlEvidence& c = r.curl;
        j["curl"] = {{"rms_y_up", c.rmsYUp}, {"rms_y_down", c.rmsYDown}, {"ratio", std::isfinite(c.ratio) ? c.ratio : 1e300},
                     {"threshold", kDecisiveCurlRatio}, {"samples", c.samples}, {"blocks", c.blocks},
                     {"blocks_y_up", c.blocksYUp}, {"vote_sigmas", c.voteSigmas}, {"verdict", conventionJson(c.verdict)}};
        if (r.reintegration)
            j["reintegration"] = {{"mean_degrees_y_up", r.reintegration->meanDegreesYUp},
                                  {"mean_degrees_y_down", r.reintegration->meanDegreesYDown},
                                  {"better", conventionJson(r.reintegration->better)}};
        const EncodingReport& e = *r.encoding;
        const char* transfers[] = {"linear", "undo-srgb-encode", "undo-srgb-decode"};
        j["encoding"] = {{"transfer", transfers[int(e.transfer)]},
                         {"median_length_error", e.medianLengthError},
                         {"rounding_tolerance", e.roundingTolerance},
                         {"share_non_unit", e.shareNonUnit},
                         {"share_near_unit", e.shareNearUnit},
                         {"negative_z", e.negativeZ},
                         {"clamped", e.clamped},
                         {"code_step", e.codeStep},
                         {"byte_codes_in_wide_file", e.byteCodesInWideFile},
                         {"mean_unit", {e.meanUnit.x, e.meanUnit.y, e.meanUnit.z}},
                         {"space", e.space == MapSpace::Tangent ? "tangent" : "object"}};
        const TilingEvidence& t = r.tiling;
        j["tiling"] = {{"tiles", t.tiles ? json(*t.tiles) : json(nullptr)},
                       {"seam_x", t.x.seam}, {"seam_y", t.y.seam},
                       {"unrelated_x", t.x.unrelated}, {"unrelated_y", t.y.unrelated}};
    }
    std::printf("%s\n", j.dump(2).c_str());
}

void writeFix(const NormalMapInspection& r, const Request& q) {
    if (!r.normalMap) throw Error(r.path.string() + ": not fixing what is not a normal map (see the faults)");
    std::optional<GreenAxis> from = q.from ? q.from : r.verdict;
    if (!from && !r.declared.empty()) from = r.declared.front().green;
    if (!from)
        throw UsageError("cannot tell the convention of " + r.path.string() +
                         " (undecided, and neither its metadata nor its name says): give --from gl|dx");
    io::WriteOptions write;
    write.metadata = {{"wrinkle:convention", toString(*q.to)},
                      {"ImageDescription", "tangent-space normal map, " + conventionName(*q.to) +
                                               ", fixed by wrinkle inspect from " + r.path.filename().string()},
                      {"Software", "wrinkle inspect --fix"}};
    const std::string format = dataImageFormat(*q.fix, "--fix OUT");
    if (format == "exr") {
        write.metadata.push_back({"wrinkle:encoding", "float32 n (no range compression)"});
        io::writeImage(*q.fix, encodeNormalsFloat(r.field, *from, *q.to), write);
    } else if (r.info.pixelType == io::PixelType::UInt8) {
        write.metadata.push_back({"wrinkle:encoding", "unorm8 c = round((n + 1) * 127.5)"});
        io::writeImage(*q.fix, encodeNormals8(r.field, *from, *q.to), write);
    } else {
        write.metadata.push_back({"wrinkle:encoding", "unorm16 c = round((n + 1) * 32767.5)"});
        io::writeImage(*q.fix, encodeNormals16(r.field, *from, *q.to), write);
    }
    std::fprintf(stderr, "wrote %s: %s -> %s%s\n", q.fix->string().c_str(), conventionName(*from).c_str(),
                 conventionName(*q.to).c_str(),
                 r.encoding && r.encoding->transfer != Transfer::Linear ? ", sRGB transfer undone" : "");
}

} // namespace

int runInspect(const std::vector<std::string>& argv) {
    if (wantsHelp(argv)) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    const Request q = parse(argv);
    NormalMapInspection r;
    try {
        r = inspectNormalMap(q.map, q.expect, true);
    } catch (const Error& e) {
        std::fprintf(stderr, "wrinkle inspect: %s\n", e.what());
        return 2; // cannot read or inspect
    }
    if (q.json) printJson(r);
    else printText(r);
    if (q.fix) writeFix(r, q);
    return r.faults.empty() ? 0 : 1;
}

} // namespace wrinkle::app
