// The exact per-pixel oracle for the image tests: analytic scenes ray-cast through the same Camera
// (camera.h pixelRay: pixel centres, as the rasteriser samples) and lit like the GPU's per-fragment modes:
// light and eye moved to model space with M^-1, L = light - P and V = eye - P normalised per pixel,
// shaded by brdf.h. Output: linear RGBA float, alpha = coverage at the pixel centre (0 or 1),
// background = kBackgroundColor with alpha 0. srgb.h encodeSrgb8() makes the 8-bit image.
#pragma once

#include "core/brdf.h"
#include "core/camera.h"
#include "core/image.h"
#include "core/punctual_light.h"
#include "core/tonemap.h"

#include <functional>
#include <glm/glm.hpp>

namespace wrinkle {

struct PointLight {
    glm::vec3 position{2.0f, 3.0f, 4.0f}; // world space
    glm::vec3 radiance{3.0f};             // colour x intensity, no distance attenuation
    glm::vec3 ambient{0.03f};
    LightSample sample() const { return {radiance, ambient}; }
};

struct ReferenceView {
    Camera camera;
    int width = 256;
    int height = 256;
    PointLight light;
    // Punctual lights (world space): when any are given they light the view instead of `light` (whose
    // ambient stays), each shaded in world space at the hit point with punctual_light.h's attenuation.
    std::vector<PunctualLight> lights;
    Tonemap tonemap = Tonemap::None; // applied to the lit colour after 2^exposureEv, not to the background
    float exposureEv = 0.0f;
    Material material;
    Brdf brdf = Brdf::BlinnPhong;
};

// A true sphere in model space, placed in the world by `model` (rigid, +- uniform scale).
struct AnalyticSphere {
    glm::vec3 centre{0.0f};
    float radius = 1.0f;
    glm::mat4 model{1.0f};
};

// Unit tangent-space normal at uv: x along T = dP/du, y along the bitangent (the image's top), z along N.
using TangentNormalFn = std::function<glm::vec3(glm::vec2 uv)>;
// Height above the surface, in model-space units, at uv.
using HeightFn = std::function<float(glm::vec2 uv)>;

// The makePlane(…, size) quad: z = 0, facing +Z, u along +x, v along -y, so T = +X, bitangent = +Y.
// Seen from its front only (a back-facing view is a miss, as with back-face culling).
struct TexturedQuad {
    float size = 2.0f;
    glm::mat4 model{1.0f};
    TangentNormalFn tangentNormal; // empty: the flat normal (0, 0, 1)
};

// The tangent-space normal of the surface z = height(uv) over a quad of side `quadSize`:
// normalize(-dh/dx, -dh/dy, 1), derivatives by central differences of `uvStep` (error O(uvStep^2)).
TangentNormalFn tangentNormalFromHeight(HeightFn height, float quadSize, float uvStep = 1e-3f);

// Both throw Error when the model matrix is not rigid with uniform scale (spaces.h): the oracle only
// covers the case the GPU lights exactly in model space.
ImageF renderReferenceSphere(const ReferenceView& view, const AnalyticSphere& sphere);
ImageF renderReferenceQuad(const ReferenceView& view, const TexturedQuad& quad);

} // namespace wrinkle
