// Slide "Normal Mapping" inverted: heights from a normal map's slopes, by least squares. Tiling maps:
// Frankot & Chellappa, "A method for enforcing integrability in shape from shading algorithms" (1988), in
// the Fourier domain. Non-tiling maps: the same least squares in the cosine basis, which is a Poisson solve
// with Neumann boundaries diagonalised by the DCT (Simchony, Chellappa & Shao 1990).
//
// Each solver divides by the symbol of the very operator that made the slopes, so it is the exact inverse of
// `height2normal`: central differences (or Sobel / Scharr) with wrap = repeat are diagonal in the Fourier
// basis; with wrap = clamp the border texel repeats outward, which is the half-sample mirror image a DCT-II
// assumes, so the same operators are diagonal in cosines (a cosine's central difference is a sine of the
// same frequency: slopes along x expand in DST-II × DCT-II, heights in DCT-II × DCT-II). `Exact` divides by
// the true derivative iω instead, for maps baked from geometry. Only what the operator cannot see is lost:
// the mean height, and for central differences on a tiling map the three Nyquist checkerboards.
#pragma once

#include <string>

#include "core/height_to_normal.h"
#include "core/image.h"
#include "normalmap/normal_field.h"

namespace wrinkle::normalmap {

// The derivative the slopes were taken with: one of height2normal's filters, or the true derivative.
enum class SlopeModel { Central, Sobel, Scharr, Exact };

struct IntegrateOptions {
    BorderWrap wrap = BorderWrap::Repeat; // Repeat: Fourier (the map tiles); Clamp: cosine basis
    SlopeModel model = SlopeModel::Central;
    int threads = 0; // 0 = one per hardware thread
};

// Heights in texels (one texel of height per unit of slope per texel), mean zero, whose slopes under the
// model fit `slopes` best in the least-squares sense. Throws wrinkle::Error for an empty or inconsistent
// field or a non-finite slope.
ImageF integrateSlopes(const SlopeField& slopes, const IntegrateOptions& options);

// The RMS height error (texels) per unit of white slope noise: noise of standard deviation σ in each slope
// component of each texel leaves σ · heightNoiseGain(...) of RMS height error after integration, exactly
// σ · sqrt(mean over the basis of 1 / |S(ω)|²), the mean height's mode and null modes left out.
double heightNoiseGain(int width, int height, const IntegrateOptions& options);

SlopeModel slopeModelOf(HeightFilter filter);
std::string toString(SlopeModel model);

} // namespace wrinkle::normalmap
