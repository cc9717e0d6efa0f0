#include "core/camera.h"

#include <glm/gtc/matrix_transform.hpp>

namespace wrinkle {

glm::mat4 Camera::view() const { return glm::lookAt(eye, target, up); }

glm::mat4 Camera::projection(float aspect) const {
    // GLM_FORCE_DEPTH_ZERO_TO_ONE gives Vulkan's depth range; Vulkan's y axis points down.
    glm::mat4 p = glm::perspective(glm::radians(fovYDegrees), aspect, nearZ, farZ);
    p[1][1] = -p[1][1];
    return p;
}

Ray pixelRay(const Camera& camera, int width, int height, int px, int py) {
    float aspect = float(width) / float(height);
    glm::vec2 ndc{(float(px) + 0.5f) / float(width) * 2.0f - 1.0f, (float(py) + 0.5f) / float(height) * 2.0f - 1.0f};
    glm::mat4 inverse = glm::inverse(camera.viewProjection(aspect));
    glm::vec4 nearPoint = inverse * glm::vec4(ndc, 0.0f, 1.0f);
    glm::vec4 farPoint = inverse * glm::vec4(ndc, 1.0f, 1.0f);
    glm::vec3 a = glm::vec3(nearPoint) / nearPoint.w;
    glm::vec3 b = glm::vec3(farPoint) / farPoint.w;
    return {camera.eye, glm::normalize(b - a)};
}

} // namespace wrinkle
