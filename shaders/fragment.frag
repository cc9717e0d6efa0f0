// Slide "Simple model — per-fragment (per-pixel) lighting": normalise all interpolated vectors (!!!), then
// evaluate the local illumination model per fragment ("More intensive").
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/object.glsl"

layout(location = 0) in vec3 inNormal;
layout(location = 1) in vec3 inToLight;
layout(location = 2) in vec3 inToEye;
layout(location = 0) out vec4 outColor;

void main() {
#ifdef VARIANT_NO_FRAGMENT_NORMALIZE // the wrong way: interpolated vectors used as they come
    vec3 N = inNormal;
    vec3 L = inToLight;
    vec3 V = inToEye;
#else
    vec3 N = normalize(inNormal);
    vec3 L = normalize(inToLight);
    vec3 V = normalize(inToEye);
#endif
    outColor = vec4(shadeObject(N, L, V), 1.0);
}
