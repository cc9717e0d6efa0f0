#include "core/texture_sampling.h"

#include <cmath>

#include "core/srgb.h"

namespace wrinkle {
namespace {

int wrap(int i, int size, bool clampToEdge) {
    if (clampToEdge) return i < 0 ? 0 : (i >= size ? size - 1 : i);
    int r = i % size;
    return r < 0 ? r + size : r;
}

glm::vec4 texel(const Image8& image, int x, int y, bool srgb) {
    glm::vec4 c;
    for (int k = 0; k < 4; ++k) c[k] = float(image.at(x, y, k)) / 255.0f;
    if (srgb) c = glm::vec4(srgbDecode(glm::vec3(c)), c.a);
    return c;
}

} // namespace

glm::vec4 sampleBilinear(const Image8& image, glm::vec2 uv, bool clampToEdge, bool srgb) {
    float fx = uv.x * float(image.width) - 0.5f;
    float fy = uv.y * float(image.height) - 0.5f;
    float x0f = std::floor(fx), y0f = std::floor(fy);
    float ax = fx - x0f, ay = fy - y0f;
    int x0 = int(x0f), y0 = int(y0f);
    int xa = wrap(x0, image.width, clampToEdge), xb = wrap(x0 + 1, image.width, clampToEdge);
    int ya = wrap(y0, image.height, clampToEdge), yb = wrap(y0 + 1, image.height, clampToEdge);
    glm::vec4 top = glm::mix(texel(image, xa, ya, srgb), texel(image, xb, ya, srgb), ax);
    glm::vec4 bottom = glm::mix(texel(image, xa, yb, srgb), texel(image, xb, yb, srgb), ax);
    return glm::mix(top, bottom, ay);
}

} // namespace wrinkle
