// Slide "Illumination models" (global: ray tracing): the scene a ray tracer sees — every object's triangles
// flattened into world space with their interpolated N, T, w and uv, the materials they are shaded with and
// the lights. The CPU reference tracer (ray_tracer.h) and the GPU compute tracer read the same arrays; the
// GPU copies them byte for byte (shaders/lib/trace_abi.h declares the same layouts, std430).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/brdf.h"
#include "core/bvh.h"
#include "core/camera.h"
#include "core/image.h"

namespace wrinkle {

// One vertex in world space, 64 bytes (std430 of four vec4).
struct TraceVertex {
    glm::vec4 position{0.0f};                 // xyz; w unused
    glm::vec4 normal{0.0f, 0.0f, 1.0f, 0.0f}; // xyz unit; w unused
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f}; // xyz: T = dP/du, w: handedness (the mesh's, mirrored models flip it)
    glm::vec4 uv{0.0f};                       // xy; zw unused
};
static_assert(sizeof(TraceVertex) == 64);

// Three vertex indices and the material index (std430 uvec4).
struct TraceTriangle {
    std::uint32_t v[3];
    std::uint32_t material;
};
static_assert(sizeof(TraceTriangle) == 16);

// What a hit is shaded with: the raster modes' material (uniforms.h ObjectUniforms) and its textures.
struct TraceMaterial {
    Material surface;
    float alpha = 1.0f;
    float normalScale = 1.0f;
    bool doubleSided = false; // single-sided: back faces are not hit (the rasteriser culls them)
    bool clampToEdge = false; // textures repeat unless set
    const Image8* baseColor = nullptr; // RGBA8 sRGB colour, or none
    const Image8* normal = nullptr;    // RGBA8 tangent-space normal map (data), or none
};

struct TraceLight {
    glm::vec3 position{0.0f}; // world space
    glm::vec3 radiance{1.0f}; // colour x intensity, no distance fall-off (as the raster modes)
};

// The switches of the Whitted tracer; each "off" is a real variant of the mode (modes.cpp).
struct TraceOptions {
    bool shadows = true;     // off: the variant no-shadows (every light reaches every point, as in the raster modes)
    bool normalMaps = true;  // off: the variant ignore-normalmap (the interpolated N only, as `fragment`)
    int bounces = 2;         // mirror reflections followed after the primary hit
    Brdf brdf = Brdf::BlinnPhong;
};

struct TraceScene {
    std::vector<TraceVertex> vertices;
    std::vector<TraceTriangle> triangles; // in the BVH's order
    std::vector<TraceMaterial> materials;
    std::vector<TraceLight> lights;
    Bvh bvh;
    glm::vec3 ambient{0.03f};
    glm::vec3 background{kBackgroundColor};
    Camera camera;
};

// Builds the BVH over `scene.triangles` and puts the triangles in its order.
void buildTraceBvh(TraceScene& scene);

} // namespace wrinkle
