// Slide "Normal Mapping": height map → normal map (see height_to_normal.h for the conventions).
//
// Shape of the fast path: rows are split into one contiguous band per thread; each thread keeps the three
// source rows a 3×3 filter needs as padded rows of floats (the border texel already resolved by wrap or
// clamp, so the inner loops have no branches and vectorise), and turns them into normals one chunk of
// pixels at a time, in three passes that each stay in L1: gradient → normal (SIMD), encode (SIMD),
// interleave into RGB (one unaligned 4-byte store per pixel for 8-bit output). 8-bit heights under the
// central filter, on images large enough, look every texel up in a table of all 511² gradients instead
// (height_to_normal_table.h): 4096² 8-bit on one core 70 -> 16 ms, same bits.
#include "core/height_to_normal.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>
#include <type_traits>
#include <vector>

#include "core/error.h"
#include "core/height_to_normal_kernels.h"
#include "core/height_to_normal_table.h"

namespace wrinkle {
namespace {

using namespace h2n;

template <typename In>
constexpr double maxValueOf() {
    if constexpr (std::is_floating_point_v<In>) return 1.0;
    else return double(std::numeric_limits<In>::max());
}

// Integer heights are small and exact in float; float heights may be huge, so they get double math.
template <typename In>
using RealFor = std::conditional_t<std::is_floating_point_v<In>, double, float>;

int wrapIndex(int i, int n, BorderWrap wrap) {
    if (wrap == BorderWrap::Clamp) return std::clamp(i, 0, n - 1);
    return ((i % n) + n) % n;
}

template <typename In, typename Real>
void loadPaddedRow(const Image<In>& image, int row, int channel, BorderWrap wrap, Real* dst) {
    const int w = image.width;
    const int stride = image.channels;
    const In* src = image.pixels.data() + image.index(0, row, channel);
    if (stride == 1) { // the common single-channel case, in a loop simple enough to vectorise
        const In* __restrict from = src;
        Real* __restrict to = dst + 1;
        for (int x = 0; x < w; ++x) to[x] = Real(from[x]);
    } else {
        for (int x = 0; x < w; ++x) dst[x + 1] = Real(src[std::size_t(x) * std::size_t(stride)]);
    }
    dst[0] = wrap == BorderWrap::Repeat ? dst[w] : dst[1];
    dst[w + 1] = wrap == BorderWrap::Repeat ? dst[1] : dst[w];
}

// The three padded rows a band of rows slides through: each source row is converted once per band.
template <typename Real>
class RowWindow {
  public:
    explicit RowWindow(int width) {
        for (auto& row : rows_) row.resize(std::size_t(width) + 2);
    }
    template <typename In>
    const Real* get(const Image<In>& image, int row, int channel, BorderWrap wrap, std::array<int, 3> needed) {
        for (int i = 0; i < 3; ++i)
            if (ids_[i] == row) return rows_[i].data();
        int slot = 0;
        while (std::find(needed.begin(), needed.end(), ids_[slot]) != needed.end()) ++slot;
        loadPaddedRow(image, row, channel, wrap, rows_[slot].data());
        ids_[slot] = row;
        return rows_[slot].data();
    }

