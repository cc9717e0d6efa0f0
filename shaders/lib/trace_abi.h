// The ray tracers' uniform block, declared once for GLSL (#include "trace_abi.h") and C++ (src/render/trace_pass.cpp,
// inside a namespace that names the GLM types, as render/uniform_abi.h does). The storage buffers' element layouts are the C++ structs
// of src/core/trace_scene.h and src/core/bvh.h, written out again in shaders/lib/trace_scene.glsl (std430).
#ifndef WRINKLE_TRACE_ABI_H
#define WRINKLE_TRACE_ABI_H

#include "trace_constants.h"

#ifdef __cplusplus
struct TraceUniforms {
#else
layout(std140, set = 0, binding = 0) uniform TraceUniforms {
#endif
    mat4 inverseViewProjection; // Vulkan clip -> world: the primary rays of camera.h pixelRay
    vec4 eye;                   // xyz: world space
    vec4 ambient;               // rgb: the raster modes' ambient; the path tracer's environment radiance
    vec4 background;            // rgb: what an escaping primary ray sees (the clear colour)
    ivec4 image;                // x, y: size in pixels; z: lights; w: triangles
    ivec4 options;              // x: bounces; y: samples in the whole sum
    ivec4 sampling;             // x: the seed of every pixel's random sequence
    vec4 lightPosition[WRINKLE_TRACE_MAX_LIGHTS]; // xyz: world space
    vec4 lightRadiance[WRINKLE_TRACE_MAX_LIGHTS]; // rgb: colour x intensity
#ifdef __cplusplus
};
#else
} trace;
#endif

#ifndef __cplusplus
// Per dispatch: the samples it adds to the sum (the first is the sum's first when 0).
layout(push_constant) uniform TraceSamples {
    int first;
    int count;
} samples;
#endif

#endif
