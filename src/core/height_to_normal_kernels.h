// Slide "Normal Mapping": the inner loops of the height → normal converter (internal to
// height_to_normal.cpp). One chunk of pixels of one row at a time: gradient → unit normal → encoded texel.
//
// GCC does not vectorise the plain loops on its own (std::sqrt may set errno; the clamps may trap), so the
// float path spells out the same IEEE operations four lanes at a time with SSE2 (baseline on x86-64).
// sqrtps/divps round exactly like sqrtss/divss, so both paths give bit-identical results (tested).
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "core/height_to_normal.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace wrinkle::h2n {

constexpr int kChunk = 512; // pixels per pass: a chunk's temporaries stay in L1

// std::round for v >= 0, written without a libm call.
inline int roundHalfUpNonNegative(float v) {
    int t = int(v);
    return t + int(v - float(t) >= 0.5f);
}
inline float clampCode(float v, float maxCode) {
    v = v > 0.0f ? v : 0.0f; // NaN → 0
    return v < maxCode ? v : maxCode;
}
inline std::uint8_t encode8(float n) {
    return std::uint8_t(roundHalfUpNonNegative(clampCode((n + 1.0f) * 127.5f, 255.0f)));
}
inline std::uint16_t encode16(float n) {
    return std::uint16_t(roundHalfUpNonNegative(clampCode((n + 1.0f) * 32767.5f, 65535.0f)));
}
inline std::uint32_t pack8(float nx, float ny, float nz) { // 0x00BBGGRR
    return std::uint32_t(encode8(nx)) | std::uint32_t(encode8(ny)) << 8 | std::uint32_t(encode8(nz)) << 16;
}

struct ChunkScratch {
    std::array<float, kChunk> nx{}, ny{}, nz{};
    std::array<std::uint32_t, kChunk> packed{};
    alignas(16) std::array<std::uint8_t, 3 * kChunk + 16> rgb{}; // + 16: room for a 16-byte store's overrun
};

// a/c/b: the padded rows above, at and below, already offset to the chunk's first column (index i is
// column x0 + i − 1). kx, ky carry strength, normaliser, invert and the green axis. With Pack8 the result
// goes to s.packed as 0x00BBGGRR, otherwise to s.nx/ny/nz.
template <HeightFilter F, bool Pack8, typename Real>
void normalsScalar(const Real* a, const Real* c, const Real* b, int begin, int n, Real kx, Real ky,
                   ChunkScratch& s) {
    constexpr FilterTaps taps = filterTaps(F);
    const Real side = Real(taps.side), centre = Real(taps.centre);
    for (int i = begin; i < n; ++i) {
        Real dx = centre * (c[i + 2] - c[i]);
        Real dy = centre * (a[i + 1] - b[i + 1]); // above − below: +y points to the image top
        if constexpr (taps.side != 0) {
            dx += side * ((a[i + 2] - a[i]) + (b[i + 2] - b[i]));
            dy += side * ((a[i] - b[i]) + (a[i + 2] - b[i + 2]));
        }
        dx *= kx;
        dy *= ky;
        const Real inv = Real(1) / std::sqrt(dx * dx + dy * dy + Real(1));
        const float nx = float(-dx * inv), ny = float(-dy * inv), nz = float(inv);
        if constexpr (Pack8) {
            s.packed[std::size_t(i)] = pack8(nx, ny, nz);
        } else {
            s.nx[std::size_t(i)] = nx;
            s.ny[std::size_t(i)] = ny;
            s.nz[std::size_t(i)] = nz;
        }
    }
}

#if defined(__SSE2__)
inline __m128i encode8Simd(__m128 n) { // encode8, four lanes
    __m128 v = _mm_mul_ps(_mm_add_ps(n, _mm_set1_ps(1.0f)), _mm_set1_ps(127.5f));
    v = _mm_min_ps(_mm_max_ps(v, _mm_setzero_ps()), _mm_set1_ps(255.0f)); // maxps(NaN, 0) = 0
    __m128i t = _mm_cvttps_epi32(v);
    __m128 frac = _mm_sub_ps(v, _mm_cvtepi32_ps(t));
    return _mm_sub_epi32(t, _mm_castps_si128(_mm_cmpge_ps(frac, _mm_set1_ps(0.5f)))); // true lanes are −1
}

