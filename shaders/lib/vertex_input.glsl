// The vertex layout of src/core/mesh.h (wrinkle::Vertex, 48 bytes).
#ifndef WRINKLE_VERTEX_INPUT_GLSL
#define WRINKLE_VERTEX_INPUT_GLSL
layout(location = 0) in vec3 inPosition; // model space
layout(location = 1) in vec3 inNormal;   // model space, unit
layout(location = 2) in vec2 inUv;       // glTF/Vulkan convention: v grows downward in the image
layout(location = 3) in vec4 inTangent;  // xyz: T = dP/du, w: handedness (bitangent = cross(N, T) * w)
#endif
