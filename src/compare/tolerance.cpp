#include "compare/tolerance.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace wrinkle::compare {

const std::vector<ToleranceInfo>& toleranceTable() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    static const std::vector<ToleranceInfo> table = {
        {"max-mean", true, 0.0, 255.0, "mean absolute difference (8-bit steps)"},
        {"max-abs", true, 0.0, 255.0, "largest channel difference of any pixel"},
        {"max-rmse", true, 0.0, 255.0, "root mean square difference"},
        {"min-psnr", false, 0.0, inf, "peak signal-to-noise ratio against 255 (dB)"},
        {"min-ssim", false, -1.0, 1.0, "mean SSIM of the luma (8x8 windows)"},
        {"max-over", true, 0.0, 1.0, "share of pixels differing by more than `threshold` steps"},
        {"max-flip", true, 0.0, 1.0, "mean FLIP error (NVIDIA's LDR-FLIP)"},
    };
    return table;
}

const ToleranceInfo* findTolerance(const std::string& name) {
    for (const auto& info : toleranceTable())
        if (name == info.name) return &info;
    return nullptr;
}

namespace {
std::size_t indexOf(const std::string& name) {
    const auto& table = toleranceTable();
    for (std::size_t i = 0; i < table.size(); ++i)
        if (name == table[i].name) return i;
    throw std::out_of_range("unknown tolerance '" + name + "'");
}

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", v);
    return text;
}
} // namespace

bool Tolerances::any() const {
    for (const auto& l : limits)
        if (l) return true;
    return false;
}

std::optional<double>& Tolerances::operator[](const std::string& name) { return limits[indexOf(name)]; }
std::optional<double> Tolerances::limit(const std::string& name) const { return limits[indexOf(name)]; }

Tolerances Tolerances::over(const Tolerances& base) const {
    Tolerances merged = base;
    for (std::size_t i = 0; i < std::size(limits); ++i)
        if (limits[i]) merged.limits[i] = limits[i];
    merged.threshold = threshold;
    return merged;
}

double metricValue(const std::string& name, const Metrics& m, const FlipStats& flip) {
    switch (indexOf(name)) {
    case 0: return m.meanAbs;
    case 1: return m.maxAbs;
    case 2: return m.rmse;
    case 3: return m.psnr;
    case 4: return m.ssim;
    case 5: return m.overThreshold;
    default: return flip.mean;
    }
}

Verdict judge(const Tolerances& tolerances, const Metrics& pixels, const FlipStats& flip) {
    Verdict verdict;
    verdict.worstRatio = -1.0;
    const auto& table = toleranceTable();
    for (std::size_t i = 0; i < table.size(); ++i) {
        if (!tolerances.limits[i]) continue;
        const ToleranceInfo& info = table[i];
        double value = metricValue(info.name, pixels, flip), limit = *tolerances.limits[i];
        bool broken = info.isMaximum ? value > limit : value < limit;
        // How close to breaking: 1 at the limit. A zero limit met exactly is 0; broken, it is infinite.
        double ratio = info.isMaximum ? (limit > 0 ? value / limit : (value > 0 ? HUGE_VAL : 0.0))
                                      : (value > 0 ? limit / value : HUGE_VAL);
        if (std::isnan(ratio)) ratio = 0.0;
        std::string line = std::string(info.name) + " " + number(value) + (broken ? (info.isMaximum ? " > " : " < ")
                                                                                  : (info.isMaximum ? " <= " : " >= ")) +
                           number(limit);
        if (broken) verdict.violations.push_back(line);
        if (ratio > verdict.worstRatio) verdict.worstRatio = ratio, verdict.worst = line;
    }
    if (verdict.worstRatio < 0.0) verdict.worstRatio = 0.0;
    return verdict;
}

} // namespace wrinkle::compare
