// The per-pixel loop the CPU oracles share (reference_renderer.h, displaced_surface.h): one model-space ray
// per pixel centre through camera.h's pixelRay, light and eye moved to model space with M^-1 (slide
// "Simple model"), L and V normalised per pixel, shaded by brdf.h.
#pragma once

#include "core/error.h"
#include "core/reference_renderer.h"
#include "core/spaces.h"

#include <glm/glm.hpp>

namespace wrinkle {

struct SurfaceHit {
    bool hit = false;
    glm::vec3 position{0.0f};     // model space
    glm::vec3 normal{0.0f};       // model space, unit: the normal the BRDF sees
    float lightVisibility = 1.0f; // 0: the light is shadowed at this point
};

// Casts one model-space ray per pixel centre and shades what `intersect(eye, direction)` reports. With
// `visibility`, also writes each pixel's light visibility there (1 channel; -1 where nothing was hit).
template <typename Intersect>
ImageF renderModelSpace(const ReferenceView& view, const glm::mat4& model, Intersect intersect,
                        ImageF* visibility = nullptr) {
    if (!isRigidWithUniformScale(model))
        throw Error("the reference renderer needs a rigid model matrix (rotation, translation, uniform scale)");
    glm::mat4 toModel = glm::inverse(model);
    glm::vec3 eye = worldToModelPoint(model, view.camera.eye);
    glm::vec3 light = worldToModelPoint(model, view.light.position);
    LightSample sample = view.light.sample();
    ImageF image(view.width, view.height, 4);
    if (visibility != nullptr) *visibility = ImageF(view.width, view.height, 1, -1.0f);
    for (int y = 0; y < view.height; ++y) {
        for (int x = 0; x < view.width; ++x) {
            Ray world = pixelRay(view.camera, view.width, view.height, x, y);
            glm::vec3 direction = glm::normalize(transformDirection(toModel, world.direction));
            SurfaceHit s = intersect(eye, direction);
            glm::vec3 colour = kBackgroundColor;
            if (s.hit && view.lights.empty()) {
                glm::vec3 l = glm::normalize(light - s.position);
                glm::vec3 v = glm::normalize(eye - s.position);
                LightSample lit{sample.radiance * s.lightVisibility, sample.ambient};
                colour = toneMap(view.tonemap, view.exposureEv, shade(view.brdf, view.material, lit, s.normal, l, v));
                if (visibility != nullptr) visibility->at(x, y) = s.lightVisibility;
            } else if (s.hit) { // world space: a second way to the GPU's model-space lights
                glm::vec3 p = transformPoint(model, s.position);
                glm::vec3 n = glm::normalize(transformDirection(model, s.normal)); // rigid, uniform scale
                glm::vec3 v = glm::normalize(view.camera.eye - p);
                colour = toneMap(view.tonemap, view.exposureEv,
                                 shadeLights(view.brdf, view.material, view.lights, view.light.ambient, p, n, v));
            }
            for (int c = 0; c < 3; ++c) image.at(x, y, c) = colour[c];
            image.at(x, y, 3) = s.hit ? 1.0f : 0.0f;
        }
    }
    return image;
}

} // namespace wrinkle
