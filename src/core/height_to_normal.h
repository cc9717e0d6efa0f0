// Slide "Normal Mapping": convert a height map to a normal map — per texel a gradient by central
// differences (or Sobel / Scharr), the normal normalize(−dh/dx, −dh/dy, 1), range-compressed into texels.
//
// Conventions (../shared/DESIGN.md):
// - Strength is the height of white above black measured in texel widths: a height difference of 1.0
//   (black → white for 8/16-bit files, 1.0 for float files) across one texel, at strength 1, tilts 45°.
//   So `strength = 255` makes a ramp that rises one 8-bit step per texel tilt 45°.
// - Image rows grow downward; +Y (green) points toward the top of the image (OpenGL / glTF, "y-up").
//   GreenAxis::YDown flips green (DirectX).
// - Encoding: 8-bit c = round((n + 1) · 127.5), 16-bit c = round((n + 1) · 32767.5) (the slide's
//   (N+1.0)*255.0 overflows 8 bits); float outputs store n itself. Decoding is the exact inverse the
//   shaders use: n = (c / max) · 2 − 1.
// - Every filter is scaled so that a linear ramp gives the same slope whatever the filter.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>

#include <glm/glm.hpp>

#include "core/image.h"

namespace wrinkle {

enum class HeightFilter { Central, Sobel, Scharr };
enum class BorderWrap { Repeat, Clamp };
enum class GreenAxis { YUp, YDown }; // YUp: OpenGL / glTF; YDown: DirectX
// 8-bit heights under the central filter can only make 511 x 511 gradients; Auto encodes each of them once
// and looks texels up when the image is large enough to repay it. Every choice gives the same bits (tested).
enum class GradientLookup { Auto, Always, Never };

// The one default for "how tall white stands above black, in texels" everywhere wrinkle takes it:
// `height2normal --strength`, `render --height-strength` (bump mapping from the same map) and the
// procedural patterns. With one default, baking a map and bump mapping from it agree out of the box.
constexpr float kDefaultHeightStrength = 4.0f;

struct HeightToNormalOptions {
    float strength = kDefaultHeightStrength; // height of white above black, in texels; in (0, kMaxStrength]
    HeightFilter filter = HeightFilter::Central;
    BorderWrap wrap = BorderWrap::Repeat;
    GreenAxis green = GreenAxis::YUp;
    bool invert = false; // depth maps: white = deep
    int channel = 0;     // which channel of the height image holds the height
    int threads = 0;     // 0 = one per hardware thread
    bool simd = true;    // false: the plain scalar loops only (tests check both give the same bits)
    GradientLookup lookup = GradientLookup::Auto;
};

inline constexpr float kMaxStrength = 1.0e6f;

// Filter taps: d/dx = side·(row above) + centre·(this row) + side·(row below), each of h[x+1] − h[x−1];
// dividing by 2·(2·side + centre) gives a unit ramp slope 1 whatever the filter. Public because the inverse,
// normalmap/integrate.h, divides by exactly this operator.
struct FilterTaps {
    int side;
    int centre;
};
constexpr FilterTaps filterTaps(HeightFilter filter) {
    switch (filter) {
    case HeightFilter::Sobel: return {1, 2};
    case HeightFilter::Scharr: return {3, 10};
    case HeightFilter::Central: break;
    }
    return {0, 1};
}
constexpr double filterNormaliser(HeightFilter filter) {
    return 2.0 * (2.0 * filterTaps(filter).side + filterTaps(filter).centre);
}

// Whether heightToNormal<In, Out> looks texels up in the table of all 511² gradients: 8-bit heights in and
// 8-bit texels out under the central filter, with lookup Always, or Auto on at least two texels per entry.
template <typename In, typename Out>
constexpr bool usesGradientTable(int width, int height, const HeightToNormalOptions& options) {
    constexpr std::size_t kEntries = 511 * 511;
    if constexpr (!std::is_same_v<In, std::uint8_t> || !std::is_same_v<Out, std::uint8_t>) return false;
    if (options.filter != HeightFilter::Central || options.lookup == GradientLookup::Never) return false;
    return options.lookup == GradientLookup::Always ||
           std::size_t(width) * std::size_t(height) >= 2 * kEntries;
}

// Fills `normal` with a 3-channel (RGB = XYZ) normal map of the same size as `height`. `normal` is
// reused when it already has that shape (no allocation). Integer heights are read as c / max, float
// heights as they are. Throws wrinkle::Error on an empty image, a bad channel or strength, or a
// non-finite float height (the message names the first such texel). Instantiated for In, Out in
// {uint8, uint16, float}.
template <typename In, typename Out>
void heightToNormal(const Image<In>& height, Image<Out>& normal, const HeightToNormalOptions& options);

template <typename Out, typename In>
Image<Out> heightToNormal(const Image<In>& height, const HeightToNormalOptions& options) {
    Image<Out> normal;
    heightToNormal(height, normal, options);
    return normal;
}

// The per-texel gradient each filter takes, in height units per texel (before strength), at (x, y)
// with +y toward the top of the image. The reference the fast kernel is tested against.
glm::dvec2 referenceGradient(const ImageF& height, int x, int y, HeightFilter filter, BorderWrap wrap,
                             int channel = 0);

// Range compression. encode*(decode*(c)) == c for every code.
std::uint8_t encodeNormal8(float n);
std::uint16_t encodeNormal16(float n);
inline float decodeNormal8(std::uint8_t c) { return float(c) / 255.0f * 2.0f - 1.0f; }
inline float decodeNormal16(std::uint16_t c) { return float(c) / 65535.0f * 2.0f - 1.0f; }

// The worst angle (radians) between a unit normal and its decoded code, when each component is off by
// at most half a step: asin(√3 · step / 2) with step = 2 / (2^bits − 1), reached when the three errors
// are equal in size and the error vector is perpendicular to n.
double worstQuantisationAngle(int bits);

std::string toString(HeightFilter filter);
std::string toString(BorderWrap wrap);
std::string toString(GreenAxis green);

} // namespace wrinkle
