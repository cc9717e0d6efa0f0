// KHR_texture_transform (glTF 2.0 extension): offset, rotation and scale of a textureInfo's uvs, and what
// the rotation does to a normal map's tangent frame. Shared by the loader, the renderer's uniforms and the
// tests, so that the GPU and every CPU check read one formula.
#pragma once

#include <glm/glm.hpp>

namespace wrinkle {

struct TextureTransform {
    glm::vec2 offset{0.0f};
    float rotation = 0.0f; // radians
    glm::vec2 scale{1.0f};

    bool isIdentity() const { return offset == glm::vec2(0.0f) && rotation == 0.0f && scale == glm::vec2(1.0f); }

    // uv' = offset + R(rotation) (scale * uv), with R = [[cos, sin], [-sin, cos]] acting on (u, v): the matrix
    // glTF-Sample-Viewer builds and the one the extension's own example needs (offset (0, 1), rotation pi/2,
    // scale 0.5 reads "only the lower left quadrant of the source image, rotated clockwise 90 degrees"; the
    // README's GLSL snippet, taken literally as column-major, rotates the other way and misses that quadrant).
    glm::vec2 apply(glm::vec2 uv) const;
    // The affine map as two rows (a, b, c): u' = a.x u + a.y v + a.z; likewise v' with the second row.
    void rows(glm::vec3& u, glm::vec3& v) const;

    // The frame the normal texture's texels are written in moves with the uvs: its x axis is dP/du'
    // (normalised), its y axis (the image's top) the glTF bitangent for uv', with the handedness flipped when
    // the transform mirrors. Returned: that frame's axes in the mesh's tangent frame (x: T, y: B), as the
    // columns of a 2x2 matrix, so that n_mesh.xy = normalFrame() * n_texel.xy and n.z stays. A rotation by r
    // turns the frame by -r (T' = cos r T - sin r B); a uniform scale leaves it; scale (1, -1) flips B.
    glm::mat2 normalFrame() const;
};

} // namespace wrinkle
