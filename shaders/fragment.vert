// Slide "Simple model — per-fragment (per-pixel) lighting": per-vertex vectors in model space — the normal
// (normalised), L = light - vertex and V = eye - vertex (do NOT normalise!) — interpolated across the primitive.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/vertex_input.glsl"
#include "lib/uniforms.h"
#include "lib/frame.glsl"
#include "lib/lights.glsl"

layout(location = 0) out vec3 outNormal;
layout(location = 1) out vec3 outPosition; // model space: the lights' fall-off per fragment
layout(location = 2) out vec3 outToEye;
layout(location = 3) out vec2 outUv;
layout(location = 4) out vec3 outToLight[WRINKLE_LIGHT_COUNT];

void main() {
    outNormal = normalize(inNormal);
    outPosition = inPosition;
    for (int i = 0; i < WRINKLE_LIGHT_COUNT; ++i) outToLight[i] = perVertexVector(modelToLight(i, inPosition));
    outToEye = perVertexVector(object.eyePosition.xyz - inPosition);
    outUv = inUv;
    passVertexExtras();
    gl_Position = object.modelViewProjection * vec4(inPosition, 1.0);
}
