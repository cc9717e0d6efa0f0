// Which green convention a tangent-space normal map was made in, from integrability (DESIGN.md "Normal-map
// texels": green is +Y, toward the image top, in the OpenGL / glTF convention; DirectX flips it).
//
// Under the right hypothesis the slopes (p, q) = (∂h/∂x, ∂h/∂r) are the gradient of a height field, so the
// curl ∂p/∂r − ∂q/∂x vanishes up to noise. Under the wrong one q changes sign and the curl becomes
// 2·∂²h/∂x∂r plus that noise. Writing a = ∂p/∂r and b = ∂q/∂x (q read as y-up), the y-up curl is a − b and
// the y-down curl a + b; the ratio of their RMS values is the confidence. A map without mixed second
// derivatives (flat, or separable: h = f(x) + g(r), ridges along an axis) has a ≈ b ≈ noise and a ratio
// near 1: nothing tells the conventions apart, and the verdict is "undecided".
#pragma once

#include <cstddef>
#include <optional>

#include "core/height_to_normal.h"
#include "normalmap/normal_field.h"

namespace wrinkle::normalmap {

// Two tests must pass before a convention is named; both have a reason of their own.
// - Size: with noise energy E in each hypothesis' curl and mixed-derivative energy M, the wrong hypothesis
//   leaves 4M + E and the right one E, so ratio² = 1 + 4M/E. Ratio 1.2 is a signal of 11 % of the noise
//   energy. Below it, a difference can come from the encoding rather than the surface: 8-bit rounding is not
//   quite the same in x and y, and flat and separable maps were measured at 1.000-1.03.
// - Chance: the map is cut into blocks of kCurlBlock² texels or more (at most ~16 per axis), each block votes
//   for the hypothesis with the smaller curl there, and the winner must lead by kCurlVoteSigmas standard
//   deviations of a fair coin (z = (wins − n/2) / (√n / 2)). Blocks are far enough apart for their noise to
//   be independent, which single texels of a JPEG or a filtered map are not; so the test holds for
//   correlated noise, and small maps (too few blocks) stay undecided.
// Measured (README): wrinkle's own maps 6-22, ambientCG Chip005's baked NormalGL 1.47 (a real bake keeps
// much non-integrable detail), so a threshold near 2 would miss real bakes.
inline constexpr double kDecisiveCurlRatio = 1.2;
inline constexpr int kCurlBlock = 8;
inline constexpr double kCurlVoteSigmas = 3.0;
// Stencils touching a texel steeper than this (78°) are skipped: slopes there are huge and noisy, and a few
// of them would outweigh the whole map.
inline constexpr float kMinCurlZ = 0.2f;

struct CurlEvidence {
    double rmsYUp = 0.0, rmsYDown = 0.0; // RMS curl under each hypothesis, per texel²
    double ratio = 1.0;                  // the larger over the smaller (1 when both vanish)
    std::size_t samples = 0;             // interior texels whose stencils were used
    int blocks = 0, blocksYUp = 0;       // blocks that voted, and those that voted y-up
    double voteSigmas = 0.0;             // the winner's lead in standard deviations of a fair coin
    std::optional<GreenAxis> verdict;    // none: undecided
};
CurlEvidence curlEvidence(const NormalField& field);

// The second opinion: integrate the slopes under each hypothesis (normalmap/integrate.h), rebuild normals
// from those heights with height2normal's central differences, and measure how far they are from the map.
// Only the integrable part of the slopes survives integration, so the wrong hypothesis reproduces the map
// worse wherever its curl was large.
struct ReintegrationEvidence {
    double meanDegreesYUp = 0.0, meanDegreesYDown = 0.0;
    std::optional<GreenAxis> better; // none when the two are within 5 % of each other
};
ReintegrationEvidence reintegrationEvidence(const NormalField& field, BorderWrap wrap, int threads = 0);

} // namespace wrinkle::normalmap
