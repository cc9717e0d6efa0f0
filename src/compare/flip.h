// NVIDIA's LDR-FLIP (Andersson, Nilsson, Akenine-Möller, Oskarsson, Åström, Fairchild, "FLIP: A Difference
// Evaluator for Alternating Images", HPG 2020): how different two sRGB images look to a viewer who flips
// between them, per pixel in [0, 1], from a colour term (contrast-sensitivity filters in YCxCz, then a
// Hunt-adjusted HyAB distance in CIELab) raised to a power that edge and point differences lower.
// Checked against NVIDIA's own implementation: tests/compare/flip_reference/README.md.
#pragma once

#include "compare/metrics.h"
#include "core/image.h"

#include <string>
#include <vector>

namespace wrinkle::compare {

// Pixels per degree of visual angle for a viewer `distanceMetres` from a display `displayWidthMetres` wide
// with `displayPixels` pixels across (the reference's formula, in float as it computes it).
constexpr float flipPixelsPerDegree(float distanceMetres, float displayPixels, float displayWidthMetres) {
    return distanceMetres * (displayPixels / displayWidthMetres) * (3.14159265358979f / 180.0f);
}
// The paper's observer: 0.7 m from a 0.7 m wide display 3840 pixels across, 67.02 pixels per degree.
inline constexpr float kFlipDefaultPixelsPerDegree = flipPixelsPerDegree(0.7f, 3840.0f, 0.7f);

struct FlipOptions {
    float pixelsPerDegree = kFlipDefaultPixelsPerDegree; // sets the filters' widths in pixels
    int threads = 0;                                     // 0: one per core
    // false: 4 SIMD lanes even where the CPU has AVX2's 8 (the same operations in the same order: the
    // same bits; for the test that says so).
    bool widestSimd = true;
};

// The FLIP error of `test` against `reference`, both 8-bit sRGB of one size (first three channels; alpha is
// ignored, as the reference tool ignores it): one float channel in [0, 1]. Throws wrinkle::Error when the
// sizes differ, an image has fewer than three channels, or pixelsPerDegree is not a positive finite number.
ImageF flipErrorMap(const Image8& reference, const Image8& test, const FlipOptions& options = {});

// An error map pooled as the reference tool pools it (its "-txt" report).
struct FlipStats {
    // Summed in double. The reference tool sums in float, which drifts on large maps: for one 1024² pair
    // its mean was 0.062004 where its own map's is 0.062042 (ours: 0.062042); on 256² and less, 3e-6.
    double mean = 0.0;
    // Error-weighted percentiles: the error value at which the running sum of the sorted errors first
    // exceeds that share of their total, so a few large errors count for more than many tiny ones.
    double weightedMedian = 0.0;
    double weightedQuartile1 = 0.0;
    double weightedQuartile3 = 0.0;
    double min = 0.0, max = 0.0;
    int maxX = -1, maxY = -1; // where max was found (first in row order)
    long long pixels = 0;     // pixels pooled
};

// Pools the pixels `mask` keeps (empty: all). Throws wrinkle::Error when the mask's size does not match.
FlipStats flipStats(const ImageF& errorMap, const Mask& mask = {});

// One line: "flip 0.0123 (weighted median 0.0456, quartiles 0.0100-0.0800, max 0.3012 at 41,7)".
std::string describe(const FlipStats& stats);

// The reference tool's weighted percentile of `values` (any order) for `share` in [0, 1]; 0 when empty
// or when every value is 0.
double flipWeightedPercentile(std::vector<float> values, double share);

// The error map coloured with matplotlib's magma map, 8-bit RGB, the picture the reference tool writes:
// entry round(255 * error) of the 256-entry table.
Image8 flipMagma(const ImageF& errorMap);

} // namespace wrinkle::compare
