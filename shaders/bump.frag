// Slide "Bump Mapping" — Blinn, "Simulation of Wrinkled Surfaces" (1978): normalise the interpolated
// vectors, look into the height map at the surface position and its neighbours, estimate the bump
// (height derivatives Bu along T and Bv along B), perturb the interpolated normal, normalise, and light.
// Blinn's N' = N + (Bu (N x Pv) - Bv (N x Pu)) / |N| assumes N = Pu x Pv. With the orthonormal frame here it
// is N' = N - Bu T - Bv B, which is also right on mirrored UV islands (w = -1, where N = -(T x B) and
// Blinn's cross products would flip the bump) — and the very normal the height->normal converter bakes.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/object.glsl"
#include "lib/frame.glsl"
#include "lib/material.glsl"
#include "lib/textured_fragment.glsl"
#include "lib/tonemap.glsl"
#include "lib/gltf_material.glsl"

void main() {
    vec4 base = materialBaseColor(inUv);
    applyAlphaMask(base.a);
    vec3 N = perFragmentNormalize(inNormal);
    vec3 Pu = perFragmentNormalize(inTangent);
    vec3 Pv = perFragmentNormalize(inBitangent);
    vec2 bump = heightGradient(inUv); // (Bu, Bv)
#ifdef VARIANT_FLIP_GREEN
    bump.y = -bump.y;
#endif
    vec3 perturbed = N - bump.x * Pu - bump.y * Pv;
    vec3 Nb = faceForward(perFragmentNormalize(perturbed));
    vec3 V = perFragmentNormalize(inToEye);
    SurfaceParams s = objectSurface();
    s.baseColor = base.rgb;
    outColor = vec4(displayColor(shadeSurface(Nb, V, s, inPosition, inToLight, inUv)), outputAlpha(base.a));
}
