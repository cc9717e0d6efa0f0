// LDR-FLIP's pipeline (Andersson et al. 2020, figure 2): both images to YCxCz, contrast-sensitivity filters,
// colour difference; luminance edge and point detectors, feature difference; error = colour^(1 - feature).
// Every filter is separable, so each thread sweeps its band of rows once: a source row is filtered along x
// into a ring of the last 2R + 1 such rows, and each output row sums that ring along y. The sums run W
// floats at a time (4 lanes, or 8 on a CPU with AVX2: the same operations in the same order, so the same
// bits), adding taps in the reference's order.
#include "compare/flip.h"

#include "compare/flip_colour.h"
#include "compare/flip_filters.h"
#include "compare/flip_math.h"
#include "core/cpu_features.h"
#include "core/error.h"
#include "core/simd_lanes.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>
#include <thread>

namespace wrinkle::compare {

namespace {

using flip::Colour;
using flip::Taps;

constexpr int kColourPlanes = 4;  // along x: Y, Cx, and Cz under each blue-yellow kernel
constexpr int kFeaturePlanes = 3; // along x: normalised luminance under the Gaussian, edge and point kernels
constexpr int kInputPlanes = 4;   // one converted row: Y, Cx, Cz, normalised luminance
constexpr int kSumPlanes = 16;    // per output row and image: Y, Cx, Cz1, Cz2, dx, dy, ddx, ddy
// Rows are summed 64 floats at a time, 8 independent vector sums (of 8 lanes; 16 of 4) that hide the adds'
// latency (32 floats at a time: 73 ms against 69 for 1024² on one thread); every row buffer is a whole
// number of blocks wide.
constexpr int kBlock = 64;

// The last `slots` source rows of `planes` planes each, addressed by source row number.
class RowRing {
  public:
    RowRing(int slots, int planes, int stride)
        : slots_(slots), planes_(planes), stride_(stride), data_(std::size_t(slots) * planes * stride) {}
    float* row(int sourceRow, int plane) {
        return &data_[(std::size_t(sourceRow % slots_) * planes_ + plane) * std::size_t(stride_)];
    }