  private:
    std::array<std::vector<Real>, 3> rows_;
    std::array<int, 3> ids_{-1, -1, -1};
};

// The factors turning a filter's sum of code differences into the gradient of the strength-scaled height:
// strength over the filter's normaliser and the code range, signed by invert (and by the green axis for y).
template <HeightFilter F, typename In>
std::array<RealFor<In>, 2> gradientScale(const HeightToNormalOptions& options) {
    using Real = RealFor<In>;
    const double k = double(options.strength) / (filterNormaliser(F) * maxValueOf<In>()) * (options.invert ? -1 : 1);
    return {Real(k), Real(options.green == GreenAxis::YUp ? k : -k)};
}

// Row: the padded rows' type, RealFor<In> for the kernel, or the 8-bit codes themselves for `table`.
template <HeightFilter F, typename In, typename Out, typename Row>
void convertBand(const Image<In>& height, Image<Out>& normal, const HeightToNormalOptions& options, int y0,
                 int y1, RowWindow<Row>& window, ChunkScratch& scratch, const GradientTable* table) {
    const auto [kx, ky] = gradientScale<F, In>(options);
    const int w = height.width, h = height.height, channel = options.channel;
    for (int y = y0; y < y1; ++y) {
        const int up = wrapIndex(y - 1, h, options.wrap), down = wrapIndex(y + 1, h, options.wrap);
        const std::array<int, 3> needed{up, y, down};
        const Row* a = window.get(height, up, channel, options.wrap, needed);
        const Row* c = window.get(height, y, channel, options.wrap, needed);
        const Row* b = window.get(height, down, channel, options.wrap, needed);
        Out* rowOut = normal.pixels.data() + normal.index(0, y);
        for (int x0 = 0; x0 < w; x0 += kChunk) {
            const int n = std::min(kChunk, w - x0);
            if constexpr (std::is_same_v<Row, std::uint8_t>) {
                table->lookUp(a + x0, c + x0, b + x0, n, options.simd, scratch);
                copyOut(rowOut + 3 * std::size_t(x0), scratch.rgb.data(), 3 * std::size_t(n), options.simd);
            } else {
                normalsOfChunk<F, std::is_same_v<Out, std::uint8_t>>(a + x0, c + x0, b + x0, n, kx, ky,
                                                                     options.simd, scratch);
                storeChunk(scratch, n, options.simd, rowOut + 3 * std::size_t(x0));
            }
        }
    }
    fenceStreamingStores(); // streaming stores are weakly ordered: publish them before the join
}

template <typename In>
void requireFinite(const Image<In>& height, int channel) {
    if constexpr (std::is_floating_point_v<In>) {
        for (int y = 0; y < height.height; ++y)
            for (int x = 0; x < height.width; ++x) {
                In v = height.at(x, y, channel);
                if (!std::isfinite(v))
                    throw Error("height map has a non-finite value (" + std::string(std::isnan(v) ? "NaN" : "Inf") +
                                ") at texel (" + std::to_string(x) + ", " + std::to_string(y) +
                                "): heights must be finite numbers");
            }
    }
}

template <typename In>
void validate(const Image<In>& height, const HeightToNormalOptions& options) {
    if (height.width < 1 || height.height < 1)
        throw Error("height map is empty (" + std::to_string(height.width) + "x" + std::to_string(height.height) +
                    ")");
    if (height.channels < 1 ||
        height.pixels.size() != std::size_t(height.width) * std::size_t(height.height) * std::size_t(height.channels))
        throw Error("height map's pixel buffer does not match its " + std::to_string(height.width) + "x" +
                    std::to_string(height.height) + "x" + std::to_string(height.channels) + " shape");
    if (options.channel < 0 || options.channel >= height.channels)
        throw Error("height channel " + std::to_string(options.channel) + " does not exist (the image has " +
                    std::to_string(height.channels) + ")");
    if (!std::isfinite(options.strength) || options.strength <= 0.0f || options.strength > kMaxStrength)
        throw Error("strength " + std::to_string(options.strength) + " is outside (0, 1e6]");
    requireFinite(height, options.channel);
}

template <HeightFilter F, typename In, typename Out, typename Row>
void convertInBands(const Image<In>& height, Image<Out>& normal, const HeightToNormalOptions& options,
                    const GradientTable* table) {
    int threads = options.threads > 0 ? options.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::clamp(threads, 1, std::max(1, height.height / 8)); // a thread needs rows to be worth it
    // Every allocation happens here, on the calling thread: a worker cannot throw.
    std::vector<RowWindow<Row>> windows;
    windows.reserve(std::size_t(threads));
    for (int t = 0; t < threads; ++t) windows.emplace_back(height.width);
    std::vector<ChunkScratch> scratch(static_cast<std::size_t>(threads));
    auto band = [&](int t) {
        int y0 = int(std::int64_t(height.height) * t / threads);
        int y1 = int(std::int64_t(height.height) * (t + 1) / threads);
        convertBand<F>(height, normal, options, y0, y1, windows[std::size_t(t)], scratch[std::size_t(t)], table);
    };
    std::vector<std::thread> workers;
    workers.reserve(std::size_t(threads - 1));
    for (int t = 1; t < threads; ++t) workers.emplace_back(band, t);
    band(0);
    for (auto& worker : workers) worker.join();
}

template <HeightFilter F, typename In, typename Out>
void convertAll(const Image<In>& height, Image<Out>& normal, const HeightToNormalOptions& options) {
    if constexpr (F == HeightFilter::Central && std::is_same_v<In, std::uint8_t> &&
                  std::is_same_v<Out, std::uint8_t>) {
        static_assert(GradientTable::kSide == 511, "usesGradientTable counts 511² entries");
        // Filling an entry costs what converting one texel directly does: with two texels per entry
        // the table has paid for itself.
        if (usesGradientTable<In, Out>(height.width, height.height, options)) {
            ChunkScratch scratch;
            const auto [kx, ky] = gradientScale<F, In>(options);
            const GradientTable table(kx, ky, options.simd, scratch);
            return convertInBands<F, In, Out, std::uint8_t>(height, normal, options, &table);
        }
    }
    convertInBands<F, In, Out, RealFor<In>>(height, normal, options, nullptr);
}

} // namespace

template <typename In, typename Out>
void heightToNormal(const Image<In>& height, Image<Out>& normal, const HeightToNormalOptions& options) {
    validate(height, options);
    if (normal.width != height.width || normal.height != height.height || normal.channels != 3 ||
        normal.pixels.size() != std::size_t(height.width) * std::size_t(height.height) * 3)
        normal = Image<Out>(height.width, height.height, 3);
    switch (options.filter) {
    case HeightFilter::Central: return convertAll<HeightFilter::Central>(height, normal, options);
    case HeightFilter::Sobel: return convertAll<HeightFilter::Sobel>(height, normal, options);
    case HeightFilter::Scharr: return convertAll<HeightFilter::Scharr>(height, normal, options);
    }
}

#define WRINKLE_INSTANTIATE_H2N(In, Out)                                                                      \
    template void heightToNormal<In, Out>(const Image<In>&, Image<Out>&, const HeightToNormalOptions&);
#define WRINKLE_INSTANTIATE_H2N_ALL_OUT(In)                                                                   \
    WRINKLE_INSTANTIATE_H2N(In, std::uint8_t)                                                                 \
    WRINKLE_INSTANTIATE_H2N(In, std::uint16_t)                                                                \
    WRINKLE_INSTANTIATE_H2N(In, float)
WRINKLE_INSTANTIATE_H2N_ALL_OUT(std::uint8_t)
WRINKLE_INSTANTIATE_H2N_ALL_OUT(std::uint16_t)
WRINKLE_INSTANTIATE_H2N_ALL_OUT(float)
#undef WRINKLE_INSTANTIATE_H2N_ALL_OUT
#undef WRINKLE_INSTANTIATE_H2N

glm::dvec2 referenceGradient(const ImageF& height, int x, int y, HeightFilter filter, BorderWrap wrap,
                             int channel) {
    auto h = [&](int dx, int dy) {
        return double(height.at(wrapIndex(x + dx, height.width, wrap), wrapIndex(y + dy, height.height, wrap),
                                channel));
    };
    const FilterTaps t = filterTaps(filter);
    double gx = t.centre * (h(1, 0) - h(-1, 0)) + t.side * ((h(1, -1) - h(-1, -1)) + (h(1, 1) - h(-1, 1)));
    double gy = t.centre * (h(0, -1) - h(0, 1)) + t.side * ((h(-1, -1) - h(-1, 1)) + (h(1, -1) - h(1, 1)));
    return glm::dvec2(gx, gy) / filterNormaliser(filter);
}

std::uint8_t encodeNormal8(float n) { return h2n::encode8(n); }
std::uint16_t encodeNormal16(float n) { return h2n::encode16(n); }

double worstQuantisationAngle(int bits) {
    double step = 2.0 / (std::ldexp(1.0, bits) - 1.0);
    return std::asin(std::sqrt(3.0) * step / 2.0);
}

std::string toString(HeightFilter filter) {
    switch (filter) {
    case HeightFilter::Sobel: return "sobel";
    case HeightFilter::Scharr: return "scharr";
    case HeightFilter::Central: break;
    }
    return "central";
}
std::string toString(BorderWrap wrap) { return wrap == BorderWrap::Clamp ? "clamp" : "repeat"; }
std::string toString(GreenAxis green) { return green == GreenAxis::YDown ? "y-down" : "y-up"; }

} // namespace wrinkle
