// SIMD lanes for the tangent builder's passes and compare's FLIP: GCC/Clang vector types of W floats,
// W = 4 (baseline SSE2, or any target) or 8 (AVX2), and the few shuffles the passes need.
// Code written on them compiles for every width; the passes instantiate it inside functions compiled
// for the wider targets and pick one at run time. Everything here is always_inline, so no out-of-line
// copy built for one target can be linked into another.
#pragma once

#include <cstdint>
#include <cstring>

// Vector types wider than the baseline ISA in baseline-compiled templates: GCC warns that their ABI
// differs from AVX code. None crosses a call boundary: every function taking or returning a vector by
// value is WRINKLE_LANE_INLINE, inlined even at -O0, and lambdas never do (a lambda is an ordinary
// call at -O0, compiled for the baseline: an 8-lane result returned from it reached AVX2 code as garbage).
#pragma GCC diagnostic ignored "-Wpsabi"

#define WRINKLE_LANE_INLINE [[gnu::always_inline]] inline
// The same for a lambda (after its parameters): forced inline, its body compiles for its caller's target.
#define WRINKLE_LANE_LAMBDA __attribute__((always_inline))

namespace wrinkle::lanes {

// Spelled out per width: GCC drops vector_size on a dependent size.
template <int W>
struct Lanes;
template <>
struct Lanes<4> {
    typedef float F __attribute__((vector_size(16)));
    typedef std::int32_t I __attribute__((vector_size(16)));
    typedef std::uint32_t U __attribute__((vector_size(16)));
};
template <>
struct Lanes<8> {
    typedef float F __attribute__((vector_size(32)));
    typedef std::int32_t I __attribute__((vector_size(32)));
    typedef std::uint32_t U __attribute__((vector_size(32)));
};

using Float4 = Lanes<4>::F;

template <typename F, typename I>
WRINKLE_LANE_INLINE F bitsAnd(F x, I mask) {
    return F(I(x) & mask);
}
template <typename F>
WRINKLE_LANE_INLINE F absolute(F x) {
    using I = decltype(x < x);
    return F(I(x) & 0x7fffffff);
}
template <typename F>
WRINKLE_LANE_INLINE F signOf(F x) { // +1 or -1 by the sign bit (copysign(1, x))
    using I = decltype(x < x);
    return F((I(x) & std::int32_t(0x80000000u)) | 0x3f800000);
}
template <typename F>
WRINKLE_LANE_INLINE F dot3(const F (&u)[3], const F (&v)[3]) {
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}
template <typename F, typename I>
WRINKLE_LANE_INLINE F select(I mask, F yes, F no) {
    return F((I(yes) & mask) | (I(no) & ~mask));
}

// W lanes from W / 4 loads of 4 floats: quarter q of the result is the 16 bytes at at[q].
template <int W>
WRINKLE_LANE_INLINE typename Lanes<W>::F loadQuarters(const char* const (&at)[W / 4]) {
    Float4 q[W / 4];
    for (int i = 0; i < W / 4; ++i)
        std::memcpy(&q[i], at[i], 16);
    if constexpr (W == 4) return q[0];
    // Joined in registers: quarters written to memory and read back as one would stall store forwarding.
    else
        return __builtin_shufflevector(q[0], q[1], 0, 1, 2, 3, 4, 5, 6, 7);
}

// The 16 bytes of quarter q.
template <typename F>
WRINKLE_LANE_INLINE void storeQuarter(const F& v, int q, void* to) {
    std::memcpy(to, reinterpret_cast<const char*>(&v) + 16 * q, 16);
}

// The 4x4 transpose of four W-lane rows within each 128-bit quarter (unpack, then shuffle): out[c] holds
// element c of each row in each quarter. Turns vertices loaded by loadQuarters (rows) into attributes
// (lanes), and lanes of sums back into sums.
template <int W>
WRINKLE_LANE_INLINE void transposeQuads(const typename Lanes<W>::F (&in)[4], typename Lanes<W>::F (&out)[4]) {
    // __builtin_shufflevector (constant indices) is spelled alike by GCC >= 12 and clang, which the fuzz
    // build uses; GCC's __builtin_shuffle (an index vector) is not in clang.
    if constexpr (W == 4) {
        auto a = __builtin_shufflevector(in[0], in[1], 0, 4, 1, 5), b = __builtin_shufflevector(in[0], in[1], 2, 6, 3, 7);
        auto c = __builtin_shufflevector(in[2], in[3], 0, 4, 1, 5), d = __builtin_shufflevector(in[2], in[3], 2, 6, 3, 7);
        out[0] = __builtin_shufflevector(a, c, 0, 1, 4, 5), out[1] = __builtin_shufflevector(a, c, 2, 3, 6, 7);
        out[2] = __builtin_shufflevector(b, d, 0, 1, 4, 5), out[3] = __builtin_shufflevector(b, d, 2, 3, 6, 7);
    } else {
        auto a = __builtin_shufflevector(in[0], in[1], 0, 8, 1, 9, 4, 12, 5, 13);
        auto b = __builtin_shufflevector(in[0], in[1], 2, 10, 3, 11, 6, 14, 7, 15);
        auto c = __builtin_shufflevector(in[2], in[3], 0, 8, 1, 9, 4, 12, 5, 13);
        auto d = __builtin_shufflevector(in[2], in[3], 2, 10, 3, 11, 6, 14, 7, 15);
        out[0] = __builtin_shufflevector(a, c, 0, 1, 8, 9, 4, 5, 12, 13);
        out[1] = __builtin_shufflevector(a, c, 2, 3, 10, 11, 6, 7, 14, 15);
        out[2] = __builtin_shufflevector(b, d, 0, 1, 8, 9, 4, 5, 12, 13);
        out[3] = __builtin_shufflevector(b, d, 2, 3, 10, 11, 6, 7, 14, 15);
    }
}

// Four W-lane rows (x, y, z, w) to W four-float vectors, one per lane: out[l] = (x[l], y[l], z[l], w[l]).
template <int W>
WRINKLE_LANE_INLINE void transposeToFours(const typename Lanes<W>::F (&rows)[4], Float4* out) {
    typename Lanes<W>::F fours[4];
    transposeQuads<W>(rows, fours);
    for (int q = 0; q < W / 4; ++q)
        for (int r = 0; r < 4; ++r)
            storeQuarter(fours[r], q, &out[4 * q + r]);
}

inline constexpr float kLanePi = 3.14159265358979f;

// atan2(y, x) for y > 0 within 1e-5 rad (Abramowitz & Stegun 4.4.49 on [0, 1], unfolded by symmetry).
template <typename F>
WRINKLE_LANE_INLINE F approximateAtan2(F y, F x) {
    F ax = absolute(x);
    F spread = absolute(ax - y);
    F r = (ax + y - spread) / (ax + y + spread); // min / max
    F r2 = r * r;
    F a = r * (0.9998660f + r2 * (-0.3302995f + r2 * (0.1801410f + r2 * (-0.0851330f + r2 * 0.0208351f))));
    a = 0.25f * kLanePi + signOf(y - ax) * (0.25f * kLanePi - a); // y > |x|: pi/2 - a
    return 0.5f * kLanePi + signOf(x) * (a - 0.5f * kLanePi);     // x < 0: pi - a
}

// 1 / sqrt(x) within 5e-6 relative for normal positive floats: the bit-pattern estimate and two Newton
// steps (Lomont 2003, "Fast inverse square root"). x below FLT_MIN (a triangle of 1e-19 area) gets a
// rougher, still finite and positive, weight.
template <typename F>
WRINKLE_LANE_INLINE F approximateInverseSqrt(F x) {
    using U = typename Lanes<sizeof(F) / 4>::U; // unsigned: a degenerate lane's -NaN must not overflow
    F y = F(0x5f375a86u - (U(x) >> 1));
    y *= 1.5f - 0.5f * x * y * y;
    return y * (1.5f - 0.5f * x * y * y);
}

} // namespace wrinkle::lanes
