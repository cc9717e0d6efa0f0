// LDR-FLIP's pipeline (Andersson et al. 2020, figure 2): both images to YCxCz, contrast-sensitivity filters,
// colour difference; luminance edge and point detectors, feature difference; error = colour^(1 - feature).
// Every filter is separable, so each thread sweeps its band of rows once: a source row is filtered along x
// into a ring of the last 2R + 1 such rows, and each output row sums that ring along y.
#include "compare/flip.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <thread>

#include "compare/flip_colour.h"
#include "core/error.h"

namespace wrinkle::compare {

namespace {

using flip::Colour;

constexpr float kPi = 3.14159265358979f;
// The paper's constants (section 3): colour exponent qc, the colour remap's knee pc (a share of the largest
// difference) and value there pt; the feature detectors' width w in degrees, and feature exponent qf.
constexpr float kQc = 0.7f, kPc = 0.4f, kPt = 0.95f, kW = 0.082f, kQf = 0.5f;

// The contrast sensitivity of each opponent channel as a·sqrt(π/b)·exp(−π²x²/b), x in degrees (table 1);
// blue-yellow is a sum of two.
struct CsfGaussian {
    float a, b;
};
constexpr CsfGaussian kAchromatic{1.0f, 0.0047f}, kRedGreen{1.0f, 0.0053f};
constexpr CsfGaussian kBlueYellow1{34.1f, 0.04f}, kBlueYellow2{13.5f, 0.025f};

using Taps = std::vector<float>; // 2 * radius + 1 weights, centre in the middle

struct Kernels {
    int spatialRadius = 0, featureRadius = 0;
    Taps achromatic, redGreen, blueYellow1, blueYellow2;
    Taps gauss, edge, point; // a Gaussian and its first and second derivatives
};

void normalise(Taps& taps, float sum) {
    if (sum != 0.0f)
        for (float& t : taps) t /= sum;
}

// A sum of two 2-D Gaussians is not separable, but each term is: the blue-yellow filter runs as two 1-D
// kernels whose products are the terms, sqrt(a·sqrt(π/b))·exp(−π²x²/b) each (the reference's split,
// NVlabs/flip misc/separatedConvolutions.pdf), scaled together so that the 2-D filter sums to 1.
void setSpatialKernels(Kernels& k, float ppd) {
    const float piSquared = float(kPi * kPi);
    const float widest = std::max({kAchromatic.b, kRedGreen.b, kBlueYellow1.b, kBlueYellow2.b});
    k.spatialRadius = int(std::ceil(3.0f * std::sqrt(widest / (2.0f * piSquared)) * ppd)); // 3 sigma
    const int width = 2 * k.spatialRadius + 1;
    auto gaussian = [&](float x2, CsfGaussian g) { return g.a * std::sqrt(kPi / g.b) * std::exp(-piSquared * x2 / g.b); };
    auto factor = [&](float x2, CsfGaussian g) {
        return std::sqrt(g.a * std::sqrt(kPi / g.b)) * std::exp(-piSquared * x2 / g.b);
    };
    const float degreesPerPixel = 1.0f / ppd;
    float sumY = 0, sumCx = 0, sumCz1 = 0, sumCz2 = 0;
    for (int i = 0; i < width; ++i) {
        const float x = float(i - k.spatialRadius) * degreesPerPixel, x2 = x * x;
        k.achromatic.push_back(gaussian(x2, kAchromatic));
        k.redGreen.push_back(gaussian(x2, kRedGreen));
        k.blueYellow1.push_back(factor(x2, kBlueYellow1));
        k.blueYellow2.push_back(factor(x2, kBlueYellow2));
        sumY += k.achromatic.back(), sumCx += k.redGreen.back();
        sumCz1 += k.blueYellow1.back(), sumCz2 += k.blueYellow2.back();
    }
    normalise(k.achromatic, sumY);
    normalise(k.redGreen, sumCx);
    const float blueYellowScale = 1.0f / std::sqrt(sumCz1 * sumCz1 + sumCz2 * sumCz2);
    for (int i = 0; i < width; ++i) k.blueYellow1[i] *= blueYellowScale, k.blueYellow2[i] *= blueYellowScale;
}

// Edges are found by the first derivative of a Gaussian, points by the second, both at the width w in
// degrees. The Gaussian sums to 1; each derivative's positive taps sum to 1 and its negative taps to -1.
void setFeatureKernels(Kernels& k, float ppd) {
    const float sigma = 0.5f * kW * ppd;
    k.featureRadius = int(std::ceil(3.0f * sigma));
    float sumG = 0, edgePositive = 0, edgeNegative = 0, pointPositive = 0, pointNegative = 0;
    for (int i = -k.featureRadius; i <= k.featureRadius; ++i) {
        const float x = float(i), g = std::exp(-(x * x) / (2.0f * sigma * sigma));
        const float edge = -x * g, point = (x * x / (sigma * sigma) - 1.0f) * g;
        k.gauss.push_back(g);
        k.edge.push_back(edge);
        k.point.push_back(point);
        sumG += g;
        (edge > 0.0f ? edgePositive : edgeNegative) += std::fabs(edge);
        (point > 0.0f ? pointPositive : pointNegative) += std::fabs(point);
    }
    normalise(k.gauss, sumG);
    for (float& t : k.edge) t = t > 0.0f ? (edgePositive > 0 ? t / edgePositive : 0) : (edgeNegative > 0 ? t / edgeNegative : 0);
    for (float& t : k.point) t = t > 0.0f ? (pointPositive > 0 ? t / pointPositive : 0) : (pointNegative > 0 ? t / pointNegative : 0);
}

// The colour difference's scale: the largest HyAB distance in the sRGB gamut, between green and blue.
float largestColourDifference() {
    const Colour green = flip::huntAdjust(flip::xyzToLab(flip::linearRgbToXyz({0, 1, 0})));
    const Colour blue = flip::huntAdjust(flip::xyzToLab(flip::linearRgbToXyz({0, 0, 1})));
    return std::pow(flip::hyab(green, blue), kQc);
}

// Section 3.2's remap: [0, pc·cmax) onto [0, pt), the rest onto [pt, 1], so that small differences
// spread over most of the range.
float remapColourDifference(float distance, float cmax) {
    const float knee = kPc * cmax;
    const float d = std::pow(distance, kQc);
    return d < knee ? d * (kPt / knee) : kPt + ((d - knee) / (cmax - knee)) * (1.0f - kPt);
}

constexpr int kColourPlanes = 4;  // along x: Y, Cx, and Cz under each blue-yellow kernel
constexpr int kFeaturePlanes = 3; // along x: normalised luminance under the Gaussian, edge and point kernels
constexpr int kInputPlanes = 4;   // one converted row: Y, Cx, Cz, normalised luminance

// The last `slots` source rows of `planes` planes each, addressed by source row number.
class RowRing {
  public:
    RowRing(int slots, int planes, int width)
        : slots_(slots), planes_(planes), width_(width), data_(std::size_t(slots) * planes * width) {}
    float* row(int sourceRow, int plane) {
        return &data_[(std::size_t(sourceRow % slots_) * planes_ + plane) * std::size_t(width_)];
    }

