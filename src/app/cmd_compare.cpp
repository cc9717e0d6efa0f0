// `wrinkle compare EXPECTED ACTUAL`: the metrics, pass/fail against thresholds, and pictures of the difference.
#include <cmath>
#include <cstdio>

#include "app/args.h"
#include "app/commands.h"
#include "compare/diff_images.h"
#include "compare/metrics.h"
#include "core/error.h"
#include "io/image_io.h"

namespace wrinkle::app {

namespace {
constexpr const char* kCompareHelp = R"(usage: wrinkle compare EXPECTED ACTUAL [thresholds] [--diff FILE] [--strip FILE] [--json]

Compares two images of one size (RGB channels, in 8-bit steps). Exit 0: within every threshold given;
1: over a threshold; 2: an error (unreadable file, different sizes, bad flag).

thresholds (each optional; default: --max-mean 1):
  --max-mean X        mean absolute difference
  --max-abs X         largest channel difference of any pixel
  --max-rmse X        root mean square difference
  --min-psnr DB       peak signal-to-noise ratio against 255
  --min-ssim S        mean SSIM of the luma (8x8 windows), in [0, 1]
  --max-over S        share in [0, 1] of pixels differing by more than --threshold (default 1)
  --mask KIND         none (default), foreground (what either image drew over its corner colour),
                      interior (foreground less a 1-pixel silhouette edge)
outputs:
  --diff FILE         heat map of the difference (black = equal; yellow = --diff-scale steps or more)
  --diff-scale X      steps at full heat (default 32)
  --strip FILE        expected | actual | diff side by side
  --json              print the metrics as one JSON object instead of a line
)";

double jsonNumber(double v) { return std::isfinite(v) ? v : 1e300; }
} // namespace

int runCompare(const std::vector<std::string>& argv) {
    for (const auto& a : argv)
        if (a == "--help" || a == "-h") {
            std::fputs(kCompareHelp, stdout);
            return 0;
        }
    Args args(argv, {"json"},
              {"max-mean", "max-abs", "max-rmse", "min-psnr", "min-ssim", "max-over", "threshold", "mask", "diff",
               "diff-scale", "strip"});
    if (args.positionals().size() != 2) throw UsageError("expected two images: EXPECTED ACTUAL (see --help)");
    const std::string& expectedPath = args.positionals()[0];
    const std::string& actualPath = args.positionals()[1];
    std::string maskKind = args.getChoice("mask", "none", {"none", "foreground", "interior"});
    double threshold = args.getFloat("threshold", 1.0f);

    Image8 expected, actual;
    try {
        expected = io::readImage8(expectedPath);
        actual = io::readImage8(actualPath);
    } catch (const Error& e) {
        std::fprintf(stderr, "wrinkle compare: %s\n", e.what());
        return 2;
    }
    if (expected.width != actual.width || expected.height != actual.height) {
        std::fprintf(stderr, "wrinkle compare: %s is %dx%d but %s is %dx%d\n", expectedPath.c_str(), expected.width,
                     expected.height, actualPath.c_str(), actual.width, actual.height);
        return 2;
    }
    if (expected.channels < 3 || actual.channels < 3) {
        std::fprintf(stderr, "wrinkle compare: both images need RGB channels\n");
        return 2;
    }
    compare::Mask mask;
    if (maskKind == "foreground") {
        auto a = compare::foregroundMask(expected), b = compare::foregroundMask(actual);
        for (std::size_t i = 0; i < a.size(); ++i) a[i] = a[i] || b[i];
        mask = a;
    } else if (maskKind == "interior") {
        mask = compare::interiorMask(expected, actual, 1);
    }
    compare::Metrics m = compare::compareImages(expected, actual, mask, threshold);

    std::vector<std::string> failures;
    auto over = [&](const char* name, double value, bool isMax) {
        if (auto limit = args.get(name)) {
            double l = args.getFloat(name, 0.0f);
            if (isMax ? value > l : value < l)
                failures.push_back(std::string(name) + " " + std::to_string(value) + " vs " + *limit);
        }
    };
    if (!args.has("max-mean") && !args.has("max-abs") && !args.has("max-rmse") && !args.has("min-psnr") &&
        !args.has("min-ssim") && !args.has("max-over") && m.meanAbs > 1.0)
        failures.push_back("max-mean " + std::to_string(m.meanAbs) + " vs 1 (default)");
    over("max-mean", m.meanAbs, true);
    over("max-abs", m.maxAbs, true);
    over("max-rmse", m.rmse, true);
    over("min-psnr", m.psnr, false);
    over("min-ssim", m.ssim, false);
    over("max-over", m.overThreshold, true);

    if (args.has("diff") || args.has("strip")) {
        Image8 heat = compare::heatMap(expected, actual, args.getFloat("diff-scale", 32.0f));
        if (auto path = args.get("diff")) io::writeImage(*path, heat);
        if (auto path = args.get("strip")) io::writeImage(*path, compare::sideBySide(expected, actual, heat));
    }
    if (args.flag("json")) {
        std::printf("{\"pass\": %s, \"mean_abs\": %.6f, \"max_abs\": %.0f, \"rmse\": %.6f, \"psnr\": %.4f, "
                    "\"ssim\": %.6f, \"over_threshold\": %.6f, \"pixels\": %lld, \"worst\": [%d, %d]}\n",
                    failures.empty() ? "true" : "false", m.meanAbs, m.maxAbs, m.rmse, jsonNumber(m.psnr), m.ssim,
                    m.overThreshold, m.pixels, m.worstX, m.worstY);
    } else {
        std::printf("%s: %s\n", failures.empty() ? "pass" : "FAIL", compare::describe(m).c_str());
        for (const auto& f : failures) std::printf("  over threshold: %s\n", f.c_str());
    }
    return failures.empty() ? 0 : 1;
}

} // namespace wrinkle::app
