// Does a normal map tile, i.e. do its edges wrap continuously? The step across the wrap seam (last column to
// first, bottom row to top) is compared with two references measured on the same map: the step between
// neighbouring texels (what a continuous seam looks like) and the step between texels a quarter, a third and
// half the map apart (what unrelated edges look like). `normal2height` notes when --wrap repeat meets a map
// whose edges do not wrap (integrate.h).
#pragma once

#include <optional>

#include "normalmap/normal_field.h"

namespace wrinkle::normalmap {

// An axis whose unrelated texels differ by less than this many times the neighbour step is noise-like: any
// seam looks continuous there, so it says nothing.
inline constexpr double kMinTilingContrast = 2.0;

struct AxisSeam {
    double seam = 0.0;      // mean |Δn|² across the wrap seam, over the mean |Δn|² between neighbours
    double unrelated = 0.0; // mean |Δn|² between texels 1/4, 1/3 and 1/2 of the map apart, over the same
    std::optional<bool> continuous; // none: too small or noise-like
};
struct TilingEvidence {
    AxisSeam x, y;
    std::optional<bool> tiles; // both decided axes continuous (none: no axis decided)
};
// A seam counts as continuous when it is nearer (in ratio) to the neighbour step than to the unrelated step:
// seam < √unrelated.
TilingEvidence tilingEvidence(const NormalField& field);

} // namespace wrinkle::normalmap
