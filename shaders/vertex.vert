// Slide "Simple model — per-vertex lighting": vectors in model space, normalised per vertex, the local
// illumination model evaluated per vertex, stored as a colour and interpolated across the primitive.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/vertex_input.glsl"
#include "lib/object.glsl"

layout(location = 0) out vec3 outColor;

void main() {
    vec3 N = normalize(inNormal);
    vec3 L = normalize(object.lightPosition.xyz - inPosition);
    vec3 V = normalize(object.eyePosition.xyz - inPosition);
    outColor = shadeObject(N, L, V);
    gl_Position = object.modelViewProjection * vec4(inPosition, 1.0);
}
