#include "compare/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"

namespace wrinkle::compare {

namespace {
double luma(const Image8& image, int x, int y) {
    return 0.2126 * image.at(x, y, 0) + 0.7152 * image.at(x, y, 1) + 0.0722 * image.at(x, y, 2);
}

// Mean SSIM (Wang et al. 2004) of the luma over 8x8 windows with stride 4: structure, not just error size.
// Windows with no compared pixel are skipped.
double meanSsim(const Image8& a, const Image8& b, const Mask& mask) {
    const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
    double total = 0.0;
    int windows = 0;
    for (int y0 = 0; y0 + 8 <= a.height; y0 += 4) {
        for (int x0 = 0; x0 + 8 <= a.width; x0 += 4) {
            double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
            int n = 0;
            for (int y = y0; y < y0 + 8; ++y)
                for (int x = x0; x < x0 + 8; ++x) {
                    if (!mask.empty() && !mask[std::size_t(y) * a.width + x]) continue;
                    double la = luma(a, x, y), lb = luma(b, x, y);
                    sa += la, sb += lb, saa += la * la, sbb += lb * lb, sab += la * lb;
                    ++n;
                }
            if (n < 16) continue;
            double ma = sa / n, mb = sb / n;
            double va = saa / n - ma * ma, vb = sbb / n - mb * mb, cov = sab / n - ma * mb;
            total += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
            ++windows;
        }
    }
    return windows == 0 ? 1.0 : total / windows;
}
} // namespace

Metrics compareImages(const Image8& expected, const Image8& actual, const Mask& mask, double threshold) {
    if (expected.width != actual.width || expected.height != actual.height)
        throw Error("images differ in size: expected " + std::to_string(expected.width) + "x" +
                    std::to_string(expected.height) + ", actual " + std::to_string(actual.width) + "x" +
                    std::to_string(actual.height));
    if (expected.channels < 3 || actual.channels < 3) throw Error("images need at least 3 channels (RGB)");
    if (!mask.empty() && mask.size() != std::size_t(expected.width) * expected.height)
        throw Error("mask size does not match the images");
    Metrics m;
    double sum = 0.0, sumSq = 0.0;
    long long over = 0;
    for (int y = 0; y < expected.height; ++y) {
        for (int x = 0; x < expected.width; ++x) {
            if (!mask.empty() && !mask[std::size_t(y) * expected.width + x]) continue;
            int worst = 0;
            for (int c = 0; c < 3; ++c) {
                int d = std::abs(int(expected.at(x, y, c)) - int(actual.at(x, y, c)));
                sum += d;
                sumSq += double(d) * d;
                worst = std::max(worst, d);
            }
            if (worst > m.maxAbs) {
                m.maxAbs = worst;
                m.worstX = x, m.worstY = y;
            }
            if (worst > threshold) ++over;
            ++m.pixels;
        }
    }
    if (m.pixels > 0) {
        double samples = double(m.pixels) * 3.0;
        m.meanAbs = sum / samples;
        m.rmse = std::sqrt(sumSq / samples);
        m.overThreshold = double(over) / double(m.pixels);
    }
    m.psnr = m.rmse == 0.0 ? std::numeric_limits<double>::infinity() : 20.0 * std::log10(255.0 / m.rmse);
    m.ssim = meanSsim(expected, actual, mask);
    return m;
}

Mask foregroundMask(const Image8& image, int tolerance) {
    Mask mask(std::size_t(image.width) * image.height, false);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            bool differs = false;
            for (int c = 0; c < 3; ++c)
                differs |= std::abs(int(image.at(x, y, c)) - int(image.at(0, 0, c))) > tolerance;
            mask[std::size_t(y) * image.width + x] = differs;
        }
    return mask;
}

Mask interiorMask(const Image8& a, const Image8& b, int border) {
    Mask fa = foregroundMask(a), fb = foregroundMask(b);
    Mask out(fa.size(), false);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            bool inside = true;
            for (int dy = -border; dy <= border && inside; ++dy)
                for (int dx = -border; dx <= border && inside; ++dx) {
                    int sx = x + dx, sy = y + dy;
                    if (sx < 0 || sy < 0 || sx >= a.width || sy >= a.height) {
                        inside = false;
                    } else {
                        std::size_t i = std::size_t(sy) * a.width + sx;
                        inside = fa[i] && fb[i];
                    }
                }
            out[std::size_t(y) * a.width + x] = inside;
        }
    return out;
}

long long count(const Mask& mask) { return std::count(mask.begin(), mask.end(), true); }

std::string describe(const Metrics& m) {
    char line[256];
    std::snprintf(line, sizeof line, "mean %.3f max %.0f (at %d,%d) rmse %.3f psnr %.2f dB ssim %.4f over %.4f%% of %lld px",
                  m.meanAbs, m.maxAbs, m.worstX, m.worstY, m.rmse, m.psnr, m.ssim, 100.0 * m.overThreshold,
                  m.pixels);
    return line;
}

} // namespace wrinkle::compare
