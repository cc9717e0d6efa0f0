#include "compare/diff_images.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/error.h"

namespace wrinkle::compare {

namespace {
// A perceptually ordered ramp: 0 -> dark blue -> magenta -> red -> yellow.
void ramp(double t, std::uint8_t* out) {
    static const double stops[5][3] = {{0.05, 0.05, 0.35}, {0.35, 0.1, 0.75}, {0.85, 0.1, 0.45},
                                       {1.0, 0.35, 0.05}, {1.0, 0.95, 0.2}};
    t = std::clamp(t, 0.0, 1.0) * 4.0;
    int i = std::min(3, int(t));
    double f = t - i;
    for (int c = 0; c < 3; ++c) out[c] = std::uint8_t(std::lround(255.0 * (stops[i][c] * (1 - f) + stops[i + 1][c] * f)));
}

void paste(Image8& dst, const Image8& src, int x0) {
    for (int y = 0; y < src.height; ++y)
        for (int x = 0; x < src.width; ++x)
            for (int c = 0; c < 4; ++c) dst.at(x0 + x, y, c) = src.channels == 4 || c < src.channels ? src.at(x, y, std::min(c, src.channels - 1)) : 255;
}
} // namespace

Image8 heatMap(const Image8& expected, const Image8& actual, double fullScale) {
    if (expected.width != actual.width || expected.height != actual.height)
        throw Error("heat map: images differ in size");
    Image8 out(expected.width, expected.height, 4, 255);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            int worst = 0;
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(int(expected.at(x, y, c)) - int(actual.at(x, y, c))));
            if (worst == 0) {
                out.at(x, y, 0) = out.at(x, y, 1) = out.at(x, y, 2) = 0;
            } else {
                ramp(double(worst) / fullScale, &out.at(x, y, 0));
            }
        }
    return out;
}

Image8 sideBySide(const Image8& expected, const Image8& actual, const Image8& diff) {
    const int gap = 4;
    int w = expected.width, h = expected.height;
    Image8 out(3 * w + 2 * gap, h, 4, 0);
    for (std::size_t i = 3; i < out.pixels.size(); i += 4) out.pixels[i] = 255;
    paste(out, expected, 0);
    paste(out, actual, w + gap);
    paste(out, diff, 2 * (w + gap));
    return out;
}

} // namespace wrinkle::compare
