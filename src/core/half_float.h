// IEEE 754 binary16 <-> float without a dependency: R16_SFLOAT height textures (and their mips) on devices
// that cannot filter R32_SFLOAT, and the readback of LinearHalf render targets.
#pragma once

#include <cstdint>

namespace wrinkle {

// Round to nearest even; values beyond the largest finite half clamp to it (heights and mips are in [0, 1]).
std::uint16_t floatToHalf(float value);
float halfToFloat(std::uint16_t half);

} // namespace wrinkle