  private:
    int slots_, planes_, width_;
    std::vector<float> data_;
};

// What one thread needs, allocated on the calling thread so that a worker cannot throw.
struct BandScratch {
    BandScratch(int width, int ringRadius)
        : padded(std::size_t(kInputPlanes) * (width + 2 * ringRadius)), sums(std::size_t(16) * width),
          colour{RowRing(2 * ringRadius + 1, kColourPlanes, width), RowRing(2 * ringRadius + 1, kColourPlanes, width)},
          feature{RowRing(2 * ringRadius + 1, kFeaturePlanes, width),
                  RowRing(2 * ringRadius + 1, kFeaturePlanes, width)} {}
    std::vector<float> padded;    // one converted row, `ringRadius` edge pixels repeated on each side
    std::vector<float> sums;      // the vertical sums of one output row: 8 colour planes, 8 feature planes
    RowRing colour[2], feature[2]; // rows filtered along x, [0] of the reference, [1] of the test
};

class FlipSweep {
  public:
    FlipSweep(const Image8& reference, const Image8& test, const FlipOptions& options, ImageF& out)
        : out_(out), w_(out.width) {
        setSpatialKernels(k_, options.pixelsPerDegree);
        setFeatureKernels(k_, options.pixelsPerDegree);
        ringRadius_ = std::max(k_.spatialRadius, k_.featureRadius);
        for (int v = 0; v < 256; ++v) linear_[v] = flip::srgbToLinear(float(v) / 255.0f);
        cmax_ = largestColourDifference();
        images_[0] = &reference, images_[1] = &test;
    }
    int ringRadius() const { return ringRadius_; }

