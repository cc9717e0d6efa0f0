// LDR-FLIP's colour spaces and per-pixel steps (Andersson et al. 2020, sections 3.1-3.2): sRGB -> linear
// RGB -> XYZ -> YCxCz, where the contrast-sensitivity filters apply (YCxCz is CIELab without its cube
// root, so filtering there is linear), and back through linear RGB to Hunt-adjusted CIELab for the HyAB
// distance. Constants and float arithmetic as in NVIDIA's reference, so that the two agree closely; each
// step works on one float or on W lanes (compare/flip_math.h). Internal to compare (flip.cpp).
#pragma once

#include "compare/flip_math.h"

#include <cmath>

namespace wrinkle::compare::flip {

template <typename T>
struct Triple {
    T x, y, z;
};
using Colour = Triple<float>;

// D65 white, the reference illuminant of CIELab and YCxCz.
inline constexpr Colour kD65{0.950428545f, 1.000000000f, 1.088900371f};
inline constexpr Colour kInverseD65{1.052156925f, 1.000000000f, 0.918357670f};

inline float srgbToLinear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

template <typename T>
WRINKLE_LANE_INLINE Triple<T> linearRgbToXyz(Triple<T> c) { // sRGB primaries, D65
    return {(10135552.0f / 24577794.0f) * c.x + (8788810.0f / 24577794.0f) * c.y +
                (4435075.0f / 24577794.0f) * c.z,
            (2613072.0f / 12288897.0f) * c.x + (8788810.0f / 12288897.0f) * c.y +
                (887015.0f / 12288897.0f) * c.z,
            (1425312.0f / 73733382.0f) * c.x + (8788810.0f / 73733382.0f) * c.y +
                (70074185.0f / 73733382.0f) * c.z};
}

template <typename T>
WRINKLE_LANE_INLINE Triple<T> xyzToLinearRgb(Triple<T> c) {
    return {3.241003275f * c.x - 1.537398934f * c.y - 0.498615861f * c.z,
            -0.969224334f * c.x + 1.875930071f * c.y + 0.041554224f * c.z,
            0.055639423f * c.x - 0.204011202f * c.y + 1.057148933f * c.z};
}

template <typename T>
WRINKLE_LANE_INLINE Triple<T> xyzToYCxCz(Triple<T> c) {
    c = {c.x * kInverseD65.x, c.y * kInverseD65.y, c.z * kInverseD65.z};
    return {116.0f * c.y - 16.0f, 500.0f * (c.x - c.y), 200.0f * (c.y - c.z)};
}

template <typename T>
WRINKLE_LANE_INLINE Triple<T> yCxCzToXyz(Triple<T> c) {
    const T y = (c.x + 16.0f) / 116.0f;
    return {(y + c.y / 500.0f) * kD65.x, y * kD65.y, (y - c.z / 200.0f) * kD65.z};
}

template <typename T>
WRINKLE_LANE_INLINE T labCompand(T t) { // CIELab's cube root, linear near black
    constexpr float delta = 6.0f / 29.0f;
    return choose(t > delta * delta * delta, cubeRoot(t), t * (1.0f / (3.0f * delta * delta)) + 4.0f / 29.0f);
}

template <typename T>
WRINKLE_LANE_INLINE Triple<T> xyzToLab(Triple<T> c) {
    const T fx = labCompand(c.x * kInverseD65.x), fy = labCompand(c.y * kInverseD65.y),
            fz = labCompand(c.z * kInverseD65.z);
    return {116.0f * fy - 16.0f, 500.0f * (fx - fy), 200.0f * (fy - fz)};
}

// The Hunt effect (colourfulness grows with luminance): chroma scaled by 0.01 L.
template <typename T>
WRINKLE_LANE_INLINE Triple<T> huntAdjust(Triple<T> lab) {
    return {lab.x, 0.01f * lab.x * lab.y, 0.01f * lab.x * lab.z};
}

// HyAB (Abasi et al. 2020): city-block in lightness plus Euclidean in chroma, better than ΔE for large
// differences.
template <typename T>
WRINKLE_LANE_INLINE T hyab(Triple<T> a, Triple<T> b) {
    return magnitude(a.x - b.x) + squareRoot((a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

// A filtered YCxCz colour as Hunt-adjusted CIELab, clamped to the sRGB gamut first: the filters can carry
// a colour outside it.
template <typename T>
WRINKLE_LANE_INLINE Triple<T> filteredToHuntLab(Triple<T> yCxCz) {
    Triple<T> rgb = xyzToLinearRgb(yCxCzToXyz(yCxCz));
    rgb = {clamp01(rgb.x), clamp01(rgb.y), clamp01(rgb.z)};
    return huntAdjust(xyzToLab(linearRgbToXyz(rgb)));
}

} // namespace wrinkle::compare::flip
