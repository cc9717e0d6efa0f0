// KHR_texture_transform's uv map and normal-texture frame (core/texture_transform.h) against values worked out
// by hand from the extension's README: its example (offset (0, 1), rotation pi/2, scale 0.5) reads "only the
// lower left quadrant of the source image, rotated clockwise 90 degrees". The twin: the README's GLSL snippet
// read literally as column-major (the same map with the rotation reversed) misses that quadrant.
#include <cmath>

#include <gtest/gtest.h>

#include "core/texture_transform.h"

namespace wrinkle {
namespace {

constexpr float kPi = 3.14159265358979f;
const TextureTransform kExample{{0.0f, 1.0f}, kPi / 2, {0.5f, 0.5f}};

void expectNear(glm::vec2 a, glm::vec2 b) {
    EXPECT_NEAR(a.x, b.x, 1e-6f);
    EXPECT_NEAR(a.y, b.y, 1e-6f);
}

TEST(TextureTransform, TheExtensionsExampleReadsTheLowerLeftQuadrantTurnedClockwise) {
    // The image's corners as uv (origin top-left): the quadrant u in [0, 0.5], v in [0.5, 1]. Turned clockwise
    // by 90 degrees, the drawn top-left corner shows the quadrant's bottom-left, the drawn top-right its top-left.
    expectNear(kExample.apply({0, 0}), {0.0f, 1.0f});
    expectNear(kExample.apply({1, 0}), {0.0f, 0.5f});
    expectNear(kExample.apply({1, 1}), {0.5f, 0.5f});
    expectNear(kExample.apply({0, 1}), {0.5f, 1.0f});
}

TEST(TextureTransform, MustFailTwinTheSnippetsLiteralRotationMissesTheQuadrant) {
    // The README's snippet read as column-major is the real map with the rotation reversed: it leaves [0, 1]^2.
    const TextureTransform literal{{0.0f, 1.0f}, -kPi / 2, {0.5f, 0.5f}};
    const glm::vec2 corner = literal.apply({1, 1});
    EXPECT_FALSE(corner.x >= 0.0f && corner.x <= 0.5f && corner.y >= 0.5f && corner.y <= 1.0f);
    EXPECT_GT(glm::length(corner - kExample.apply({1, 1})), 0.5f); // (-0.5, 1.5) against (0.5, 0.5): 1.41
}

TEST(TextureTransform, NormalFrameTurnsAgainstTheUvsAndFlipsWithAMirror) {
    // Rotation pi/2: along +u the texture's v' falls (its +y, image top), so T = B' and B = -T'.
    glm::mat2 f = TextureTransform{{0, 0}, kPi / 2, {1, 1}}.normalFrame();
    expectNear(f[0], {0.0f, -1.0f}); // T' = -B
    expectNear(f[1], {1.0f, 0.0f});  // B' = T
    // A uniform scale and an offset leave the frame.
    f = TextureTransform{{0.3f, 0.7f}, 0.0f, {3, 3}}.normalFrame();
    expectNear(f[0], {1, 0});
    expectNear(f[1], {0, 1});
    // scale (1, -1) turns v around: the image's top is the other way.
    f = TextureTransform{{0, 1}, 0.0f, {1, -1}}.normalFrame();
    expectNear(f[0], {1, 0});
    expectNear(f[1], {0, -1});
    // A collapsed axis has no frame: left as it is.
    f = TextureTransform{{0, 0}, 0.0f, {0, 1}}.normalFrame();
    expectNear(f[0], {1, 0});
}

} // namespace
} // namespace wrinkle
