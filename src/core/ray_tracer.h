// Slide "Illumination models" (global: ray tracing) — "they all need a normal vector at the illumination
// point". The CPU reference of shaders/raytrace.comp: Whitted ray tracing (Whitted 1980) over the same
// TraceScene — primary rays through pixel centres (camera.h pixelRay), a hard shadow ray per light, mirror
// bounces weighted by Schlick's Fresnel — with each hit shaded by brdf.h exactly as the raster modes shade a
// fragment: interpolated N, T, w and uv, the frame of shaders/lib/frame.glsl, the normal map through the TBN.
// Intersections are exact (double precision); textures are read at level 0 (texture_sampling.h).
#pragma once

#include <optional>

#include "core/camera.h"
#include "core/image.h"
#include "core/trace_scene.h"

namespace wrinkle {

struct TraceHit {
    float t = 0.0f;
    std::uint32_t triangle = 0; // index into TraceScene::triangles
    float b1 = 0.0f, b2 = 0.0f; // barycentrics of vertices 1 and 2
};

// The closest hit along the ray in (tMin, tMax), back faces of single-sided materials skipped.
std::optional<TraceHit> closestHit(const TraceScene& scene, const Ray& ray, float tMin, float tMax);
// Whether anything lies on the ray in (tMin, tMax), seen from either side: a shadow ray (a quad lit from the
// front shadows what lies behind it).
bool anyHit(const TraceScene& scene, const Ray& ray, float tMin, float tMax);

// What a hit is shaded with, interpolated as the rasteriser interpolates a fragment.
struct SurfacePoint {
    glm::vec3 position{0.0f};
    glm::vec3 geometricNormal{0.0f}; // unit, facing the incoming ray
    glm::vec3 normal{0.0f};          // the shading normal (normal map applied, faced toward the viewer)
    glm::vec3 baseColor{0.0f};       // linear
    const TraceMaterial* material = nullptr;
};
SurfacePoint surfaceAt(const TraceScene& scene, const Ray& ray, const TraceHit& hit, const TraceOptions& options);

// Rays cast (primary, shadow and bounce rays): the same count as the GPU tracer's for the same image, so
// that `wrinkle bench` can state rays per second.
struct TraceStats {
    std::uint64_t rays = 0;
};

// Linear radiance along one ray (background where it escapes).
glm::vec3 traceRay(const TraceScene& scene, const Ray& ray, const TraceOptions& options, TraceStats* stats = nullptr);

// width x height linear RGBA (alpha 1 where the primary ray hit, 0 on the background).
ImageF traceImage(const TraceScene& scene, int width, int height, const TraceOptions& options,
                  TraceStats* stats = nullptr);

// The offset along the geometric normal that keeps a secondary ray off its own surface (relative to the
// point's magnitude), the GPU's WRINKLE_RAY_OFFSET.
glm::vec3 offsetRayOrigin(glm::vec3 position, glm::vec3 towardSide);

} // namespace wrinkle
