// `wrinkle compare EXPECTED ACTUAL`: the metrics (pixel differences, SSIM, NVIDIA's FLIP), pass/fail against
// thresholds, and pictures of the difference.
#include "request/args.h"
#include "app/commands.h"
#include "compare/diff_images.h"
#include "compare/flip.h"
#include "compare/metrics.h"
#include "compare/tolerance.h"
#include "core/error.h"
#include "io/image_io.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace wrinkle::app {

namespace {
constexpr const char* kCompareHelp =
    R"(usage: wrinkle compare EXPECTED ACTUAL [thresholds] [--diff FILE] [--strip FILE] [--flip-map FILE]
                       [--json]

Compares two images of one size (RGB channels, in 8-bit steps). Exit 0: within every threshold given;
1: over a threshold; 2: an error (unreadable file, different sizes, bad flag, an output not written).

thresholds (each optional; default: --max-mean 1):
  --max-mean X        mean absolute difference
  --max-abs X         largest channel difference of any pixel
  --max-rmse X        root mean square difference
  --min-psnr DB       peak signal-to-noise ratio against 255
  --min-ssim S        mean SSIM of the luma (8x8 windows), in [0, 1]
  --max-over S        share in [0, 1] of pixels differing by more than --threshold (default 1)
  --max-flip F        mean FLIP error in [0, 1] (NVIDIA's LDR-FLIP: how different the images look to a
                      viewer flipping between them; 0 = identical; symmetric in the two images)
  --mask KIND         none (default), foreground (what either image drew over its corner colour),
                      interior (foreground less a 1-pixel silhouette edge); FLIP is pooled over it too
FLIP:
  --flip-ppd P        the observer's pixels per degree of visual angle (default 67.02: 0.7 m from a
                      0.7 m wide display 3840 pixels across, FLIP's own default), in (0, 1000]
outputs:
  --diff FILE         heat map of the difference (black = equal; yellow = --diff-scale steps or more)
  --diff-scale X      steps at full heat (default 32)
  --strip FILE        expected | actual | diff side by side
  --flip-map FILE     the FLIP error per pixel: in magma colours, as NVIDIA's flip tool paints it (.png and
                      other 8-bit formats), or the error itself in one float channel (.exr)
  --json              print the metrics as one JSON object instead of a line; a PSNR of identical images
                      (infinite; the line says inf) is null there, JSON having no infinity
)";

struct Inputs {
    Image8 expected, actual;
};

// The two images, or the reason (one line) they cannot be compared.
Inputs readPair(const std::string& expectedPath, const std::string& actualPath) {
    Inputs in{io::readImage8(expectedPath), io::readImage8(actualPath)};
    if (in.expected.width != in.actual.width || in.expected.height != in.actual.height)
        throw Error(expectedPath + " is " + std::to_string(in.expected.width) + "x" +
                    std::to_string(in.expected.height) + " but " + actualPath + " is " +
                    std::to_string(in.actual.width) + "x" + std::to_string(in.actual.height));
    if (in.expected.channels < 3 || in.actual.channels < 3) throw Error("both images need RGB channels");
    return in;
}

compare::Mask maskOf(const std::string& kind, const Inputs& in) {
    if (kind == "foreground") {
        auto a = compare::foregroundMask(in.expected), b = compare::foregroundMask(in.actual);
        for (std::size_t i = 0; i < a.size(); ++i)
            a[i] = a[i] || b[i];
        return a;
    }
    if (kind == "interior") return compare::interiorMask(in.expected, in.actual, 1);
    return {};
}

struct Results {
    compare::Metrics pixels;
    compare::FlipStats flip;
    float pixelsPerDegree;
};

// The thresholds given as flags (compare/tolerance.h names them), each broken one as "NAME VALUE vs LIMIT".
std::vector<std::string> failedThresholds(const Args& args, const Results& r) {
    compare::Tolerances limits;
    for (const auto& info : compare::toleranceTable())
        if (args.has(info.name)) limits[info.name] = args.getFloat(info.name, 0.0f);
    const bool byDefault = !limits.any();
    if (byDefault) limits["max-mean"] = 1.0;
    std::vector<std::string> failures;
    for (const auto& info : compare::toleranceTable()) {
        auto limit = limits.limit(info.name);
        if (!limit) continue;
        double value = compare::metricValue(info.name, r.pixels, r.flip);
        if (info.isMaximum ? value > *limit : value < *limit)
            failures.push_back(std::string(info.name) + " " + std::to_string(value) + " vs " +
                               (byDefault ? std::string("1 (default)") : *args.get(info.name)));
    }
    return failures;
}

