// CPU mip chains (see mip_chain.h): the box filter per rule, threaded across the rows of each level.
#include "core/mip_chain.h"

#include "core/half_float.h"
#include "core/height_to_normal.h" // encodeNormal8: DESIGN.md "Normal-map texels"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <type_traits>

namespace wrinkle {

namespace {

// The texels of the level above that one texel of a level covers along one axis, with integer weights over
// `total` (so the 8-bit rules round exactly: (sum + total/2) / total).
struct Taps {
    std::uint32_t first = 0;
    std::uint32_t count = 1;
    std::uint32_t weight[3] = {1, 0, 0};
    std::uint32_t total = 1;
};

Taps tapsAt(std::uint32_t sourceSize, std::uint32_t i) {
    if (sourceSize == 1) return {};
    if (sourceSize % 2 == 0) return {2 * i, 2, {1, 1, 0}, 2};
    std::uint32_t n = sourceSize / 2; // 2n + 1 texels onto n
    return {2 * i, 3, {n - i, n, i + 1}, sourceSize};
}

// sRGB code <-> linear light. encode() gives the nearest code exactly (the code k whose interval
// [k - 0.5, k + 0.5) / 255 holds the encoded value): it counts the decision thresholds at or below x, found by a
// 4096-bucket table and one correction, since no bucket (1/4096 wide) holds two thresholds (the narrowest gap,
// on the curve's linear toe, is 1 / (255 * 12.92) = 3.0e-4).
struct SrgbTables {
    float decode[256];
    float threshold[256]; // threshold[k]: the lowest linear value that encodes to k (k >= 1)
    std::uint8_t bucket[4097];