    // Output rows [y0, y1).
    void band(int y0, int y1, BandScratch& scratch) const {
        int next = std::max(0, y0 - ringRadius_); // the next source row to filter along x
        for (int y = y0; y < y1; ++y) {
            for (; next <= std::min(out_.height - 1, y + ringRadius_); ++next)
                for (int i = 0; i < 2; ++i)
                    filterAlongX(*images_[i], next, scratch.padded.data(), scratch.colour[i], scratch.feature[i]);
            float* sums = scratch.sums.data();
            for (int i = 0; i < 2; ++i) {
                sumColourAlongY(scratch.colour[i], y, sums + std::size_t(i) * kColourPlanes * w_);
                sumFeaturesAlongY(scratch.feature[i], y, sums + std::size_t(8 + i * 4) * w_);
            }
            combine(sums, &out_.at(0, y));
        }
    }

  private:
    void filterAlongX(const Image8& image, int sourceRow, float* padded, RowRing& colour, RowRing& feature) const {
        const int paddedWidth = w_ + 2 * ringRadius_;
        float* plane[kInputPlanes];
        for (int p = 0; p < kInputPlanes; ++p) plane[p] = padded + std::size_t(p) * paddedWidth;
        for (int xp = 0; xp < paddedWidth; ++xp) {
            const int x = std::clamp(xp - ringRadius_, 0, w_ - 1);
            const Colour c = flip::xyzToYCxCz(flip::linearRgbToXyz(
                {linear_[image.at(x, sourceRow, 0)], linear_[image.at(x, sourceRow, 1)], linear_[image.at(x, sourceRow, 2)]}));
            plane[0][xp] = c.x, plane[1][xp] = c.y, plane[2][xp] = c.z;
            plane[3][xp] = c.x * (1.0f / 116.0f) + 16.0f / 116.0f; // luminance in [0, 1]
        }
        convolve(plane[0], k_.achromatic, k_.spatialRadius, colour.row(sourceRow, 0));
        convolve(plane[1], k_.redGreen, k_.spatialRadius, colour.row(sourceRow, 1));
        convolve(plane[2], k_.blueYellow1, k_.spatialRadius, colour.row(sourceRow, 2));
        convolve(plane[2], k_.blueYellow2, k_.spatialRadius, colour.row(sourceRow, 3));
        convolve(plane[3], k_.gauss, k_.featureRadius, feature.row(sourceRow, 0));
        convolve(plane[3], k_.edge, k_.featureRadius, feature.row(sourceRow, 1));
        convolve(plane[3], k_.point, k_.featureRadius, feature.row(sourceRow, 2));
    }

    // out[x] = sum of taps[i] * padded[x + i - radius] over the row (taps in order, as the reference adds).
    void convolve(const float* padded, const Taps& taps, int radius, float* out) const {
        const float* start = padded + (ringRadius_ - radius);
        std::fill(out, out + w_, 0.0f);
        for (int i = 0; i <= 2 * radius; ++i) {
            const float t = taps[std::size_t(i)];
            const float* in = start + i;
            for (int x = 0; x < w_; ++x) out[x] += t * in[x];
        }
    }

    // out = sum of taps[i] * ring row (y + i - radius), rows clamped to the image: edges repeat.
    void sumAlongY(RowRing& ring, int plane, const Taps& taps, int radius, int y, float* out) const {
        std::fill(out, out + w_, 0.0f);
        for (int i = 0; i <= 2 * radius; ++i) {
            const float t = taps[std::size_t(i)];
            const float* in = ring.row(std::clamp(y + i - radius, 0, out_.height - 1), plane);
            for (int x = 0; x < w_; ++x) out[x] += t * in[x];
        }
    }

    void sumColourAlongY(RowRing& ring, int y, float* out) const {
        const int r = k_.spatialRadius;
        sumAlongY(ring, 0, k_.achromatic, r, y, out);
        sumAlongY(ring, 1, k_.redGreen, r, y, out + w_);
        sumAlongY(ring, 2, k_.blueYellow1, r, y, out + 2 * w_);
        sumAlongY(ring, 3, k_.blueYellow2, r, y, out + 3 * w_);
    }

