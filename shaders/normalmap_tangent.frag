// Slide "Normal Mapping in tangent space" (per fragment): sample the compressed normal, uncompress
// n = n * 2 - 1, normalise the vectors and light — L, V and N are all in tangent space, so there is no
// matrix multiply per fragment.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/object.glsl"
#include "lib/frame.glsl"
#include "lib/material.glsl"
#include "lib/lights.glsl"
#include "lib/tonemap.glsl"
#include "lib/gltf_material.glsl"
#include "lib/specular_aa.glsl"

layout(location = 0) in vec3 inPosition; // model space
layout(location = 1) in vec3 inToEye;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec3 inToLight[WRINKLE_LIGHT_COUNT]; // tangent space, one per light
layout(location = 0) out vec4 outColor;

void main() {
    vec4 base = materialBaseColor(inUv);
    applyAlphaMask(base.a);
    vec3 n = sampleTangentNormal(inUv); // mip-filtered: shorter than 1 where the texels it averages differ
    vec3 N = faceForward(perFragmentNormalize(n));
    vec3 V = perFragmentNormalize(inToEye);
    SurfaceParams s = objectSurface();
    s.baseColor = base.rgb;
    s.normalSpread = specularAaSpread(n, N);
    outColor = vec4(displayColor(shadeSurface(N, V, s, inPosition, inToLight, inUv)), outputAlpha(base.a));
}
