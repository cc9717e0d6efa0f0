// Pictures of a difference: a heat map of the per-pixel error and an expected | actual | diff strip.
#pragma once

#include "core/image.h"

namespace wrinkle::compare {

// Black where the images agree, through blue, magenta and red to yellow at `fullScale` 8-bit steps of
// the largest channel difference (a pixel that differs at all is never black). RGBA8.
Image8 heatMap(const Image8& expected, const Image8& actual, double fullScale = 32.0);

// expected | actual | diff side by side with a 4-pixel gap. RGBA8.
Image8 sideBySide(const Image8& expected, const Image8& actual, const Image8& diff);

} // namespace wrinkle::compare
