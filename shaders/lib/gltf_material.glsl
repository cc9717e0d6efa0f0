// glTF 2.0 §3.9.2-3.9.5, the metallic-roughness material per texel (set 1, bindings 3-5): metallic (B) and
// roughness (G) times the factors, occlusion (R, 1 + strength (R - 1)) on the ambient (indirect) light only,
// emission (emissiveFactor x KHR_materials_emissive_strength x the sRGB emissive texture) added after the
// lights, and KHR_materials_unlit (the base colour is the result). The maps are sampled only when the
// pipeline defines GLTF_MATERIAL_MAPS; without it the factors alone, with the same results as before.
#ifndef WRINKLE_GLTF_MATERIAL_GLSL
#define WRINKLE_GLTF_MATERIAL_GLSL

#include "uniforms.h"
#include "lights.glsl"
#include "material.glsl"
#include "specular_aa.glsl"

layout(set = 1, binding = 3) uniform sampler2D metallicRoughnessMap; // _UNORM data: G roughness, B metallic
layout(set = 1, binding = 4) uniform sampler2D occlusionMap;         // _UNORM data: R
layout(set = 1, binding = 5) uniform sampler2D emissiveMap;          // _SRGB: sampling returns linear colour

void applyMetallicRoughness(inout SurfaceParams s, vec2 uv) {
#ifdef GLTF_MATERIAL_MAPS
    vec4 mr = texture(metallicRoughnessMap, textureUv(WRINKLE_SLOT_METALLIC_ROUGHNESS, uv));
    s.metallic *= mr.b;
    s.roughness = max(s.roughness * mr.g, 0.02); // the floor the CPU side gives the factor
#endif
}

float materialOcclusion(vec2 uv) {
#ifdef GLTF_MATERIAL_MAPS
    return 1.0 + object.emission.w * (texture(occlusionMap, textureUv(WRINKLE_SLOT_OCCLUSION, uv)).r - 1.0);
#else
    return 1.0;
#endif
}

vec3 materialEmission(vec2 uv) {
#ifdef GLTF_MATERIAL_MAPS
    return object.emission.rgb * texture(emissiveMap, textureUv(WRINKLE_SLOT_EMISSIVE, uv)).rgb;
#else
    return object.emission.rgb;
#endif
}

bool materialUnlit() { return (int(object.maps.w) & WRINKLE_FLAG_UNLIT) != 0; }

// The whole surface: ambient x occlusion once, every light, then emission.
vec3 shadeSurface(vec3 N, vec3 V, SurfaceParams s, vec3 modelPosition, vec3 toLight[WRINKLE_LIGHT_COUNT], vec2 uv) {
    if (materialUnlit()) return s.baseColor;
    applyMetallicRoughness(s, uv);
    widenSpecularLobe(s); // after the texel's roughness: the spread widens the lobe the material has there
    return object.ambient.rgb * s.baseColor * materialOcclusion(uv) + sumLights(N, V, s, modelPosition, toLight) +
           materialEmission(uv);
}

#endif
