// Beyond the lecture: the scenes on which specular anti-aliasing (shaders/lib/specular_aa.glsl) meets
// supersampling — a normal-mapped sphere and a tilted plane far enough away that each pixel covers several bricks
// of a fine map (the bricks map repeated over the uvs), lit with a sharp specular lobe. The reference is the GPU's
// own picture of the same frame at 16x16 the resolution, drawn without anti-aliasing (its pixels see a texel or
// less, where the mip chain does not average) and box-filtered back in linear light.
#pragma once

#include <memory>
#include <cstdlib>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "compare/flip.h"
#include "compare/metrics.h"
#include "core/procedural.h"
#include "core/procedural_textures.h"
#include "core/srgb.h"
#include "gpu/box_filter.h"
#include "gpu/gpu_fixture.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace wrinkle::test {

struct SpecularAaCase {
    bool plane = false;          // false: the sphere
    float rotationDegrees = 0.0f; // about the sphere's pole (+y) or the plane's normal (+z): the shimmer sequence
    int imageSize = 64;
    int supersample = 16;        // the reference's pixels per 1x pixel, along each axis
    int textureSize = 128;       // one repeat of the bricks map
    float repeats = 12.0f;       // the map's repeats along u on the plane (the sphere: 2x around, 1x pole to pole)
    Pattern pattern = Pattern::Noise;
    float strength = 2.0f;       // of the baked normal map, in texels
    float distance = 3.0f;       // the sphere's camera distance (its radius is 1)
    float shininess = 192.0f, roughness = 0.2f;
};

inline render::Scene specularAaScene(const SpecularAaCase& c) {
    render::Scene scene;
    scene.camera.fovYDegrees = 40.0f;
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    auto mesh = std::make_shared<Mesh>(c.plane ? makePlane(1) : makeUvSphere(96, 48));
    const glm::vec2 scale = c.plane ? glm::vec2(c.repeats) : glm::vec2(2.0f * c.repeats, c.repeats);
    for (Vertex& v : mesh->vertices) v.uv *= scale; // the frame's directions do not change with a uniform uv scale
    render::SceneObject object;
    if (c.plane) {
        const float a = glm::radians(60.0f); // from the normal: the footprint stretches along v
        scene.camera.eye = 2.6f * glm::vec3(0.0f, -std::sin(a), std::cos(a));
        scene.light.position = {0.0f, 3.0f, 1.6f}; // the mirror direction of the plane's middle
        object.model = glm::rotate(glm::mat4(1.0f), glm::radians(c.rotationDegrees), glm::vec3(0.0f, 0.0f, 1.0f));
    } else {
        scene.camera.eye = {0.0f, 0.0f, c.distance};
        scene.light.position = {-2.0f, 2.5f, 4.0f};
        object.model = glm::rotate(glm::mat4(1.0f), glm::radians(c.rotationDegrees), glm::vec3(0.0f, 1.0f, 0.0f));
    }
    scene.light.intensity = 2.5f;
    scene.ambient = glm::vec3(0.03f);
    object.mesh = mesh;
    object.material.baseColor = {0.45f, 0.42f, 0.40f};
    object.material.specular = 0.6f;
    object.material.shininess = c.shininess; // sharp lobes: the highlight a distant bump throws is a pixel or less
    object.material.roughness = c.roughness;
    object.maps.normal = std::make_shared<Image8>(makePatternNormalMap(c.pattern, c.textureSize, c.strength));
    scene.objects.push_back(std::move(object));
    return scene;
}

// Error of one 1x image against the reference, over the pixels both cover away from the silhouette (where the
// 1x image's edge is not anti-aliased by any of the methods).
struct AaError {
    compare::Metrics metrics;
    double flip = 0.0; // mean FLIP over the same pixels
};

inline AaError aaError(const Image8& reference, const Image8& image) {
    compare::Mask mask = compare::interiorMask(reference, image, 1);
    AaError e;
    e.metrics = compare::compareImages(reference, image, mask);
    e.flip = compare::flipStats(compare::flipErrorMap(reference, image), mask).mean;
    return e;
}

// Mean |change| from one frame to the next (8-bit), over the pixels both frames cover away from the silhouette.
inline double frameChange(const Image8& previous, const Image8& next) {
    return compare::compareImages(previous, next, compare::interiorMask(previous, next, 1)).meanAbs;
}

// How far a sequence's change from one frame to the next is from the reference sequence's change (8-bit, mean
// |(next - previous) - (referenceNext - referencePrevious)| over RGB): the flicker the reference does not have.
inline double changeError(const Image8& previous, const Image8& next, const Image8& referencePrevious,
                          const Image8& referenceNext) {
    compare::Mask mask = compare::interiorMask(previous, next, 1);
    double sum = 0.0;
    long long counted = 0;
    for (int y = 0; y < next.height; ++y)
        for (int x = 0; x < next.width; ++x) {
            if (!mask[std::size_t(y) * next.width + x]) continue;
            for (int c = 0; c < 3; ++c) {
                int change = int(next.at(x, y, c)) - int(previous.at(x, y, c));
                int truth = int(referenceNext.at(x, y, c)) - int(referencePrevious.at(x, y, c));
                sum += std::abs(change - truth);
            }
            ++counted;
        }
    return counted == 0 ? 0.0 : sum / double(3 * counted);
}

// One way of drawing the 1x frame: a --specular-aa method, with a variant (the renormalised mips) or without.
struct AaMethod {
    std::string label;
    render::SpecularAa specularAa;
    std::string variant = "none";
};

inline std::vector<AaMethod> aaMethods() {
    return {{"none", render::SpecularAa::None},
            {"toksvig", render::SpecularAa::Toksvig},
            {"kaplanyan", render::SpecularAa::Kaplanyan},
            {"toksvig+renormalised-mips", render::SpecularAa::Toksvig, "renormalised-mips"}};
}

// The reference and the 1x frames of a case, drawn in `normalmap-tangent` (the lecture's mode).
class SpecularAaTest : public GpuTest {
  protected:
    Image8 reference(const SpecularAaCase& c, Brdf brdf) {
        const int big = c.imageSize * c.supersample;
        ImageF image = renderLinear(specularAaScene(c), {"normalmap-tangent", brdf, "none"}, big, big);
        return encodeSrgb8(boxDownsample(image, c.supersample));
    }
    Image8 draw(const SpecularAaCase& c, Brdf brdf, const AaMethod& method) {
        render::DrawSettings settings{"normalmap-tangent", brdf, method.variant};
        settings.specularAa = method.specularAa;
        return render(specularAaScene(c), settings, c.imageSize, c.imageSize);
    }
};

} // namespace wrinkle::test
