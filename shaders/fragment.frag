// Slide "Simple model — per-fragment (per-pixel) lighting": normalise all interpolated vectors (!!!), then
// evaluate the local illumination model per fragment ("More intensive").
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/object.glsl"
#include "lib/frame.glsl"
#include "lib/material.glsl"
#include "lib/lights.glsl"
#include "lib/tonemap.glsl"
#include "lib/gltf_material.glsl"

layout(location = 0) in vec3 inNormal;
layout(location = 1) in vec3 inPosition; // model space
layout(location = 2) in vec3 inToEye;
layout(location = 3) in vec2 inUv;
layout(location = 4) in vec3 inToLight[WRINKLE_LIGHT_COUNT]; // model space, one per light
layout(location = 0) out vec4 outColor;

void main() {
    vec4 base = materialBaseColor(inUv);
    applyAlphaMask(base.a);
    vec3 N = faceForward(perFragmentNormalize(inNormal));
    vec3 V = perFragmentNormalize(inToEye);
    SurfaceParams s = objectSurface();
    s.baseColor = base.rgb;
    outColor = vec4(displayColor(shadeSurface(N, V, s, inPosition, inToLight, inUv)), outputAlpha(base.a));
}
