// Beyond the lecture: the scenes on which the parallax modes meet the exact displaced-surface oracle
// (core/displaced_surface.h) — a normal-mapped plane whose map is baked from the very heights the oracle
// displaces (strength = height scale in texels, so map and surface agree), seen at a chosen angle.
#pragma once

#include <memory>
#include <string>

#include "compare/metrics.h"
#include "gpu/box_filter.h"
#include "core/displaced_surface.h"
#include "core/procedural.h"
#include "core/procedural_textures.h"
#include "core/srgb.h"
#include "gpu/reference_view.h"
#include "render/scene.h"

namespace wrinkle::test {

struct ParallaxCase {
    Pattern pattern = Pattern::Rivets;
    int textureSize = 512;
    float heightScale = 0.08f;   // model units, on the 2-unit plane
    float viewDegrees = 0.0f;    // from the plane's normal, tilting toward -y (the image's bottom)
    float distance = 3.2f;
    float fovDegrees = 40.0f;
    glm::vec3 light{-1.0f, 1.5f, 2.0f};
    int imageSize = 160;
};

// Texels of height white-over-black on the 2-unit plane, so that the baked map is the surface's normal.
inline float strengthInTexels(const ParallaxCase& c) { return c.heightScale * float(c.textureSize) / 2.0f; }

inline render::Scene parallaxScene(const ParallaxCase& c) {
    render::Scene scene;
    float a = glm::radians(c.viewDegrees);
    scene.camera.eye = c.distance * glm::vec3(0.0f, -std::sin(a), std::cos(a));
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.camera.fovYDegrees = c.fovDegrees;
    scene.light.position = c.light;
    scene.light.intensity = 2.5f;
    scene.ambient = glm::vec3(0.03f);
    render::SceneObject object;
    object.mesh = std::make_shared<Mesh>(makePlane(1));
    object.material.baseColor = {0.7f, 0.62f, 0.5f};
    object.material.specular = 0.3f;
    object.material.shininess = 24.0f;
    object.material.roughness = 0.45f;
    object.maps.height = std::make_shared<ImageF>(makePatternHeight(c.pattern, c.textureSize));
    object.maps.normal =
        std::make_shared<Image8>(makePatternNormalMap(c.pattern, c.textureSize, strengthInTexels(c)));
    object.maps.heightStrength = strengthInTexels(c);
    object.maps.heightScale = c.heightScale;
    scene.objects.push_back(std::move(object));
    return scene;
}

inline DisplacedHeight displacedHeight(const ParallaxCase& c) {
    DisplacedHeight h;
    h.height = [p = c.pattern](glm::vec2 uv) { return patternHeight(p, uv); };
    h.gradient = [p = c.pattern](glm::vec2 uv) { return patternGradient(p, uv); };
    h.scale = c.heightScale;
    return h;
}

// The oracle's image of the case: the exact displaced plane, exact normals, hard shadows, `supersample` x
// `supersample` rays per pixel (the GPU filters its textures; the oracle's point samples would alias).
inline DisplacedImage displacedPlane(const ParallaxCase& c, Brdf brdf, bool shadows = true, int supersample = 1) {
    render::Scene scene = parallaxScene(c);
    DisplacedOptions options;
    options.shadows = shadows;
    DisplacedImage image = renderDisplacedQuad(referenceViewOf(scene, brdf, c.imageSize * supersample), TexturedQuad{},
                                               displacedHeight(c), options);
    if (supersample == 1) return image;
    return {boxDownsample(image.colour, supersample), boxDownsample(image.visibility, supersample)};
}

} // namespace wrinkle::test
