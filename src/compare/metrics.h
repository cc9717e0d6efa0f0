// Image metrics between two images of one size: the numbers every image test and `wrinkle compare` use.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/image.h"

namespace wrinkle::compare {

// Pixels to compare: true = counted. Empty = every pixel.
using Mask = std::vector<bool>;

struct Metrics {
    double maxAbs = 0.0;       // largest channel difference, in 8-bit steps (0..255)
    double meanAbs = 0.0;      // mean channel difference over the compared pixels, in 8-bit steps
    double rmse = 0.0;         // root mean square, in 8-bit steps
    double psnr = 0.0;         // dB against 255; +inf for identical images
    double overThreshold = 0.0; // share of compared pixels whose largest channel difference exceeds `threshold`
    double ssim = 1.0;         // mean SSIM of the luma (8x8 windows), 1 = identical structure
    long long pixels = 0;      // pixels compared
    int worstX = -1, worstY = -1; // where maxAbs was found
};

// Compares the first three channels (RGB) of two RGBA/RGB 8-bit images. Throws wrinkle::Error naming both
// sizes when they differ. `threshold` is in 8-bit steps.
Metrics compareImages(const Image8& expected, const Image8& actual, const Mask& mask = {}, double threshold = 1.0);

// The pixels that differ from the background colour of `image` (its corner pixel) by more than `tolerance`
// in any channel: the silhouette of what was drawn.
Mask foregroundMask(const Image8& image, int tolerance = 2);
// Pixels at least `border` pixels away from any background pixel in both images (silhouette edges dropped).
Mask interiorMask(const Image8& a, const Image8& b, int border = 1);
long long count(const Mask& mask);

std::string describe(const Metrics& metrics); // one line: "mean 0.41 max 7 rmse 0.9 psnr 49.0 dB ..."

} // namespace wrinkle::compare
