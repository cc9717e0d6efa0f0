// The box filter that turns a supersampled image into the reference of its 1x frame (the parallax oracle's
// rays, the specular anti-aliasing tests' 16x16 GPU renders).
#pragma once

#include "core/image.h"

namespace wrinkle::test {

// Box filter of `factor` x `factor` pixels (linear light; every channel averaged alike).
inline ImageF boxDownsample(const ImageF& image, int factor) {
    ImageF out(image.width / factor, image.height / factor, image.channels, 0.0f);
    const float weight = 1.0f / float(factor * factor);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < image.channels; ++c) out.at(x / factor, y / factor, c) += weight * image.at(x, y, c);
    return out;
}

} // namespace wrinkle::test
