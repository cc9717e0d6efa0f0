// LDR-FLIP's filters (Andersson et al. 2020, sections 3.1 and 3.3), computed in float as NVIDIA's
// reference computes them, so that the two agree to float rounding.
#include "compare/flip_filters.h"

#include "compare/flip_colour.h"

#include <algorithm>
#include <cmath>

namespace wrinkle::compare::flip {

namespace {

constexpr float kPi = 3.14159265358979f;

// The contrast sensitivity of each opponent channel as a·sqrt(π/b)·exp(−π²x²/b), x in degrees (table 1);
// blue-yellow is a sum of two.
struct CsfGaussian {
    float a, b;
};
constexpr CsfGaussian kAchromatic{1.0f, 0.0047f}, kRedGreen{1.0f, 0.0053f};
constexpr CsfGaussian kBlueYellow1{34.1f, 0.04f}, kBlueYellow2{13.5f, 0.025f};

void normalise(Taps& taps, float sum) {
    if (sum != 0.0f)
        for (float& t : taps)
            t /= sum;
}

// Scales the positive taps to sum to 1 and the negative ones to sum to -1, as a derivative filter should
// on a ramp; a filter with no taps of one sign (a kernel one tap wide) keeps zeros.
void normaliseDerivative(Taps& taps) {
    float positive = 0, negative = 0;
    for (float t : taps)
        (t > 0.0f ? positive : negative) += std::fabs(t);
    for (float& t : taps)
        t = t > 0.0f ? t / positive : (negative > 0.0f ? t / negative : 0.0f);
}

// A sum of two 2-D Gaussians is not separable, but each term is: the blue-yellow filter runs as two 1-D
// kernels whose products are the terms, sqrt(a·sqrt(π/b))·exp(−π²x²/b) each (the reference's split,
// NVlabs/flip misc/separatedConvolutions.pdf), scaled together so that the 2-D filter sums to 1.
void setSpatialKernels(Kernels& k, float ppd) {
    const float piSquared = float(kPi * kPi);
    const float widest = std::max({kAchromatic.b, kRedGreen.b, kBlueYellow1.b, kBlueYellow2.b});
    k.spatialRadius = int(std::ceil(3.0f * std::sqrt(widest / (2.0f * piSquared)) * ppd)); // 3 sigma
    const float degreesPerPixel = 1.0f / ppd;
    float sumY = 0, sumCx = 0, sumCz1 = 0, sumCz2 = 0;
    for (int i = -k.spatialRadius; i <= k.spatialRadius; ++i) {
        const float x = float(i) * degreesPerPixel, x2 = x * x;
        auto gaussian = [&](CsfGaussian g) {
            return g.a * std::sqrt(kPi / g.b) * std::exp(-piSquared * x2 / g.b);
        };
        auto factor = [&](CsfGaussian g) {
            return std::sqrt(g.a * std::sqrt(kPi / g.b)) * std::exp(-piSquared * x2 / g.b);
        };
        k.achromatic.push_back(gaussian(kAchromatic));
        k.redGreen.push_back(gaussian(kRedGreen));
        k.blueYellow1.push_back(factor(kBlueYellow1));
        k.blueYellow2.push_back(factor(kBlueYellow2));
        sumY += k.achromatic.back(), sumCx += k.redGreen.back();
        sumCz1 += k.blueYellow1.back(), sumCz2 += k.blueYellow2.back();
    }
    normalise(k.achromatic, sumY);
    normalise(k.redGreen, sumCx);
    const float blueYellowScale = 1.0f / std::sqrt(sumCz1 * sumCz1 + sumCz2 * sumCz2);
    for (float& t : k.blueYellow1)
        t *= blueYellowScale;
    for (float& t : k.blueYellow2)
        t *= blueYellowScale;
}

// Edges are found by the first derivative of a Gaussian, points by the second, both of standard deviation
// w/2 degrees; the Gaussian itself sums to 1.
void setFeatureKernels(Kernels& k, float ppd) {
    const float sigma = 0.5f * kW * ppd;
    k.featureRadius = int(std::ceil(3.0f * sigma));
    float sumG = 0;
    for (int i = -k.featureRadius; i <= k.featureRadius; ++i) {
        const float x = float(i), g = std::exp(-(x * x) / (2.0f * sigma * sigma));
        k.gauss.push_back(g);
        k.edge.push_back(-x * g);
        k.point.push_back((x * x / (sigma * sigma) - 1.0f) * g);
        sumG += g;
    }
    normalise(k.gauss, sumG);
    normaliseDerivative(k.edge);
    normaliseDerivative(k.point);
}

} // namespace

Kernels makeKernels(float pixelsPerDegree) {
    Kernels k;
    setSpatialKernels(k, pixelsPerDegree);
    setFeatureKernels(k, pixelsPerDegree);
    return k;
}

float largestColourDifference() {
    const Colour green = huntAdjust(xyzToLab(linearRgbToXyz(Colour{0, 1, 0})));
    const Colour blue = huntAdjust(xyzToLab(linearRgbToXyz(Colour{0, 0, 1})));
    return std::pow(hyab(green, blue), kQc);
}

} // namespace wrinkle::compare::flip