  private:
    int slots_, planes_, stride_;
    std::vector<float> data_;
};

// What one thread needs, allocated on the calling thread so that a worker cannot throw.
struct BandScratch {
    BandScratch(int stride, int ringRadius)
        : padded(std::size_t(kInputPlanes) * (stride + 2 * ringRadius)),
          sums(std::size_t(kSumPlanes) * stride),
          rows(std::size_t(2 * ringRadius + 1)), colour{RowRing(2 * ringRadius + 1, kColourPlanes, stride),
                                                        RowRing(2 * ringRadius + 1, kColourPlanes, stride)},
          feature{RowRing(2 * ringRadius + 1, kFeaturePlanes, stride),
                  RowRing(2 * ringRadius + 1, kFeaturePlanes, stride)} {}
    std::vector<float> padded;      // one converted row, `ringRadius` edge pixels repeated on each side
    std::vector<float> sums;        // one output row's sums along y, kSumPlanes planes
    std::vector<const float*> rows; // the ring rows one sum along y reads, in tap order
    RowRing colour[2], feature[2];  // rows filtered along x, [0] of the reference, [1] of the test
};

// What every band reads: the filters, the sRGB decode table, the images and the output.
struct Sweep {
    flip::Kernels k;
    int ringRadius, width, height, stride;
    float linear[256];
    float cmax;
    const Image8* images[2];
    ImageF* out;
    bool widestSimd;
};

// Section 3.2's remap: [0, pc·cmax) onto [0, pt), the rest onto [pt, 1], so that small differences
// spread over most of the range.
template <typename T>
WRINKLE_LANE_INLINE T remapColourDifference(T distance, float cmax) {
    const float knee = flip::kPc * cmax;
    const T d = flip::powNonNegative(distance, T{} + flip::kQc);
    return flip::choose(d < knee, d * (flip::kPt / knee),
                        flip::kPt + ((d - knee) / (cmax - knee)) * (1.0f - flip::kPt));
}

template <int W>
using Vec = typename lanes::Lanes<W>::F;

template <int W>
WRINKLE_LANE_INLINE Vec<W> load(const float* p) {
    Vec<W> v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

// out[x] = sum over i of taps[i] * in[i][x] for x in [0, stride), i ascending: a row filtered along x
// (in[i] = padded row + i) or a column sum along y (in[i] = ring rows), one block at a time.
template <int W>
WRINKLE_LANE_INLINE void weightedSum(const float* const* in, const Taps& taps, int stride, float* out) {
    constexpr int kVectors = kBlock / W;
    const int count = int(taps.size());
    for (int x = 0; x < stride; x += kBlock) {
        Vec<W> sum[kVectors] = {};
        for (int i = 0; i < count; ++i) {
            const float t = taps[std::size_t(i)];
            const float* row = in[i] + x;
            for (int v = 0; v < kVectors; ++v)
                sum[v] += t * load<W>(row + v * W);
        }
        std::memcpy(out + x, sum, sizeof sum);
    }
}

// A padded row (ringRadius edge pixels on each side) filtered along x under `taps`.
template <int W>
WRINKLE_LANE_INLINE void sumAlongX(const Sweep& s, const float* padded, const Taps& taps,
                                   BandScratch& scratch, float* out) {
    const int radius = int(taps.size()) / 2;
    for (int i = 0; i <= 2 * radius; ++i)
        scratch.rows[i] = padded + (s.ringRadius - radius) + i;
    weightedSum<W>(scratch.rows.data(), taps, s.stride, out);
}

// One source row of one image: decoded to YCxCz with its edge pixels repeated, then filtered along x into
// the rings.
template <int W>
WRINKLE_LANE_INLINE void filterAlongX(const Sweep& s, int image, int sourceRow, BandScratch& scratch) {
    const int R = s.ringRadius, paddedWidth = s.stride + 2 * R;
    float* plane[kInputPlanes];
    for (int p = 0; p < kInputPlanes; ++p)
        plane[p] = scratch.padded.data() + std::size_t(p) * paddedWidth;
    const std::uint8_t* row = &s.images[image]->at(0, sourceRow);
    const int channels = s.images[image]->channels;
    for (int xp = 0; xp < paddedWidth; ++xp) {
        const std::uint8_t* px = row + std::clamp(xp - R, 0, s.width - 1) * channels;
        const Colour c =
            flip::xyzToYCxCz(flip::linearRgbToXyz(Colour{s.linear[px[0]], s.linear[px[1]], s.linear[px[2]]}));
        plane[0][xp] = c.x, plane[1][xp] = c.y, plane[2][xp] = c.z;
        plane[3][xp] =
            c.x * (1.0f / 116.0f) + 16.0f / 116.0f; // luminance in [0, 1], as the reference scales it
    }
    RowRing &colour = scratch.colour[image], &feature = scratch.feature[image];
    sumAlongX<W>(s, plane[0], s.k.achromatic, scratch, colour.row(sourceRow, 0));
    sumAlongX<W>(s, plane[1], s.k.redGreen, scratch, colour.row(sourceRow, 1));
    sumAlongX<W>(s, plane[2], s.k.blueYellow1, scratch, colour.row(sourceRow, 2));
    sumAlongX<W>(s, plane[2], s.k.blueYellow2, scratch, colour.row(sourceRow, 3));
    sumAlongX<W>(s, plane[3], s.k.gauss, scratch, feature.row(sourceRow, 0));
    sumAlongX<W>(s, plane[3], s.k.edge, scratch, feature.row(sourceRow, 1));
    sumAlongX<W>(s, plane[3], s.k.point, scratch, feature.row(sourceRow, 2));
}

// The sum along y of ring plane `plane` around row y under `taps`, rows clamped to the image (its edge
// rows repeat).
template <int W>
WRINKLE_LANE_INLINE void sumAlongY(const Sweep& s, RowRing& ring, int plane, const Taps& taps, int y,
                                   BandScratch& scratch, int sumPlane) {
    const int radius = int(taps.size()) / 2;
    for (int i = 0; i <= 2 * radius; ++i)
        scratch.rows[i] = ring.row(std::clamp(y + i - radius, 0, s.height - 1), plane);
    weightedSum<W>(scratch.rows.data(), taps, s.stride,
                   scratch.sums.data() + std::size_t(sumPlane) * s.stride);
}

// The per-pixel end of the pipeline, W pixels at a time, from the 16 sums of one output row.
template <int W>
WRINKLE_LANE_INLINE void combine(const Sweep& s, const float* sums, float* out) {
    using F = Vec<W>;
    using Lab = flip::Triple<F>;
    for (int x = 0; x < s.width; x += W) {
        F v[kSumPlanes]; // per image: Y, Cx, Cz1, Cz2, dx, dy, ddx, ddy
        for (int p = 0; p < kSumPlanes; ++p)
            v[p] = load<W>(sums + std::size_t(p) * s.stride + x);
        const Lab labR = flip::filteredToHuntLab(Lab{v[0], v[1], v[2] + v[3]});
        const Lab labT = flip::filteredToHuntLab(Lab{v[8], v[9], v[10] + v[11]});
        const F colour = remapColourDifference(flip::hyab(labR, labT), s.cmax);
        const F edgeR = flip::squareRoot(v[4] * v[4] + v[5] * v[5]),
                edgeT = flip::squareRoot(v[12] * v[12] + v[13] * v[13]);
        const F pointR = flip::squareRoot(v[6] * v[6] + v[7] * v[7]),
                pointT = flip::squareRoot(v[14] * v[14] + v[15] * v[15]);
        const F difference = flip::larger(flip::magnitude(edgeR - edgeT), flip::magnitude(pointR - pointT));
        const F feature = flip::squareRoot(difference * (1.0f / std::sqrt(2.0f))); // ^qf, qf = 1/2
        const F error = flip::powNonNegative(colour, 1.0f - feature);
        std::memcpy(out + x, &error, sizeof(float) * std::size_t(std::min(W, s.width - x)));
    }
}

// Output rows [y0, y1).
template <int W>
WRINKLE_LANE_INLINE void sweepBand(const Sweep& s, int y0, int y1, BandScratch& scratch) {
    static_assert(flip::kQf == 0.5f, "combine() takes the feature exponent as a square root");
    int next = std::max(0, y0 - s.ringRadius); // the next source row to filter along x
    for (int y = y0; y < y1; ++y) {
        for (; next <= std::min(s.height - 1, y + s.ringRadius); ++next)
            for (int image = 0; image < 2; ++image)
                filterAlongX<W>(s, image, next, scratch);
        for (int image = 0; image < 2; ++image) {
            RowRing &colour = scratch.colour[image], &feature = scratch.feature[image];
            const int p = 8 * image;
            sumAlongY<W>(s, colour, 0, s.k.achromatic, y, scratch, p);
            sumAlongY<W>(s, colour, 1, s.k.redGreen, y, scratch, p + 1);
            sumAlongY<W>(s, colour, 2, s.k.blueYellow1, y, scratch, p + 2);
            sumAlongY<W>(s, colour, 3, s.k.blueYellow2, y, scratch, p + 3);
            // dx, dy: the edge-filtered row under the Gaussian along y, the Gaussian row under the edge
            // filter.
            sumAlongY<W>(s, feature, 1, s.k.gauss, y, scratch, p + 4);
            sumAlongY<W>(s, feature, 0, s.k.edge, y, scratch, p + 5);
            sumAlongY<W>(s, feature, 2, s.k.gauss, y, scratch, p + 6);
            sumAlongY<W>(s, feature, 0, s.k.point, y, scratch, p + 7);
        }
        combine<W>(s, scratch.sums.data(), &s.out->at(0, y));
    }
}

void sweepBandFourLanes(const Sweep& s, int y0, int y1, BandScratch& scratch) {
    sweepBand<4>(s, y0, y1, scratch);
}

#if WRINKLE_X86_DISPATCH
[[gnu::target("avx2")]] void sweepBandEightLanes(const Sweep& s, int y0, int y1, BandScratch& scratch) {
    sweepBand<8>(s, y0, y1, scratch);
}
#endif

void sweepRows(const Sweep& s, int y0, int y1, BandScratch& scratch) {
#if WRINKLE_X86_DISPATCH
    if (s.widestSimd && cpuHasAvx2()) return sweepBandEightLanes(s, y0, y1, scratch);
#endif
    sweepBandFourLanes(s, y0, y1, scratch);
}

} // namespace

ImageF flipErrorMap(const Image8& reference, const Image8& test, const FlipOptions& options) {
    if (reference.width != test.width || reference.height != test.height)
        throw Error("FLIP: images differ in size: reference " + std::to_string(reference.width) + "x" +
                    std::to_string(reference.height) + ", test " + std::to_string(test.width) + "x" +
                    std::to_string(test.height));
    if (reference.channels < 3 || test.channels < 3)
        throw Error("FLIP: images need at least 3 channels (RGB)");
    // Past 1000 pixels per degree the filters grow to hundreds of taps for no measurable change.
    if (!(options.pixelsPerDegree > 0.0f && options.pixelsPerDegree <= 1000.0f))
        throw Error("FLIP: pixels per degree must be in (0, 1000], not " +
                    std::to_string(options.pixelsPerDegree));
    ImageF out(reference.width, reference.height, 1);
    if (out.empty()) return out;

    Sweep s{flip::makeKernels(options.pixelsPerDegree)};
    s.ringRadius = std::max(s.k.spatialRadius, s.k.featureRadius);
    s.width = out.width, s.height = out.height, s.stride = (out.width + kBlock - 1) / kBlock * kBlock;
    for (int v = 0; v < 256; ++v)
        s.linear[v] = flip::srgbToLinear(float(v) / 255.0f);
    s.cmax = flip::largestColourDifference();
    s.images[0] = &reference, s.images[1] = &test, s.out = &out;
    s.widestSimd = options.widestSimd;

    int threads =
        options.threads > 0 ? options.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::clamp(threads, 1, std::max(1, out.height / 16)); // a band re-filters 2R rows at its edges
    std::vector<BandScratch> scratch;
    scratch.reserve(std::size_t(threads));
    for (int t = 0; t < threads; ++t)
        scratch.emplace_back(s.stride, s.ringRadius);
    auto band = [&](int t) {
        sweepRows(s, int(std::int64_t(out.height) * t / threads),
                  int(std::int64_t(out.height) * (t + 1) / threads), scratch[std::size_t(t)]);
    };
    std::vector<std::thread> workers;
    workers.reserve(std::size_t(threads - 1));
    for (int t = 1; t < threads; ++t)
        workers.emplace_back(band, t);
    band(0);
    for (auto& worker : workers)
        worker.join();
    return out;
}

} // namespace wrinkle::compare