    // dx, ddx: the x-derivative rows under the y-Gaussian; dy, ddy: the x-Gaussian row under y-derivatives.
    void sumFeaturesAlongY(RowRing& ring, int y, float* out) const {
        const int r = k_.featureRadius;
        sumAlongY(ring, 1, k_.gauss, r, y, out);
        sumAlongY(ring, 0, k_.edge, r, y, out + w_);
        sumAlongY(ring, 2, k_.gauss, r, y, out + 2 * w_);
        sumAlongY(ring, 0, k_.point, r, y, out + 3 * w_);
    }

    // The per-pixel end of the pipeline, from the 16 filtered planes of one row.
    void combine(const float* sums, float* out) const {
        auto plane = [&](int p) { return sums + std::size_t(p) * w_; };
        const float *yR = plane(0), *cxR = plane(1), *cz1R = plane(2), *cz2R = plane(3);
        const float *yT = plane(4), *cxT = plane(5), *cz1T = plane(6), *cz2T = plane(7);
        const float *dxR = plane(8), *dyR = plane(9), *ddxR = plane(10), *ddyR = plane(11);
        const float *dxT = plane(12), *dyT = plane(13), *ddxT = plane(14), *ddyT = plane(15);
        for (int x = 0; x < w_; ++x) {
            const Colour labR = flip::filteredToHuntLab({yR[x], cxR[x], cz1R[x] + cz2R[x]});
            const Colour labT = flip::filteredToHuntLab({yT[x], cxT[x], cz1T[x] + cz2T[x]});
            const float colour = remapColourDifference(flip::hyab(labR, labT), cmax_);
            const float edgeR = std::sqrt(dxR[x] * dxR[x] + dyR[x] * dyR[x]);
            const float edgeT = std::sqrt(dxT[x] * dxT[x] + dyT[x] * dyT[x]);
            const float pointR = std::sqrt(ddxR[x] * ddxR[x] + ddyR[x] * ddyR[x]);
            const float pointT = std::sqrt(ddxT[x] * ddxT[x] + ddyT[x] * ddyT[x]);
            const float featureDifference = std::max(std::fabs(edgeR - edgeT), std::fabs(pointR - pointT));
            const float feature = std::pow(featureDifference * (1.0f / std::sqrt(2.0f)), kQf);
            out[x] = std::pow(colour, 1.0f - feature);
        }
    }

    ImageF& out_;
    int w_;
    Kernels k_;
    int ringRadius_ = 0;
    float linear_[256];
    float cmax_ = 1.0f;
    const Image8* images_[2] = {};
};

} // namespace

ImageF flipErrorMap(const Image8& reference, const Image8& test, const FlipOptions& options) {
    if (reference.width != test.width || reference.height != test.height)
        throw Error("FLIP: images differ in size: reference " + std::to_string(reference.width) + "x" +
                    std::to_string(reference.height) + ", test " + std::to_string(test.width) + "x" +
                    std::to_string(test.height));
    if (reference.channels < 3 || test.channels < 3) throw Error("FLIP: images need at least 3 channels (RGB)");
    // Past 1000 pixels per degree the filters grow to hundreds of taps for no measurable change.
    if (!(options.pixelsPerDegree > 0.0f && options.pixelsPerDegree <= 1000.0f))
        throw Error("FLIP: pixels per degree must be in (0, 1000], not " + std::to_string(options.pixelsPerDegree));
    ImageF out(reference.width, reference.height, 1);
    if (out.empty()) return out;
    const FlipSweep sweep(reference, test, options, out);

    int threads = options.threads > 0 ? options.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::clamp(threads, 1, std::max(1, out.height / 16)); // a band re-filters 2R rows at its edges
    std::vector<BandScratch> scratch;
    scratch.reserve(std::size_t(threads));
    for (int t = 0; t < threads; ++t) scratch.emplace_back(out.width, sweep.ringRadius());
    auto band = [&](int t) {
        sweep.band(int(std::int64_t(out.height) * t / threads), int(std::int64_t(out.height) * (t + 1) / threads),
                   scratch[std::size_t(t)]);
    };
    std::vector<std::thread> workers;
    workers.reserve(std::size_t(threads - 1));
    for (int t = 1; t < threads; ++t) workers.emplace_back(band, t);
    band(0);
    for (auto& worker : workers) worker.join();
    return out;
}

} // namespace wrinkle::compare
