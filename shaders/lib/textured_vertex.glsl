// The vertex stage shared by the texture-space modes of slide "Normal Mapping in object space": per vertex
// in object space, L = light - vertex and V = eye - vertex (do NOT normalise!), and the T, B, N vectors.
#ifndef WRINKLE_TEXTURED_VERTEX_GLSL
#define WRINKLE_TEXTURED_VERTEX_GLSL

#include "vertex_input.glsl"
#include "uniforms.h"
#include "frame.glsl"

layout(location = 0) out vec3 outToLight;
layout(location = 1) out vec3 outToEye;
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec3 outTangent;
layout(location = 4) out vec3 outBitangent;
layout(location = 5) out vec3 outNormal;
layout(location = 6) out float outHandedness;

void emitObjectSpaceVertex() {
    Frame f = makeFrame(inNormal, inTangent);
    outToLight = perVertexVector(object.lightPosition.xyz - inPosition);
    outToEye = perVertexVector(object.eyePosition.xyz - inPosition);
    outUv = inUv;
    outTangent = f.T;
    outBitangent = f.B;
    outNormal = f.N;
    outHandedness = inTangent.w;
    gl_Position = object.modelViewProjection * vec4(inPosition, 1.0);
}

#endif
