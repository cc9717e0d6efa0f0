// Slides "Space Transform Matrix" and "UVW to Object Space Matrix" (see tangent_space.h for the convention).
#include "core/tangent_space.h"

namespace wrinkle {

glm::mat4 triM(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 n) {
    return glm::mat4(glm::vec4(p1 - p0, 0.0f), glm::vec4(p2 - p0, 0.0f), glm::vec4(n, 0.0f),
                     glm::vec4(p0, 1.0f));
}

glm::mat4 uvw(glm::vec2 uv0, glm::vec2 uv1, glm::vec2 uv2) {
    return glm::mat4(glm::vec4(uv1 - uv0, 0.0f, 0.0f), glm::vec4(uv2 - uv0, 0.0f, 0.0f),
                     glm::vec4(0.0f, 0.0f, 1.0f, 0.0f), glm::vec4(uv0, 0.0f, 1.0f));
}

glm::mat4 uvwToObject(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 n, glm::vec2 uv0, glm::vec2 uv1,
                      glm::vec2 uv2) {
    return lectureProduct(glm::inverse(uvw(uv0, uv1, uv2)), triM(p0, p1, p2, n));
}

} // namespace wrinkle
