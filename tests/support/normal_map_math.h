// Small helpers shared by the normal-map tests: angles between directions and decoded texels.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include <glm/glm.hpp>

#include "core/height_to_normal.h"
#include "core/image.h"

namespace wrinkle::test {

// The angle in radians between two directions (neither needs to be unit length). atan2 of the cross and
// dot products stays accurate for tiny angles, where acos of a dot product does not.
inline double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// A one-channel float image sampled from f(x, y) at texel indices: heights for the converters' tests.
template <typename F>
ImageF fieldOf(int w, int h, F f) {
    ImageF image(w, h, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) image.at(x, y) = float(f(double(x), double(y)));
    return image;
}

// Texel (x, y) of a normal map decoded the way the renderer decodes it (float maps hold n itself).
template <typename T>
glm::dvec3 decodeTexel(const Image<T>& map, int x, int y) {
    auto decode = [](T c) -> double {
        if constexpr (std::is_same_v<T, std::uint8_t>) return decodeNormal8(c);
        else if constexpr (std::is_same_v<T, std::uint16_t>) return decodeNormal16(c);
        else return double(c);
    };
    return {decode(map.at(x, y, 0)), decode(map.at(x, y, 1)), decode(map.at(x, y, 2))};
}

} // namespace wrinkle::test