template <HeightFilter F, bool Pack8>
void normalsSimd(const float* a, const float* c, const float* b, int n, float kx, float ky, ChunkScratch& s) {
    constexpr FilterTaps taps = filterTaps(F);
    const __m128 side = _mm_set1_ps(float(taps.side)), centre = _mm_set1_ps(float(taps.centre));
    const __m128 vkx = _mm_set1_ps(kx), vky = _mm_set1_ps(ky), one = _mm_set1_ps(1.0f);
    const __m128 signBit = _mm_set1_ps(-0.0f);
    int i = 0;
    for (; i + 4 <= n; i += 4) {
        __m128 dx = _mm_mul_ps(centre, _mm_sub_ps(_mm_loadu_ps(c + i + 2), _mm_loadu_ps(c + i)));
        __m128 dy = _mm_mul_ps(centre, _mm_sub_ps(_mm_loadu_ps(a + i + 1), _mm_loadu_ps(b + i + 1)));
        if constexpr (taps.side != 0) {
            __m128 sx = _mm_add_ps(_mm_sub_ps(_mm_loadu_ps(a + i + 2), _mm_loadu_ps(a + i)),
                                   _mm_sub_ps(_mm_loadu_ps(b + i + 2), _mm_loadu_ps(b + i)));
            __m128 sy = _mm_add_ps(_mm_sub_ps(_mm_loadu_ps(a + i), _mm_loadu_ps(b + i)),
                                   _mm_sub_ps(_mm_loadu_ps(a + i + 2), _mm_loadu_ps(b + i + 2)));
            dx = _mm_add_ps(dx, _mm_mul_ps(side, sx));
            dy = _mm_add_ps(dy, _mm_mul_ps(side, sy));
        }
        dx = _mm_mul_ps(dx, vkx);
        dy = _mm_mul_ps(dy, vky);
        const __m128 inv = _mm_div_ps(one, _mm_sqrt_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), one)));
        const __m128 nx = _mm_mul_ps(_mm_xor_ps(dx, signBit), inv), ny = _mm_mul_ps(_mm_xor_ps(dy, signBit), inv);
        if constexpr (Pack8) {
            __m128i rgb = _mm_or_si128(encode8Simd(nx), _mm_or_si128(_mm_slli_epi32(encode8Simd(ny), 8),
                                                                     _mm_slli_epi32(encode8Simd(inv), 16)));
            _mm_storeu_si128(reinterpret_cast<__m128i*>(s.packed.data() + i), rgb);
        } else {
            _mm_storeu_ps(s.nx.data() + i, nx);
            _mm_storeu_ps(s.ny.data() + i, ny);
            _mm_storeu_ps(s.nz.data() + i, inv);
        }
    }
    normalsScalar<F, Pack8>(a, c, b, i, n, kx, ky, s);
}
#endif

template <HeightFilter F, bool Pack8, typename Real>
void normalsOfChunk(const Real* a, const Real* c, const Real* b, int n, Real kx, Real ky, bool simd,
                    ChunkScratch& s) {
#if defined(__SSE2__)
    if constexpr (std::is_same_v<Real, float>)
        if (simd) return normalsSimd<F, Pack8>(a, c, b, n, kx, ky, s);
#endif
    (void)simd;
    normalsScalar<F, Pack8>(a, c, b, 0, n, kx, ky, s);
}

// The output (48 MiB for 4096²) is far larger than any cache: ordinary stores would first read every line
// they write (read-for-ownership) and stall on it. Streaming stores write whole 16-byte blocks straight to
// memory; the unaligned head and tail go through memcpy. The caller fences once when its band is done.
inline void copyOut(std::uint8_t* dst, const std::uint8_t* src, std::size_t bytes, bool stream) {
#if defined(__SSE2__)
    if (stream) {
        std::size_t head = std::min(bytes, (16 - reinterpret_cast<std::uintptr_t>(dst) % 16) % 16);
        std::memcpy(dst, src, head);
        std::size_t i = head;
        for (; i + 16 <= bytes; i += 16)
            _mm_stream_si128(reinterpret_cast<__m128i*>(dst + i),
                             _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i)));
        std::memcpy(dst + i, src + i, bytes - i);
        return;
    }
#endif
    std::memcpy(dst, src, bytes);
}
inline void fenceStreamingStores() {
#if defined(__SSE2__)
    _mm_sfence();
#endif
}

static_assert(std::endian::native == std::endian::little, "the 8-bit store packs RGB little-endian");

// Eight 0x00BBGGRR pixels make 24 bytes: three little-endian 8-byte words, stored one by one (a 24-byte
// copy of a stack array would reload 16 bytes straddling two fresh stores and stall store forwarding).
// texel(i) gives pixel i's packed code.
template <typename Texel>
void interleave8(int n, std::uint8_t* rgb, Texel texel) {
    int i = 0;
    for (; i + 8 <= n; i += 8) {
        auto q = [&](int k) { return std::uint64_t(texel(i + k)); };
        const std::uint64_t w0 = q(0) | q(1) << 24 | q(2) << 48;
        const std::uint64_t w1 = q(2) >> 16 | q(3) << 8 | q(4) << 32 | q(5) << 56;
        const std::uint64_t w2 = q(5) >> 8 | q(6) << 16 | q(7) << 40;
        std::memcpy(rgb + 3 * i, &w0, 8);
        std::memcpy(rgb + 3 * i + 8, &w1, 8);
        std::memcpy(rgb + 3 * i + 16, &w2, 8);
    }
    for (; i < n; ++i) {
        const std::uint32_t code = texel(i);
        std::memcpy(rgb + 3 * i, &code, 3);
    }
}

// Writes one chunk of n normals (computed by normalsOfChunk<.., Pack8 = is 8-bit>) into RGB texels.
template <typename Out>
void storeChunk(ChunkScratch& s, int n, bool stream, Out* dst) {
    if constexpr (std::is_same_v<Out, std::uint8_t>) {
        interleave8(n, s.rgb.data(), [p = s.packed.data()](int i) { return p[i]; });
        copyOut(dst, s.rgb.data(), 3 * std::size_t(n), stream);
    } else {
        for (std::size_t i = 0; i < std::size_t(n); ++i) {
            if constexpr (std::is_same_v<Out, std::uint16_t>) {
                dst[3 * i] = encode16(s.nx[i]);
                dst[3 * i + 1] = encode16(s.ny[i]);
                dst[3 * i + 2] = encode16(s.nz[i]);
            } else {
                dst[3 * i] = s.nx[i];
                dst[3 * i + 1] = s.ny[i];
                dst[3 * i + 2] = s.nz[i];
            }
        }
    }
}

} // namespace wrinkle::h2n