// A JSON number, or null for what JSON cannot hold (infinity, NaN).
std::string jsonNumber(double v, int decimals) {
    if (!std::isfinite(v)) return "null";
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    return text;
}

void printJson(const Results& r, bool pass) {
    const compare::Metrics& m = r.pixels;
    const compare::FlipStats& f = r.flip;
    std::printf(
        "{\"pass\": %s, \"mean_abs\": %s, \"max_abs\": %s, \"rmse\": %s, \"psnr\": %s, \"ssim\": %s, "
        "\"over_threshold\": %s, \"pixels\": %lld, \"worst\": [%d, %d], "
        "\"flip\": {\"mean\": %s, \"weighted_median\": %s, \"weighted_quartile1\": %s, "
        "\"weighted_quartile3\": %s, \"max\": %s, \"max_at\": [%d, %d], \"pixels_per_degree\": %s}}\n",
        pass ? "true" : "false", jsonNumber(m.meanAbs, 6).c_str(), jsonNumber(m.maxAbs, 0).c_str(),
        jsonNumber(m.rmse, 6).c_str(), jsonNumber(m.psnr, 4).c_str(), jsonNumber(m.ssim, 6).c_str(),
        jsonNumber(m.overThreshold, 6).c_str(), m.pixels, m.worstX, m.worstY, jsonNumber(f.mean, 6).c_str(),
        jsonNumber(f.weightedMedian, 6).c_str(), jsonNumber(f.weightedQuartile1, 6).c_str(),
        jsonNumber(f.weightedQuartile3, 6).c_str(), jsonNumber(f.max, 6).c_str(), f.maxX, f.maxY,
        jsonNumber(r.pixelsPerDegree, 4).c_str());
}

void writeOutputs(const Args& args, const Inputs& in, const ImageF& flipMap) {
    if (args.has("diff") || args.has("strip")) {
        Image8 heat = compare::heatMap(in.expected, in.actual, args.getFloat("diff-scale", 32.0f));
        if (auto path = args.get("diff")) io::writeImage(*path, heat);
        if (auto path = args.get("strip"))
            io::writeImage(*path, compare::sideBySide(in.expected, in.actual, heat));
    }
    if (auto path = args.get("flip-map")) {
        if (std::filesystem::path(*path).extension() == ".exr")
            io::writeImage(*path, flipMap);
        else
            io::writeImage(*path, compare::flipMagma(flipMap));
    }
}
} // namespace

int runCompare(const std::vector<std::string>& argv) {
    if (wantsHelp(argv)) {
        std::fputs(kCompareHelp, stdout);
        return 0;
    }
    std::set<std::string> options{"threshold", "mask", "diff", "diff-scale", "strip", "flip-map", "flip-ppd"};
    for (const auto& info : compare::toleranceTable()) options.insert(info.name);
    Args args(argv, {"json"}, options);
    if (args.positionals().size() != 2) throw UsageError("expected two images: EXPECTED ACTUAL (see --help)");
    std::string maskKind = args.getChoice("mask", "none", {"none", "foreground", "interior"});
    double threshold = args.getFloat("threshold", 1.0f);
    compare::FlipOptions flipOptions;
    flipOptions.pixelsPerDegree = args.getFloat("flip-ppd", compare::kFlipDefaultPixelsPerDegree);
    if (!(flipOptions.pixelsPerDegree > 0.0f && flipOptions.pixelsPerDegree <= 1000.0f))
        throw UsageError("--flip-ppd must be in (0, 1000], got '" + *args.get("flip-ppd") + "'");

    try {
        const Inputs in = readPair(args.positionals()[0], args.positionals()[1]);
        const compare::Mask mask = maskOf(maskKind, in);
        const ImageF flipMap = compare::flipErrorMap(in.expected, in.actual, flipOptions);
        const Results r{compare::compareImages(in.expected, in.actual, mask, threshold),
                        compare::flipStats(flipMap, mask), flipOptions.pixelsPerDegree};
        const std::vector<std::string> failures = failedThresholds(args, r);
        writeOutputs(args, in, flipMap);
        if (args.flag("json")) {
            printJson(r, failures.empty());
        } else {
            std::printf("%s: %s; %s\n", failures.empty() ? "pass" : "FAIL",
                        compare::describe(r.pixels).c_str(), compare::describe(r.flip).c_str());
            for (const auto& f : failures)
                std::printf("  over threshold: %s\n", f.c_str());
        }
        return failures.empty() ? 0 : 1;
    } catch (const Error& e) {
        std::fprintf(stderr, "wrinkle compare: %s\n", e.what());
        return 2;
    }
}

} // namespace wrinkle::app
