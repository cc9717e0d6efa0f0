// Beyond the lecture: the parallax family (lib/parallax.glsl) per fragment, one define per mode —
// PARALLAX_OFFSET (Kaneko 2001 + Welsh 2004), PARALLAX_STEEP (McGuire & McGuire 2005), PARALLAX_OCCLUSION
// (Tatarchuk 2006, with soft self-shadowing) — then lit exactly as slide "Normal Mapping in tangent space"
// lights: the normal map read at the moved uv, L and V normalised per fragment, no matrix per fragment.
// DEBUG_PARALLAX_SHADOW shows the self-shadow term (1 = lit) instead of the shading.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/object.glsl"
#include "lib/frame.glsl"
#include "lib/material.glsl"
#include "lib/parallax.glsl"
#include "lib/stored_bytes.glsl"
#include "lib/specular_aa.glsl"

layout(location = 0) in vec3 inToLight; // tangent space, unnormalised
layout(location = 1) in vec3 inToEye;   // tangent space, unnormalised
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec3 inPosition; // model space
layout(location = 0) out vec4 outColor;

void main() {
    ParallaxSpace space = parallaxSpace(inPosition, inUv);
    vec3 L = perFragmentNormalize(inToLight);
    vec3 V = perFragmentNormalize(inToEye);
    // A back face of a double-sided material sees the height field from below: no parallax there.
    vec3 Vp = gl_FrontFacing ? V : vec3(0.0, 0.0, 1.0);
    float visibility = 1.0;
#if defined(PARALLAX_OFFSET)
    vec2 uv = parallaxOffset(inUv, Vp, space);
#elif defined(PARALLAX_STEEP)
    vec2 uv = steepParallax(inUv, Vp, space);
#else
    vec3 hit = parallaxOcclusion(inUv, Vp, space);
    vec2 uv = hit.xy;
    if (gl_FrontFacing) visibility = parallaxShadow(hit, L, space);
#endif
#ifdef DEBUG_PARALLAX_SHADOW
    outColor = debugOutput(vec3(visibility));
#else
    vec4 base = materialBaseColor(uv);
    applyAlphaMask(base.a);
    vec3 n = sampleTangentNormal(uv);
    vec3 N = faceForward(perFragmentNormalize(n));
    SurfaceParams s = objectSurface();
    s.baseColor = base.rgb;
    s.normalSpread = specularAaSpread(n, N);
    widenSpecularLobe(s);
    outColor = vec4(shade(N, L, V, s, object.lightRadiance.rgb * visibility, object.ambient.rgb), 1.0);
#endif
}