    SrgbTables() {
        auto toLinear = [](double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
        for (int k = 0; k < 256; ++k) decode[k] = float(toLinear(k / 255.0));
        threshold[0] = 0.0f;
        for (int k = 1; k < 256; ++k) threshold[k] = float(toLinear((k - 0.5) / 255.0));
        for (int i = 0; i <= 4096; ++i) {
            float x = float(i) / 4096.0f;
            bucket[i] = std::uint8_t(std::upper_bound(threshold + 1, threshold + 256, x) - (threshold + 1));
        }
    }
    std::uint8_t encode(float x) const {
        if (!(x > 0.0f)) return 0; // also NaN
        if (x >= 1.0f) return 255;
        std::uint8_t code = bucket[int(x * 4096.0f)];
        if (code < 255 && x >= threshold[code + 1]) ++code;
        return code;
    }
};

const SrgbTables& srgbTables() {
    static const SrgbTables tables;
    return tables;
}

struct LevelPair {
    const std::byte* source;
    std::uint32_t sourceWidth, sourceHeight;
    std::byte* target;
    std::uint32_t width, height;
    int channels;
};

// One texel of an 8-bit level under `rule`, from the taps of the level above; general sizes.
void filterTexel8(const LevelPair& p, const Taps& tx, const Taps& ty, MipRule rule, std::uint8_t* out) {
    const auto* src = reinterpret_cast<const std::uint8_t*>(p.source);
    const std::uint32_t total = tx.total * ty.total;
    const auto& srgb = srgbTables();
    float vector[3] = {0, 0, 0};
    for (int c = 0; c < p.channels; ++c) {
        bool alpha = c == 3;
        std::uint64_t sum = 0;
        float linear = 0.0f;
        for (std::uint32_t j = 0; j < ty.count; ++j)
            for (std::uint32_t i = 0; i < tx.count; ++i) {
                std::uint8_t v = src[(std::size_t(ty.first + j) * p.sourceWidth + tx.first + i) * p.channels + c];
                std::uint32_t w = tx.weight[i] * ty.weight[j];
                sum += std::uint64_t(w) * v;
                if (!alpha && rule == MipRule::Colour) linear += float(w) * srgb.decode[v];
            }
        if (!alpha && rule == MipRule::Colour) out[c] = srgb.encode(linear / float(total));
        else out[c] = std::uint8_t((sum + total / 2) / total);
        if (!alpha && c < 3) vector[c] = float(double(sum) / double(total) * (2.0 / 255.0) - 1.0);
    }
    if (rule == MipRule::NormalRenormalised) {
        float length = std::sqrt(vector[0] * vector[0] + vector[1] * vector[1] + vector[2] * vector[2]);
        if (length > 0.0f)
            for (int c = 0; c < 3; ++c) out[c] = encodeNormal8(vector[c] / length);
        else
            out[0] = out[1] = 128, out[2] = 255; // no direction left: the flat normal
    }
}

// (a + b + c + d + 2) / 4 per byte of a row, for `Channels` channels (0: `channels`, known only at run time).
template <int Channels>
void averageRowEven8(const std::uint8_t* r0, const std::uint8_t* r1, std::uint8_t* out, std::uint32_t width,
                     int channels = Channels) {
    const std::size_t ch = Channels > 0 ? std::size_t(Channels) : std::size_t(channels);
    for (std::size_t x = 0; x < width; ++x)
        for (std::size_t c = 0; c < ch; ++c) {
            std::size_t a = 2 * x * ch + c;
            out[x * ch + c] = std::uint8_t((r0[a] + r0[a + ch] + r1[a] + r1[a + ch] + 2u) >> 2);
        }
}

// The same for sRGB colour: four texels decoded to linear light, averaged, encoded; channel 3 (alpha) as data.
template <int Channels>
void colourRowEven8(const std::uint8_t* r0, const std::uint8_t* r1, std::uint8_t* out, std::uint32_t width,
                    int channels = Channels) {
    const std::size_t ch = Channels > 0 ? std::size_t(Channels) : std::size_t(channels);
    const std::size_t colour = std::min<std::size_t>(ch, 3);
    const SrgbTables& srgb = srgbTables();
    for (std::size_t x = 0; x < width; ++x) {
        std::size_t a = 2 * x * ch;
        for (std::size_t c = 0; c < colour; ++c, ++a) {
            float sum = srgb.decode[r0[a]] + srgb.decode[r0[a + ch]] + srgb.decode[r1[a]] + srgb.decode[r1[a + ch]];
            out[x * ch + c] = srgb.encode(sum * 0.25f);
        }
        if (ch == 4) out[x * ch + 3] = std::uint8_t((r0[a] + r0[a + ch] + r1[a] + r1[a + ch] + 2u) >> 2);
    }
}

// The common case, both axes even (every level of a power-of-two texture): four texels of weight 1/4.
void filterRowEven8(const LevelPair& p, std::uint32_t y, MipRule rule) {
    const auto* src = reinterpret_cast<const std::uint8_t*>(p.source);
    const std::uint8_t* r0 = src + std::size_t(2 * y) * p.sourceWidth * p.channels;
    const std::uint8_t* r1 = r0 + std::size_t(p.sourceWidth) * p.channels;
    auto* out = reinterpret_cast<std::uint8_t*>(p.target) + std::size_t(y) * p.width * p.channels;
    const int ch = p.channels;
    if (rule == MipRule::Linear || rule == MipRule::NormalKeepLength) {
        if (ch == 4) return averageRowEven8<4>(r0, r1, out, p.width); // a constant stride: vectorised
        return averageRowEven8<0>(r0, r1, out, p.width, ch);
    }
    if (rule == MipRule::Colour) {
        if (ch == 4) return colourRowEven8<4>(r0, r1, out, p.width);
        return colourRowEven8<0>(r0, r1, out, p.width, ch);
    }
    Taps two{0, 2, {1, 1, 0}, 2};
    Taps ty{2 * y, 2, {1, 1, 0}, 2};
    for (std::uint32_t x = 0; x < p.width; ++x) {
        two.first = 2 * x;
        filterTexel8(p, two, ty, rule, out + std::size_t(x) * ch);
    }
}

void filterRow8(const LevelPair& p, std::uint32_t y, MipRule rule) {
    if (p.sourceWidth % 2 == 0 && p.sourceHeight % 2 == 0) return filterRowEven8(p, y, rule);
    Taps ty = tapsAt(p.sourceHeight, y);
    auto* out = reinterpret_cast<std::uint8_t*>(p.target) + std::size_t(y) * p.width * p.channels;
    for (std::uint32_t x = 0; x < p.width; ++x)
        filterTexel8(p, tapsAt(p.sourceWidth, x), ty, rule, out + std::size_t(x) * p.channels);
}

// Float texels (heights): the same footprint in float; Float16 decoded and rounded back per level.
template <typename T>
void filterRowFloat(const LevelPair& p, std::uint32_t y) {
    auto load = [](T v) { if constexpr (std::is_same_v<T, float>) return v; else return halfToFloat(v); };
    const auto* src = reinterpret_cast<const T*>(p.source);
    auto* out = reinterpret_cast<T*>(p.target) + std::size_t(y) * p.width * p.channels;
    Taps ty = tapsAt(p.sourceHeight, y);
    for (std::uint32_t x = 0; x < p.width; ++x) {
        Taps tx = tapsAt(p.sourceWidth, x);
        float total = float(tx.total * ty.total);
        for (int c = 0; c < p.channels; ++c) {
            float sum = 0.0f;
            for (std::uint32_t j = 0; j < ty.count; ++j)
                for (std::uint32_t i = 0; i < tx.count; ++i)
                    sum += float(tx.weight[i] * ty.weight[j]) *
                           load(src[(std::size_t(ty.first + j) * p.sourceWidth + tx.first + i) * p.channels + c]);
            if constexpr (std::is_same_v<T, float>) out[std::size_t(x) * p.channels + c] = sum / total;
            else out[std::size_t(x) * p.channels + c] = floatToHalf(sum / total);
        }
    }
}

// Rows [0, rows) split into one contiguous band per thread; a level too small to be worth a thread's start
// (~50 us) runs on the calling thread.
template <typename RowFn>
void forRows(std::uint32_t rows, std::uint32_t rowTexels, int threads, const RowFn& row) {
    constexpr std::size_t kTexelsPerThread = 1 << 15;
    std::size_t wanted = std::size_t(rows) * rowTexels / kTexelsPerThread;
    int bands = int(std::clamp<std::size_t>(wanted, 1, std::size_t(std::min<std::uint32_t>(rows, std::uint32_t(threads)))));
    auto band = [&](int b) {
        std::uint32_t y0 = std::uint32_t(std::uint64_t(rows) * b / bands);
        std::uint32_t y1 = std::uint32_t(std::uint64_t(rows) * (b + 1) / bands);
        for (std::uint32_t y = y0; y < y1; ++y) row(y);
    };
    std::vector<std::jthread> helpers;
    helpers.reserve(std::size_t(bands - 1));
    for (int b = 1; b < bands; ++b) helpers.emplace_back(band, b);
    band(0);
}

void checkArguments(std::span<std::byte> chain, const MipChainShape& shape, const MipChainLayout& layout,
                    MipRule rule) {
    if (shape.width == 0 || shape.height == 0 || shape.channels < 1 || shape.channels > 4)
        throw std::invalid_argument("mip chain: a texture needs a size and 1 to 4 channels");
    if (layout.levels.size() != mipLevelCount(shape.width, shape.height) || layout.levels[0].width != shape.width ||
        layout.levels[0].height != shape.height)
        throw std::invalid_argument("mip chain: the layout is not this texture's");
    if (chain.size() < layout.bytes) throw std::invalid_argument("mip chain: the buffer is smaller than its layout");
    bool normal = rule == MipRule::NormalKeepLength || rule == MipRule::NormalRenormalised;
    if (normal && (shape.texel != MipTexel::Unorm8 || shape.channels < 3))
        throw std::invalid_argument("mip chain: the normal rules need 8-bit texels with 3 or 4 channels");
}

} // namespace

std::size_t MipChainShape::bytesPerTexel() const {
    std::size_t bytes = texel == MipTexel::Unorm8 ? 1 : texel == MipTexel::Float16 ? 2 : 4;
    return std::size_t(channels) * bytes;
}

std::uint32_t mipLevelCount(std::uint32_t width, std::uint32_t height) {
    return std::uint32_t(std::bit_width(std::max({width, height, 1u})));
}

MipChainLayout mipChainLayout(const MipChainShape& shape, std::size_t alignment) {
    if (alignment == 0 || !std::has_single_bit(alignment))
        throw std::invalid_argument("mip chain: the alignment must be a power of two");
    MipChainLayout layout;
    std::uint32_t w = shape.width, h = shape.height;
    for (std::uint32_t level = 0; level < mipLevelCount(shape.width, shape.height); ++level) {
        layout.bytes = (layout.bytes + alignment - 1) & ~(alignment - 1);
        std::size_t bytes = std::size_t(w) * h * shape.bytesPerTexel();
        layout.levels.push_back({w, h, layout.bytes, bytes});
        layout.bytes += bytes;
        w = std::max(1u, w / 2);
        h = std::max(1u, h / 2);
    }
    return layout;
}

void buildMipChain(std::span<std::byte> chain, const MipChainShape& shape, const MipChainLayout& layout, MipRule rule,
                   int threads) {
    checkArguments(chain, shape, layout, rule);
    if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
    for (std::size_t level = 1; level < layout.levels.size(); ++level) {
        const MipLevel& from = layout.levels[level - 1];
        const MipLevel& to = layout.levels[level];
        LevelPair pair{chain.data() + from.offset, from.width, from.height, chain.data() + to.offset, to.width,
                       to.height, shape.channels};
        if (shape.texel == MipTexel::Float32)
            forRows(to.height, to.width, threads, [&](std::uint32_t y) { filterRowFloat<float>(pair, y); });
        else if (shape.texel == MipTexel::Float16)
            forRows(to.height, to.width, threads, [&](std::uint32_t y) { filterRowFloat<std::uint16_t>(pair, y); });
        else
            forRows(to.height, to.width, threads, [&](std::uint32_t y) { filterRow8(pair, y, rule); });
    }
}

namespace {
template <typename T>
std::vector<Image<T>> imageChain(const Image<T>& base, MipRule rule, int threads, MipTexel texel) {
    if (base.empty()) throw std::invalid_argument("mip chain of an empty image");
    MipChainShape shape{std::uint32_t(base.width), std::uint32_t(base.height), base.channels, texel};
    MipChainLayout layout = mipChainLayout(shape, alignof(std::max_align_t));
    std::vector<std::max_align_t> storage((layout.bytes + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t));
    std::span<std::byte> chain(reinterpret_cast<std::byte*>(storage.data()), layout.bytes);
    std::memcpy(chain.data(), base.pixels.data(), layout.levels[0].bytes);
    buildMipChain(chain, shape, layout, rule, threads);
    std::vector<Image<T>> levels;
    for (const MipLevel& level : layout.levels) {
        Image<T>& image = levels.emplace_back(int(level.width), int(level.height), base.channels);
        std::memcpy(image.pixels.data(), chain.data() + level.offset, level.bytes);
    }
    return levels;
}
} // namespace

std::vector<Image8> mipChain(const Image8& base, MipRule rule, int threads) {
    return imageChain(base, rule, threads, MipTexel::Unorm8);
}

std::vector<ImageF> mipChain(const ImageF& base, MipRule rule, int threads) {
    return imageChain(base, rule, threads, MipTexel::Float32);
}

} // namespace wrinkle
