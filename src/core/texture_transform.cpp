// KHR_texture_transform: the uv map and the normal texture's frame (see texture_transform.h).
#include "core/texture_transform.h"

#include <cmath>

namespace wrinkle {

void TextureTransform::rows(glm::vec3& u, glm::vec3& v) const {
    const float c = std::cos(rotation), s = std::sin(rotation);
    u = glm::vec3(c * scale.x, s * scale.y, offset.x);
    v = glm::vec3(-s * scale.x, c * scale.y, offset.y);
}

glm::vec2 TextureTransform::apply(glm::vec2 uv) const {
    glm::vec3 u, v;
    rows(u, v);
    const glm::vec3 p(uv, 1.0f);
    return {glm::dot(u, p), glm::dot(v, p)};
}

glm::mat2 TextureTransform::normalFrame() const {
    if (!(std::abs(scale.x) > 1e-12f && std::abs(scale.y) > 1e-12f)) return glm::mat2(1.0f); // uvs collapse: no frame
    const float c = std::cos(rotation), s = std::sin(rotation);
    // dP/du' = dP/du du/du' + dP/dv dv/du': the first column of the inverse linear part, (c / sx, s / sy) in
    // (u, v); the glTF bitangent points to -v, so in (T, B) that is (c / sx, -s / sy).
    const glm::vec2 t = glm::normalize(glm::vec2(c / scale.x, -s / scale.y));
    const float handedness = scale.x * scale.y < 0.0f ? -1.0f : 1.0f;
    const glm::vec2 b = glm::vec2(-t.y, t.x) * handedness;
    return glm::mat2(t, b);
}

} // namespace wrinkle
