// Camera and projection (slide "Space Transforms": World-to-View, viewer at [0,0,0,1] in view space).
// Column vectors (GLM); Vulkan clip space: +y points down the image, depth in [0, 1].
#pragma once

#include <glm/glm.hpp>

namespace wrinkle {

struct Camera {
    glm::vec3 eye{0.0f, 0.0f, 3.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovYDegrees = 40.0f;
    float nearZ = 0.05f;
    float farZ = 100.0f;

    glm::mat4 view() const;                        // world -> view
    glm::mat4 projection(float aspect) const;      // view -> Vulkan clip (y flipped, depth 0..1)
    glm::mat4 viewProjection(float aspect) const { return projection(aspect) * view(); }
};

struct Ray {
    glm::vec3 origin;
    glm::vec3 direction; // unit length
};

// The world-space ray through the centre of pixel (px, py) of a width x height image (row 0 at the top),
// exactly where the rasteriser samples that pixel.
Ray pixelRay(const Camera& camera, int width, int height, int px, int py);

} // namespace wrinkle
