// Beyond the lecture: the vertex stage of the parallax modes is the lecture's tangent-space one (slide
// "Normal Mapping in tangent space"): L and V per vertex, not normalised, moved into the vertex's [T B N]
// frame with its handedness; the model-space position goes along for the uv scale (lib/parallax.glsl).
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/vertex_input.glsl"
#include "lib/uniforms.h"
#include "lib/frame.glsl"

layout(location = 0) out vec3 outToLight; // tangent space
layout(location = 1) out vec3 outToEye;   // tangent space
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec3 outPosition; // model space

void main() {
    Frame f = makeFrame(inNormal, inTangent);
    mat3 objectToTangent = transpose(mat3(f.T, f.B, f.N));
    outToLight = perVertexVector(objectToTangent * (object.lightPosition.xyz - inPosition));
    outToEye = perVertexVector(objectToTangent * (object.eyePosition.xyz - inPosition));
    outUv = inUv;
    passVertexExtras();
    outPosition = inPosition;
    gl_Position = object.modelViewProjection * vec4(inPosition, 1.0);
}
