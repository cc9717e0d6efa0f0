// IEC 61966-2-1 sRGB transfer function.
#include "core/srgb.h"

#include <cmath>

namespace wrinkle {

float srgbEncode(float linear) {
    float x = glm::clamp(linear, 0.0f, 1.0f);
    return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float srgbDecode(float encoded) {
    float c = glm::clamp(encoded, 0.0f, 1.0f);
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

glm::vec3 srgbEncode(glm::vec3 linear) {
    return {srgbEncode(linear.r), srgbEncode(linear.g), srgbEncode(linear.b)};
}
glm::vec3 srgbDecode(glm::vec3 encoded) {
    return {srgbDecode(encoded.r), srgbDecode(encoded.g), srgbDecode(encoded.b)};
}

std::uint8_t toUnorm8(float value) {
    if (!(value > 0.0f)) return 0; // also NaN
    return std::uint8_t(std::lround(glm::min(value, 1.0f) * 255.0f));
}

Image8 encodeSrgb8(const ImageF& linear) {
    Image8 out(linear.width, linear.height, linear.channels);
    for (std::size_t i = 0; i < linear.pixels.size(); ++i) {
        bool alpha = i % std::size_t(linear.channels) == 3;
        out.pixels[i] = toUnorm8(alpha ? linear.pixels[i] : srgbEncode(linear.pixels[i]));
    }
    return out;
}

} // namespace wrinkle
