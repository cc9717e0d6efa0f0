// The vertex layout of src/core/mesh.h (wrinkle::Vertex, 48 bytes; wrinkle::VertexExtras, 24, when present).
#ifndef WRINKLE_VERTEX_INPUT_GLSL
#define WRINKLE_VERTEX_INPUT_GLSL
layout(location = 0) in vec3 inPosition; // model space
layout(location = 1) in vec3 inNormal;   // model space, unit
layout(location = 2) in vec2 inUv;       // glTF/Vulkan convention: v grows downward in the image
layout(location = 3) in vec4 inTangent;  // xyz: T = dP/du, w: handedness (bitangent = cross(N, T) * w)

// Binding 1 (wrinkle::VertexExtras), only in pipelines of meshes that have it: a glTF primitive's second uv set
// and COLOR_0, handed on to the fragment stage (lib/material.glsl) at locations above every mode's own.
#ifdef HAS_VERTEX_EXTRAS
layout(location = 4) in vec2 inUv1;
layout(location = 5) in vec4 inColor; // linear RGBA
layout(location = 30) out vec2 outUv1;
layout(location = 31) out vec4 outVertexColor;
void passVertexExtras() {
    outUv1 = inUv1;
    outVertexColor = inColor;
}
vec4 vertexColor() { return inColor; }
#else
void passVertexExtras() {}
vec4 vertexColor() { return vec4(1.0); }
#endif
#endif
