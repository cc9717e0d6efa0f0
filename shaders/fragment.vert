// Slide "Simple model — per-fragment (per-pixel) lighting": per-vertex vectors in model space — the normal
// (normalised), L = light - vertex and V = eye - vertex (do NOT normalise!) — interpolated across the primitive.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/vertex_input.glsl"
#include "lib/uniforms.h"
#include "lib/frame.glsl"

layout(location = 0) out vec3 outNormal;
layout(location = 1) out vec3 outToLight;
layout(location = 2) out vec3 outToEye;
layout(location = 3) out vec2 outUv;

void main() {
    outNormal = normalize(inNormal);
    outToLight = perVertexVector(object.lightPosition.xyz - inPosition);
    outToEye = perVertexVector(object.eyePosition.xyz - inPosition);
    outUv = inUv;
    gl_Position = object.modelViewProjection * vec4(inPosition, 1.0);
}
