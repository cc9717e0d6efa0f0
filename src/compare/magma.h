// matplotlib's "magma" colour map in 8-bit sRGB: dark purple (0) through red to pale yellow (255), ordered
// so that lightness grows steadily. FLIP error maps are painted with it (compare/flip.h).
#pragma once

#include <cstdint>

namespace wrinkle::compare {

extern const std::uint8_t kMagma[256][3]; // [entry][r, g, b]

} // namespace wrinkle::compare
