// Slide "Normal Mapping", the fast path for the lecture's own case (8-bit heights, central differences):
// each gradient is a pair of code differences in [-255, 255], so every normal such an image can have fits
// in a table of 511² packed texels (1 MiB, L2-resident) that is filled once and then looked up per texel.
// Internal to height_to_normal.cpp.
#pragma once

#include "core/cpu_features.h"
#include "core/height_to_normal_kernels.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#if WRINKLE_X86_DISPATCH
#include <immintrin.h>
#endif

namespace wrinkle::h2n {

class GradientTable {
  public:
    static constexpr int kReach = 255;
    static constexpr int kSide = 2 * kReach + 1;
    static_assert(kSide <= kChunk, "a table row is one chunk");

    // Filled by normalsOfChunk itself, one table row per chunk, so a looked-up texel has the bits the
    // kernel gives that texel.
    GradientTable(float kx, float ky, bool simd, ChunkScratch& s) : codes_(std::size_t(kSide) * kSide) {
        // Rows whose differences are dx = i - kReach across the chunk and dy = the table row's value.
        std::array<float, kSide + 2> above{}, centre{}, below{};
        for (int i = 0; i < kSide; ++i)
            centre[std::size_t(i) + 2] = centre[std::size_t(i)] + float(i - kReach);
        for (int dy = -kReach; dy <= kReach; ++dy) {
            above.fill(float(dy));
            normalsOfChunk<HeightFilter::Central, true>(above.data(), centre.data(), below.data(), kSide, kx,
                                                        ky, simd, s);
            std::copy_n(s.packed.begin(), kSide, codes_.begin() + std::ptrdiff_t(dy + kReach) * kSide);
        }
    }

    // a/c/b as for normalsOfChunk, over padded rows of 8-bit codes; writes n RGB texels to s.rgb. With
    // simd on a CPU with AVX2, eight texels per gather; otherwise (and for the tail) one by one.
    void lookUp(const std::uint8_t* a, const std::uint8_t* c, const std::uint8_t* b, int n, bool simd,
                ChunkScratch& s) const {
        const std::uint32_t* zero = codes_.data() + kReach * kSide + kReach; // dx = dy = 0
        int done = 0;
#if WRINKLE_X86_DISPATCH
        if (simd && cpuHasAvx2()) done = lookUpAvx2(a, c, b, n, zero, s.rgb.data());
#else
        (void)simd;
#endif
        lookUpPlain(a, c, b, done, n, zero, s);
    }

  private:
    // Out of line: inlined into the band loop it ran out of registers and spilled.
    [[gnu::noinline]] static void lookUpPlain(const std::uint8_t* a, const std::uint8_t* c,
                                              const std::uint8_t* b, int begin, int n,
                                              const std::uint32_t* zero, ChunkScratch& s) {
        for (int i = begin; i < n; ++i)
            s.packed[std::size_t(i)] =
                zero[(int(a[i + 1]) - int(b[i + 1])) * kSide + int(c[i + 2]) - int(c[i])];
        interleave8(n - begin, s.rgb.data() + 3 * begin,
                    [p = s.packed.data() + begin](int i) { return p[i]; });
    }

#if WRINKLE_X86_DISPATCH
    [[gnu::target("avx2")]] static __m256i codesAt(const std::uint8_t* p) { // eight 8-bit codes as int32
        return _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)));
    }
    // Returns how many texels it wrote (a multiple of 8). Each 16-byte store carries 4 texels (12 bytes) and
    // 4 bytes the next store overwrites; ChunkScratch::rgb has room for the last one's overrun.
    [[gnu::target("avx2")]] static int lookUpAvx2(const std::uint8_t* a, const std::uint8_t* c,
                                                  const std::uint8_t* b, int n, const std::uint32_t* zero,
                                                  std::uint8_t* rgb) {
        // Per 128-bit lane: four 0x00BBGGRR texels -> RGBRGBRGBRGB, then 4 bytes of zeros.
        const __m256i pack = _mm256_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1, //
                                              0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
        int i = 0;
        for (; i + 8 <= n; i += 8) {
            const __m256i dy = _mm256_sub_epi32(codesAt(a + i + 1), codesAt(b + i + 1));
            const __m256i dx = _mm256_sub_epi32(codesAt(c + i + 2), codesAt(c + i));
            const __m256i row = _mm256_sub_epi32(_mm256_slli_epi32(dy, 9), dy); // dy * 511
            const __m256i texels =
                _mm256_i32gather_epi32(reinterpret_cast<const int*>(zero), _mm256_add_epi32(row, dx), 4);
            const __m256i packed = _mm256_shuffle_epi8(texels, pack);
            _mm_storeu_si128(reinterpret_cast<__m128i*>(rgb + 3 * i), _mm256_castsi256_si128(packed));
            _mm_storeu_si128(reinterpret_cast<__m128i*>(rgb + 3 * i + 12),
                             _mm256_extracti128_si256(packed, 1));
        }
        return i;
    }
#endif

    std::vector<std::uint32_t> codes_;
};

} // namespace wrinkle::h2n
