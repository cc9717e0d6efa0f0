// Slide "Normal Mapping in object space" (per fragment): sample the compressed normal, uncompress
// n = n * 2 - 1, transform it to model space with the T, B, N matrix — a matrix multiply per fragment —,
// normalise the vectors, and evaluate the local illumination model.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/object.glsl"
#include "lib/frame.glsl"
#include "lib/material.glsl"
#include "lib/textured_fragment.glsl"
#include "lib/tonemap.glsl"
#include "lib/gltf_material.glsl"
#include "lib/specular_aa.glsl"

void main() {
    vec4 base = materialBaseColor(inUv);
    applyAlphaMask(base.a);
    vec3 n = sampleTangentNormal(inUv);
    mat3 tbn = mat3(perFragmentNormalize(inTangent), perFragmentNormalize(inBitangent),
                    perFragmentNormalize(inNormal));
    vec3 N = faceForward(perFragmentNormalize(tbn * n));
    vec3 V = perFragmentNormalize(inToEye);
    SurfaceParams s = objectSurface();
    s.baseColor = base.rgb;
    s.normalSpread = specularAaSpread(n, N);
    outColor = vec4(displayColor(shadeSurface(N, V, s, inPosition, inToLight, inUv)), outputAlpha(base.a));
}
