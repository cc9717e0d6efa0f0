// Slide "Normal Mapping in tangent space" (per vertex): L and V in object space (not normalised), the
// object-to-UVW matrix as the inverse of [T B N] — its transpose, since the frame is orthonormal, with the
// handedness in B — and L, V moved into UVW (tangent) space; only L and V are interpolated.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/vertex_input.glsl"
#include "lib/uniforms.h"
#include "lib/frame.glsl"
#include "lib/lights.glsl"

layout(location = 0) out vec3 outPosition; // model space: the lights' fall-off per fragment
layout(location = 1) out vec3 outToEye;   // tangent space
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec3 outToLight[WRINKLE_LIGHT_COUNT]; // tangent space, one per light

void main() {
    Frame f = makeFrame(inNormal, inTangent);
    mat3 objectToTangent = transpose(mat3(f.T, f.B, f.N));
    outPosition = inPosition;
    for (int i = 0; i < WRINKLE_LIGHT_COUNT; ++i)
        outToLight[i] = perVertexVector(objectToTangent * modelToLight(i, inPosition));
    outToEye = perVertexVector(objectToTangent * (object.eyePosition.xyz - inPosition));
    outUv = inUv;
    passVertexExtras();
    gl_Position = object.modelViewProjection * vec4(inPosition, 1.0);
}
