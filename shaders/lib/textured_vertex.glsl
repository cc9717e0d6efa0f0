// The vertex stage shared by the texture-space modes of slide "Normal Mapping in object space": per vertex
// in object space, L = light - vertex and V = eye - vertex (do NOT normalise!), and the T, B, N vectors.
#ifndef WRINKLE_TEXTURED_VERTEX_GLSL
#define WRINKLE_TEXTURED_VERTEX_GLSL

#include "vertex_input.glsl"
#include "uniforms.h"
#include "frame.glsl"
#include "lights.glsl"

layout(location = 0) out vec3 outPosition; // model space: the lights' fall-off per fragment
layout(location = 1) out vec3 outToEye;
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec3 outTangent;
layout(location = 4) out vec3 outBitangent;
layout(location = 5) out vec3 outNormal;
layout(location = 6) out float outHandedness;
layout(location = 7) out vec3 outToLight[WRINKLE_LIGHT_COUNT];

void emitObjectSpaceVertex() {
    Frame f = makeFrame(inNormal, inTangent);
    outPosition = inPosition;
    for (int i = 0; i < WRINKLE_LIGHT_COUNT; ++i) outToLight[i] = perVertexVector(modelToLight(i, inPosition));
    outToEye = perVertexVector(object.eyePosition.xyz - inPosition);
    outUv = inUv;
    passVertexExtras();
    outTangent = f.T;
    outBitangent = f.B;
    outNormal = f.N;
    outHandedness = inTangent.w;
    gl_Position = object.modelViewProjection * vec4(inPosition, 1.0);
}

#endif
