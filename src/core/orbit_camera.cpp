#include "core/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace wrinkle {

void orbit(Camera& camera, float yaw, float pitch) {
    glm::vec3 up = glm::normalize(camera.up);
    glm::vec3 offset = camera.eye - camera.target;
    offset = glm::vec3(glm::rotate(glm::mat4(1.0f), yaw, up) * glm::vec4(offset, 0.0f));
    glm::vec3 right = glm::normalize(glm::cross(up, offset));
    glm::vec3 pitched = glm::vec3(glm::rotate(glm::mat4(1.0f), pitch, right) * glm::vec4(offset, 0.0f));
    // Refuse a pitch that would carry the eye over the pole (where look-at flips).
    float cosToUp = glm::dot(glm::normalize(pitched), up);
    if (std::abs(cosToUp) < 0.995f) offset = pitched;
    camera.eye = camera.target + offset;
}

void pan(Camera& camera, float dx, float dy) {
    glm::vec3 forward = camera.target - camera.eye;
    float distance = glm::length(forward);
    forward /= distance;
    glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
    glm::vec3 up = glm::cross(right, forward);
    glm::vec3 move = (right * dx + up * dy) * distance;
    camera.eye += move;
    camera.target += move;
}

void zoom(Camera& camera, float factor) {
    glm::vec3 offset = camera.eye - camera.target;
    float distance = std::clamp(glm::length(offset) * factor, 1e-3f, 1e4f);
    camera.eye = camera.target + glm::normalize(offset) * distance;
}

Camera frameBounds(const Camera& like, glm::vec3 lo, glm::vec3 hi, float aspect, glm::vec3 direction) {
    Camera camera = like;
    glm::vec3 centre = (lo + hi) * 0.5f;
    float radius = std::max(glm::length(hi - lo) * 0.5f, 1e-4f);
    float halfY = glm::radians(camera.fovYDegrees) * 0.5f;
    float halfX = std::atan(std::tan(halfY) * aspect);
    float distance = radius / std::sin(std::min(halfX, halfY)) * 1.05f;
    camera.target = centre;
    camera.eye = centre + glm::normalize(direction) * distance;
    fitClipPlanes(camera, centre, radius);
    return camera;
}

void fitClipPlanes(Camera& camera, glm::vec3 centre, float radius) {
    float distance = glm::length(camera.eye - centre);
    camera.nearZ = std::max(distance - radius * 1.5f, distance * 1e-3f);
    camera.farZ = distance + radius * 2.0f;
}

} // namespace wrinkle
