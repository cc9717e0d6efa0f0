// Slide "Illumination models" (global): a render::Scene as the ray tracers see it — every object's mesh moved
// into world space (positions by M, normals by M^-T, tangents by M with w flipped under a mirroring M) and
// flattened into one TraceScene with its BVH (core/trace_scene.h). The CPU reference tracer and the GPU pass
// both start from this one function.
#pragma once

#include "core/trace_scene.h"
#include "render/scene.h"

namespace wrinkle::render {

// The scene's lights in world space (the point light, colour x intensity).
std::vector<TraceLight> traceLights(const Scene& scene);

// Texture pointers in the result point into `scene`'s images: keep the scene alive while it is used.
TraceScene makeTraceScene(const Scene& scene);

} // namespace wrinkle::render
