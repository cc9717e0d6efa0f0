// A FLIP error map pooled into numbers and painted as a picture, as NVIDIA's FLIP tool does (its "-txt"
// report and its magma PNG; Andersson et al., "Visualizing and Communicating Errors in Rendered Images",
// Ray Tracing Gems II, 2021).
#include "compare/flip.h"
#include "compare/magma.h"
#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace wrinkle::compare {

namespace {
// The first value of `sorted` (ascending) at which the running sum passes `share` of `total`.
double weightedPercentileOfSorted(const std::vector<float>& sorted, double total, double share) {
    double running = 0.0;
    for (float v : sorted) {
        running += v;
        if (running > share * total) return v;
    }
    return 0.0;
}
} // namespace

double flipWeightedPercentile(std::vector<float> values, double share) {
    std::sort(values.begin(), values.end());
    double total = 0.0;
    for (float v : values)
        total += v;
    return weightedPercentileOfSorted(values, total, share);
}

FlipStats flipStats(const ImageF& errorMap, const Mask& mask) {
    const std::size_t count = std::size_t(errorMap.width) * std::size_t(errorMap.height);
    if (errorMap.channels != 1 || errorMap.pixels.size() != count)
        throw Error("FLIP: an error map has one channel");
    if (!mask.empty() && mask.size() != count) throw Error("FLIP: mask size does not match the error map");
    FlipStats stats;
    std::vector<float> pooled;
    pooled.reserve(count);
    double sum = 0.0;
    for (int y = 0; y < errorMap.height; ++y)
        for (int x = 0; x < errorMap.width; ++x) {
            const std::size_t i = std::size_t(y) * errorMap.width + x;
            if (!mask.empty() && !mask[i]) continue;
            const float v = errorMap.pixels[i];
            if (pooled.empty() || v > stats.max) stats.max = v, stats.maxX = x, stats.maxY = y;
            if (pooled.empty() || v < stats.min) stats.min = v;
            sum += v;
            pooled.push_back(v);
        }
    stats.pixels = (long long)pooled.size();
    if (pooled.empty()) return stats;
    stats.mean = sum / double(pooled.size());
    std::sort(pooled.begin(), pooled.end());
    stats.weightedQuartile1 = weightedPercentileOfSorted(pooled, sum, 0.25);
    stats.weightedMedian = weightedPercentileOfSorted(pooled, sum, 0.5);
    stats.weightedQuartile3 = weightedPercentileOfSorted(pooled, sum, 0.75);
    return stats;
}

std::string describe(const FlipStats& s) {
    char line[160];
    std::snprintf(line, sizeof line,
                  "flip %.4f (weighted median %.4f, quartiles %.4f-%.4f, max %.4f at %d,%d)", s.mean,
                  s.weightedMedian, s.weightedQuartile1, s.weightedQuartile3, s.max, s.maxX, s.maxY);
    return line;
}

Image8 flipMagma(const ImageF& errorMap) {
    if (errorMap.channels != 1) throw Error("FLIP: an error map has one channel");
    Image8 out(errorMap.width, errorMap.height, 3);
    for (std::size_t i = 0; i < errorMap.pixels.size(); ++i) {
        // The reference's index, int(e * 255 + 0.5), kept inside the table (and NaN at its bottom).
        const float e = errorMap.pixels[i];
        const int entry = e >= 0.0f ? std::min(255, int(e * 255.0f + 0.5f)) : 0;
        std::copy_n(kMagma[entry], 3, &out.pixels[3 * i]);
    }
    return out;
}

} // namespace wrinkle::compare
