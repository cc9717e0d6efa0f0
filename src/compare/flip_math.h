// Cube root and powers without calls into libm, for FLIP's per-pixel step (flip.cpp), on a float or on W
// lanes of floats (core/simd_lanes.h) by the same code: the same bits on every CPU and libm, within a few
// ulp of the correctly rounded result (the tests bound what that does to FLIP). Also the handful of
// lane-wise operations that code needs. Internal to compare.
#pragma once

#include "core/simd_lanes.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

namespace wrinkle::compare::flip {

// The int32 type with one element per element of T (float: std::int32_t; W floats: W int32s).
template <typename T>
using IntOf = std::conditional_t<std::is_same_v<T, float>, std::int32_t, decltype(T{} < T{})>;

template <typename T, typename Mask>
WRINKLE_LANE_INLINE T choose(Mask mask, T yes, T no) {
    if constexpr (std::is_same_v<T, float>)
        return mask ? yes : no;
    else
        return lanes::select(mask, yes, no);
}
template <typename T>
WRINKLE_LANE_INLINE T larger(T a, T b) {
    return choose(a > b, a, b);
}
template <typename T>
WRINKLE_LANE_INLINE T clamp01(T v) {
    return choose(v < 0.0f, T{}, choose(v > 1.0f, T{} + 1.0f, v));
}
template <typename T>
WRINKLE_LANE_INLINE T magnitude(T v) {
    if constexpr (std::is_same_v<T, float>)
        return std::fabs(v);
    else
        return lanes::absolute(v);
}
template <typename T>
WRINKLE_LANE_INLINE T squareRoot(T v) {
    if constexpr (std::is_same_v<T, float>) {
        return std::sqrt(v);
    } else {
        for (int i = 0; i < int(sizeof(T) / sizeof(float)); ++i)
            v[i] = std::sqrt(v[i]); // one vsqrtps
        return v;
    }
}
template <typename T>
WRINKLE_LANE_INLINE IntOf<T> bitsOf(T v) {
    if constexpr (std::is_same_v<T, float>)
        return std::bit_cast<std::int32_t>(v);
    else
        return IntOf<T>(v);
}
template <typename T>
WRINKLE_LANE_INLINE T fromBits(IntOf<T> bits) {
    if constexpr (std::is_same_v<T, float>)
        return std::bit_cast<float>(bits);
    else
        return T(bits);
}
template <typename T>
WRINKLE_LANE_INLINE IntOf<T> truncated(T v) { // toward zero, as a float-to-int conversion does
    if constexpr (std::is_same_v<T, float>)
        return std::int32_t(v);
    else
        return __builtin_convertvector(v, IntOf<T>);
}
template <typename T>
WRINKLE_LANE_INLINE T toFloat(IntOf<T> v) {
    if constexpr (std::is_same_v<T, float>)
        return float(v);
    else
        return __builtin_convertvector(v, T);
}

// x^(1/3) for x >= 0 (FLIP takes it of XYZ over white above (6/29)^3): a guess from the bits (a third of
// the exponent, Kahan's constant), then three Newton steps (each squares the relative error:
// 3e-2 -> 1e-3 -> 1e-6 -> float's limit).
template <typename T>
WRINKLE_LANE_INLINE T cubeRoot(T x) {
    T y = fromBits<T>(truncated(toFloat<T>(bitsOf(x)) * (1.0f / 3.0f)) + 709921077);
    for (int i = 0; i < 3; ++i)
        y = (2.0f / 3.0f) * y + (1.0f / 3.0f) * x / (y * y);
    return y;
}

// log2(x) for normal x > 0: the exponent from the bits, taken so that the mantissa m falls in
// [sqrt(1/2), sqrt(2)), then log(m) = 2 atanh(s), s = (m - 1) / (m + 1), |s| < 0.172: five odd terms of
// the series leave an error under 1e-9.
template <typename T>
WRINKLE_LANE_INLINE T log2Positive(T x) {
    const IntOf<T> bits = bitsOf(x);
    const IntOf<T> exponent = (bits - 0x3f3504f3) >> 23; // 0x3f3504f3: the bits of sqrt(1/2)
    const T m = fromBits<T>(bits - exponent * (1 << 23));
    const T s = (m - 1.0f) / (m + 1.0f), s2 = s * s;
    const T series = s * (2.0f + s2 * (2.0f / 3 + s2 * (2.0f / 5 + s2 * (2.0f / 7 + s2 * (2.0f / 9)))));
    return toFloat<T>(exponent) + series * 1.44269504088896341f; // log(m) / log(2)
}

// 2^x for x < 127: the nearest integer n into the exponent bits, 2^f for f = x - n in [-1/2, 1/2] by the
// Taylor series of e^(f ln 2) to the 7th power (error 5e-9). Below -126 it gives 2^-126 (1e-38), float's
// smallest normal number: FLIP's errors are never that small.
template <typename T>
WRINKLE_LANE_INLINE T exp2Bounded(T x) {
    x = larger(x, T{} - 126.0f);
    const IntOf<T> n = truncated(x + choose(x >= 0.0f, T{} + 0.5f, T{} - 0.5f)); // nearest
    const T g = (x - toFloat<T>(n)) * 0.693147180559945309f;
    const T p =
        1.0f +
        g * (1.0f +
             g * (1.0f / 2 + g * (1.0f / 6 + g * (1.0f / 24 +
                                                  g * (1.0f / 120 + g * (1.0f / 720 + g * (1.0f / 5040)))))));
    return fromBits<T>(bitsOf(p) + n * (1 << 23));
}

// base^exponent for base >= 0 and exponent >= 0 as std::pow gives it there, 0^0 = 1 and 0^e = 0 for e > 0
// included (2^0 is exactly 1 above).
template <typename T>
WRINKLE_LANE_INLINE T powNonNegative(T base, T exponent) {
    const T result = exp2Bounded(exponent * log2Positive(larger(base, T{} + 1.17549435e-38f)));
    return choose(base > 0.0f, result, choose(exponent == 0.0f, T{} + 1.0f, T{}));
}

} // namespace wrinkle::compare::flip
