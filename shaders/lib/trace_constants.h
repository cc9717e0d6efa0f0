// The ray tracers' constants, plain #defines for GLSL and C++ (src/core/ray_tracer.cpp, src/render/trace_pass.cpp).
#ifndef WRINKLE_TRACE_CONSTANTS_H
#define WRINKLE_TRACE_CONSTANTS_H

// A secondary ray starts this far off its surface along the geometric normal, relative to the point's
// largest coordinate plus one: float rounds a hit point to ~1e-7 of its size.
#define WRINKLE_RAY_OFFSET 1e-4
// The traversal stack's depth: the BVH build makes leaves rather than go deeper (core/bvh.h kBvhMaxDepth).
#define WRINKLE_BVH_STACK 48
// Textured material slots the GPU tracer binds (base colour + normal map each).
#define WRINKLE_TRACE_TEXTURE_SLOTS 8
// Lights the uniform block holds (the glTF punctual lights and the CLI light together).
#define WRINKLE_TRACE_MAX_LIGHTS 8
// Path-tracing samples one dispatch adds (trace_pass.cpp: llvmpipe's loop limit).
#define WRINKLE_TRACE_SAMPLES_PER_DISPATCH 4
// The compute shader's workgroup: 8 x 8 pixels.
#define WRINKLE_TRACE_GROUP 8

// Bits of TraceMaterialGpu.flags.x
#define WRINKLE_TRACE_DOUBLE_SIDED 1
#define WRINKLE_TRACE_CLAMP 2

#endif
